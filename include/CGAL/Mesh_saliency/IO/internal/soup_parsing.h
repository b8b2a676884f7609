// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_IO_INTERNAL_SOUP_PARSING_H
#define CGAL_MESH_SALIENCY_IO_INTERNAL_SOUP_PARSING_H

#include <CGAL/license/Mesh_saliency.h>

// What the checked PLY, OBJ and STL readers share: the polygon soup they fill, the error they
// throw, and strict number parsing. They read a file's bytes, already in memory, into a soup
// whose every index is in range and every coordinate finite, and allocate nothing in
// proportion to a count the file announces before the bytes that hold it are seen.

#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace CGAL {
namespace Mesh_saliency {
namespace internal {

struct Polygon_soup
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::vector<std::size_t>> polygons;
};

// A file a soup reader refuses; what() is the problem, without the file name.
class Soup_error : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

// A token as it may appear in a message: printable characters only, at most 24 of them.
inline std::string shown_token(const char* begin, const char* end)
{
  std::string t;
  for(const char* c = begin; c != end && t.size() < 24; ++c)
    t += (*c >= 0x20 && *c < 0x7f) ? *c : '?';
  return "'" + t + (end - begin > 24 ? "...'" : "'");
}

// Skips one leading '+', which std::from_chars() refuses; false for a sign after it.
inline bool skip_plus(const char*& begin, const char* end)
{
  if(begin == end || *begin != '+')
    return true;
  ++begin;
  return begin != end && *begin != '+' && *begin != '-';
}

// A decimal floating-point number filling [begin, end) exactly (no locale, no hexadecimal);
// a leading '+' is accepted, as in C's strtod().
inline bool parse_double(const char* begin, const char* end, double& value)
{
  if(!skip_plus(begin, end))
    return false;
  const std::from_chars_result r = std::from_chars(begin, end, value, std::chars_format::general);
  return r.ec == std::errc() && r.ptr == end;
}

// A decimal integer filling [begin, end) exactly; false also when it does not fit.
inline bool parse_integer(const char* begin, const char* end, std::int64_t& value)
{
  if(!skip_plus(begin, end))
    return false;
  const std::from_chars_result r = std::from_chars(begin, end, value, 10);
  return r.ec == std::errc() && r.ptr == end;
}

inline bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }
inline bool is_space(char c) { return is_blank(c) || c == '\n'; }

// The message for a point that is not finite, or an empty string.
inline std::string non_finite(const std::array<double, 3>& p, const char* what, std::size_t index)
{
  for(double c : p)
    if(!std::isfinite(c))
      return std::string(what) + " " + std::to_string(index) + " has a coordinate that is not a finite number (" +
             std::to_string(c) + ")";
  return std::string();
}

// Every index of the soup's polygons is below the number of points; elements are counted
// from 0 in the message, as in the file.
inline void check_indices(const Polygon_soup& soup, const char* face_name)
{
  for(std::size_t f = 0; f < soup.polygons.size(); ++f)
    for(std::size_t v : soup.polygons[f])
      if(v >= soup.points.size())
        throw Soup_error(std::string(face_name) + " " + std::to_string(f) + " refers to vertex " + std::to_string(v) +
                         ", but there are " + std::to_string(soup.points.size()) + " vertices (counted from 0)");
}

} // namespace internal
} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_IO_INTERNAL_SOUP_PARSING_H
