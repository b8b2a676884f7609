// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_IO_INTERNAL_OBJ_SOUP_H
#define CGAL_MESH_SALIENCY_IO_INTERNAL_OBJ_SOUP_H

#include <CGAL/license/Mesh_saliency.h>

// A checked Wavefront OBJ reader: `v` lines (x y z, then an optional w or colour, ignored) and
// `f` lines (`i`, `i/t`, `i/t/n` or `i//n` per vertex, 1-based or negative, relative to the
// vertices read so far); every other line is skipped. It replaces CGAL's OBJ reader in the
// package's programs, whose index check (5.5.1 and 6.1.1) lets index 0 and the index one past
// the last vertex through, resolves a relative index before its vertices to a huge one, and
// drops a face whose index does not fit an integer with no more than a "degenerate" note
// (benchmark/cgal_reader_reports/). Here each of these is an error naming the line.

#include <CGAL/Mesh_saliency/IO/internal/soup_parsing.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_saliency {
namespace internal {

inline Polygon_soup read_OBJ_soup(const std::string& s)
{
  Polygon_soup soup;
  std::vector<const char*> words;
  std::size_t line = 0;
  std::vector<std::size_t> face_line; // for the messages of the indices checked at the end
  for(std::size_t p = 0; p < s.size();)
  {
    std::size_t end = s.find('\n', p);
    if(end == std::string::npos)
      end = s.size();
    ++line;
    const std::size_t next = end + 1;
    // words as [begin, end) pairs, the comment cut off
    words.clear();
    for(std::size_t q = p; q < end && s[q] != '#';)
    {
      while(q < end && is_blank(s[q]))
        ++q;
      if(q == end || s[q] == '#')
        break;
      words.push_back(s.data() + q);
      while(q < end && !is_blank(s[q]) && s[q] != '#')
        ++q;
      words.push_back(s.data() + q);
    }
    p = next;
    if(words.empty())
      continue;
    const auto at = [line] { return "line " + std::to_string(line) + ": "; };
    const std::string keyword(words[0], words[1]);
    const std::size_t values = words.size() / 2 - 1;
    if(keyword == "v")
    {
      if(values < 3)
        throw Soup_error(at() + "a vertex needs 3 coordinates, it has " + std::to_string(values));
      std::array<double, 3> point{0, 0, 0};
      for(std::size_t k = 0; k < values; ++k)
      {
        double value;
        if(!parse_double(words[2 * k + 2], words[2 * k + 3], value))
          throw Soup_error(at() + shown_token(words[2 * k + 2], words[2 * k + 3]) + " is not a number");
        if(k < 3)
          point[k] = value;
      }
      if(!(std::isfinite(point[0]) && std::isfinite(point[1]) && std::isfinite(point[2])))
        throw Soup_error(at() + non_finite(point, "vertex", soup.points.size() + 1));
      soup.points.push_back(point);
    }
    else if(keyword == "f")
    {
      if(values < 3)
        throw Soup_error(at() + "a face needs at least 3 vertices, it has " + std::to_string(values));
      std::vector<std::size_t> polygon;
      polygon.reserve(values);
      for(std::size_t k = 0; k < values; ++k)
      {
        const char* begin = words[2 * k + 2];
        const char* stop = words[2 * k + 3];
        const char* slash = begin;
        while(slash != stop && *slash != '/')
          ++slash;
        std::int64_t index = 0;
        if(!parse_integer(begin, slash, index) || index == 0)
          throw Soup_error(at() + shown_token(begin, stop) +
                           " is not a vertex index (a non-zero integer: from 1, or negative from the last vertex)");
        const std::int64_t defined = std::int64_t(soup.points.size());
        if(index < 0 && -index > defined)
          throw Soup_error(at() + "the relative index " + std::to_string(index) + " refers to a vertex before the first (" +
                           std::to_string(defined) + " defined so far)");
        polygon.push_back(std::size_t(index > 0 ? index - 1 : defined + index));
      }
      soup.polygons.push_back(std::move(polygon));
      face_line.push_back(line);
    }
  }
  for(std::size_t f = 0; f < soup.polygons.size(); ++f)
    for(std::size_t v : soup.polygons[f])
      if(v >= soup.points.size())
        throw Soup_error("line " + std::to_string(face_line[f]) + ": vertex index " + std::to_string(v + 1) +
                         ", but there are " + std::to_string(soup.points.size()) + " vertices (counted from 1)");
  return soup;
}

} // namespace internal
} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_IO_INTERNAL_OBJ_SOUP_H
