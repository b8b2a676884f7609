// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_IO_INTERNAL_STL_SOUP_H
#define CGAL_MESH_SALIENCY_IO_INTERNAL_STL_SOUP_H

#include <CGAL/license/Mesh_saliency.h>

// A checked STL reader. Binary when the file has exactly the 84 + 50 n bytes its triangle count
// n announces, else ASCII (`solid ... facet normal ... outer loop vertex ... endloop endfacet ...
// endsolid`, several solids allowed). Triangles' corners at the same coordinates are one vertex,
// numbered in the order of first appearance, as CGAL's STL reader does; unlike it (5.5.1 and
// 6.1.1), a coordinate that is not finite is an error rather than a key that breaks the
// ordering of its std::map (faces silently lost), and a file that is neither form is an error
// rather than an empty mesh.

#include <CGAL/Mesh_saliency/IO/internal/soup_parsing.h>

#include <array>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_saliency {
namespace internal {

class Stl_soup_reader
{
public:
  explicit Stl_soup_reader(const std::string& bytes) : s_(bytes) {}

  Polygon_soup read()
  {
    std::uint64_t announced = 0;
    if(s_.size() >= 84)
    {
      unsigned char b[4];
      std::memcpy(b, s_.data() + 80, 4);
      announced = std::uint64_t(b[0]) | std::uint64_t(b[1]) << 8 | std::uint64_t(b[2]) << 16 | std::uint64_t(b[3]) << 24;
      if(s_.size() == 84 + 50 * announced)
        binary(std::size_t(announced));
      else if(!starts_with_solid())
        throw Soup_error("neither a binary STL (its " + std::to_string(s_.size()) + " bytes are not the 84 + 50 x " +
                         std::to_string(announced) + " its header announces) nor an ASCII STL (it does not start with "
                         "'solid')");
      else
        ascii();
    }
    else if(starts_with_solid())
      ascii();
    else
      throw Soup_error("not an STL file: " + std::to_string(s_.size()) +
                       " bytes, shorter than a binary STL's header and not starting with 'solid'");
    return std::move(soup_);
  }

private:
  const std::string& s_;
  std::size_t p_ = 0, line_ = 1;
  Polygon_soup soup_;
  std::map<std::array<double, 3>, std::size_t> index_of_;

  bool starts_with_solid() const
  {
    std::size_t q = 0;
    while(q < s_.size() && is_space(s_[q]))
      ++q;
    return s_.compare(q, 5, "solid") == 0;
  }

  std::size_t vertex(const std::array<double, 3>& p, std::size_t triangle)
  {
    if(!(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2])))
      throw Soup_error((line_ > 1 ? "line " + std::to_string(line_) + ": " : std::string()) +
                       non_finite(p, "a corner of triangle", triangle));
    const auto inserted = index_of_.emplace(p, soup_.points.size());
    if(inserted.second)
      soup_.points.push_back(p);
    return inserted.first->second;
  }

  void binary(std::size_t triangles)
  {
    soup_.polygons.reserve(triangles); // the file holds them
    for(std::size_t t = 0; t < triangles; ++t)
    {
      const char* record = s_.data() + 84 + 50 * t + 12; // after the normal
      std::vector<std::size_t> polygon(3);
      for(int c = 0; c < 3; ++c)
      {
        std::array<double, 3> p;
        for(int k = 0; k < 3; ++k)
        {
          unsigned char b[4];
          std::memcpy(b, record + 12 * c + 4 * k, 4);
          const std::uint32_t bits =
            std::uint32_t(b[0]) | std::uint32_t(b[1]) << 8 | std::uint32_t(b[2]) << 16 | std::uint32_t(b[3]) << 24;
          float value;
          std::memcpy(&value, &bits, 4);
          p[k] = value;
        }
        polygon[c] = vertex(p, t);
      }
      soup_.polygons.push_back(std::move(polygon));
    }
  }

  // The next blank-separated word, empty at the end of the file.
  std::string word()
  {
    while(p_ < s_.size() && is_space(s_[p_]))
      line_ += s_[p_++] == '\n';
    const std::size_t begin = p_;
    while(p_ < s_.size() && !is_space(s_[p_]))
      ++p_;
    std::string w(s_, begin, p_ - begin);
    for(char& c : w)
      c = char(std::tolower(static_cast<unsigned char>(c)));
    return w;
  }

  void rest_of_line()
  {
    while(p_ < s_.size() && s_[p_] != '\n')
      ++p_;
  }

  void expect(const char* keyword)
  {
    const std::size_t at = line_;
    const std::string w = word();
    if(w != keyword)
      throw Soup_error("line " + std::to_string(at) + ": expected '" + keyword + "', found " +
                       (w.empty() ? std::string("the end of the file") : shown_token(w.data(), w.data() + w.size())));
  }

  double number()
  {
    const std::string w = word();
    double value;
    if(!parse_double(w.data(), w.data() + w.size(), value))
      throw Soup_error("line " + std::to_string(line_) + ": " +
                       (w.empty() ? std::string("the file ends") : shown_token(w.data(), w.data() + w.size())) +
                       " where a number is expected");
    return value;
  }

  void ascii()
  {
    expect("solid");
    rest_of_line(); // the solid's name
    for(;;)
    {
      const std::size_t at = line_;
      const std::string w = word();
      if(w.empty())
        return; // a missing endsolid is forgiven
      if(w == "endsolid")
      {
        rest_of_line();
        const std::string next = word();
        if(next.empty())
          return;
        if(next != "solid")
          throw Soup_error("line " + std::to_string(line_) + ": expected 'solid' or the end of the file after 'endsolid'");
        rest_of_line();
        continue;
      }
      if(w != "facet")
        throw Soup_error("line " + std::to_string(at) + ": expected 'facet' or 'endsolid', found " +
                         shown_token(w.data(), w.data() + w.size()));
      expect("normal");
      for(int k = 0; k < 3; ++k)
        number();
      expect("outer");
      expect("loop");
      const std::size_t triangle = soup_.polygons.size();
      std::vector<std::size_t> polygon;
      for(;;)
      {
        const std::size_t corner_line = line_;
        const std::string v = word();
        if(v == "endloop")
          break;
        if(v != "vertex")
          throw Soup_error("line " + std::to_string(corner_line) + ": expected 'vertex' or 'endloop'");
        std::array<double, 3> p;
        for(double& c : p)
          c = number();
        polygon.push_back(vertex(p, triangle));
      }
      if(polygon.size() < 3)
        throw Soup_error("line " + std::to_string(line_) + ": a facet with " + std::to_string(polygon.size()) +
                         " vertices, at least 3 are needed");
      expect("endfacet");
      soup_.polygons.push_back(std::move(polygon));
    }
  }
};

inline Polygon_soup read_STL_soup(const std::string& bytes) { return Stl_soup_reader(bytes).read(); }

} // namespace internal
} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_IO_INTERNAL_STL_SOUP_H
