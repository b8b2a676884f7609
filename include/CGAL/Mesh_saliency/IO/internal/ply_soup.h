// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_IO_INTERNAL_PLY_SOUP_H
#define CGAL_MESH_SALIENCY_IO_INTERNAL_PLY_SOUP_H

#include <CGAL/license/Mesh_saliency.h>

// A checked PLY reader (ASCII, binary little and big endian): the vertex element's x, y, z and
// the face element's vertex_indices (or vertex_index) list; every other element and property is
// skipped. It replaces CGAL's PLY reader in the package's programs, which (5.5.1 and 6.1.1)
// does not range-check face indices (the mesh builder then writes out of bounds), loops
// without end on an element without properties, and allocates what a list count or an element
// count announces (benchmark/cgal_reader_reports/). Here every count is checked against the
// bytes left before anything is allocated from it, and an element without properties is
// skipped in constant time.

#include <CGAL/Mesh_saliency/IO/internal/soup_parsing.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_saliency {
namespace internal {

class Ply_soup_reader
{
public:
  explicit Ply_soup_reader(const std::string& bytes) : s_(bytes) {}

  Polygon_soup read()
  {
    header();
    for(const Element& e : elements_)
      element(e);
    if(!has_vertices_)
      throw Soup_error("no vertex element");
    check_indices(soup_, "face");
    return std::move(soup_);
  }

private:
  enum Type { INT8, UINT8, INT16, UINT16, INT32, UINT32, FLOAT32, FLOAT64 };
  enum Role { OTHER, X, Y, Z, INDICES };
  struct Property
  {
    std::string name;
    bool list = false;
    Type count_type = UINT8, type = FLOAT32;
    Role role = OTHER;
  };
  struct Element
  {
    std::string name;
    std::uint64_t count = 0;
    std::vector<Property> properties;
  };

  const std::string& s_;
  std::size_t p_ = 0, line_ = 1;
  bool ascii_ = true, big_endian_ = false, has_vertices_ = false;
  std::vector<Element> elements_;
  Polygon_soup soup_;

  static std::size_t size_of(Type t)
  {
    static const std::size_t sizes[] = {1, 1, 2, 2, 4, 4, 4, 8};
    return sizes[t];
  }
  static bool integral(Type t) { return t != FLOAT32 && t != FLOAT64; }

  std::string at_line() const { return "line " + std::to_string(line_) + ": "; }

  // One header line, split into blank-separated words; false at the end of the file.
  bool header_line(std::vector<std::string>& words)
  {
    if(p_ >= s_.size())
      return false;
    std::size_t end = s_.find('\n', p_);
    if(end == std::string::npos)
      end = s_.size();
    words.clear();
    for(std::size_t q = p_; q < end;)
    {
      while(q < end && is_blank(s_[q]))
        ++q;
      const std::size_t b = q;
      while(q < end && !is_blank(s_[q]))
        ++q;
      if(q > b)
        words.emplace_back(s_, b, q - b);
    }
    p_ = end + 1;
    return true;
  }

  static bool type_of(const std::string& name, Type& t)
  {
    static const char* const names[][2] = {{"char", "int8"},    {"uchar", "uint8"},   {"short", "int16"},
                                           {"ushort", "uint16"}, {"int", "int32"},     {"uint", "uint32"},
                                           {"float", "float32"}, {"double", "float64"}};
    for(int i = 0; i < 8; ++i)
      if(name == names[i][0] || name == names[i][1])
      {
        t = Type(i);
        return true;
      }
    return false;
  }

  Type checked_type(const std::string& name) const
  {
    Type t;
    if(!type_of(name, t))
      throw Soup_error(at_line() + "unknown property type " + shown_token(name.data(), name.data() + name.size()));
    return t;
  }

  void header()
  {
    std::vector<std::string> words;
    if(!header_line(words) || words.size() != 1 || words[0] != "ply")
      throw Soup_error("not a PLY file: the first line is not 'ply'");
    bool format = false, ended = false;
    while(!ended && header_line(words))
    {
      ++line_;
      if(words.empty() || words[0] == "comment" || words[0] == "obj_info")
        continue;
      if(words[0] == "format")
      {
        if(words.size() != 3 || words[2] != "1.0" || format)
          throw Soup_error(at_line() + "expected 'format ascii|binary_little_endian|binary_big_endian 1.0', once");
        format = true;
        ascii_ = words[1] == "ascii";
        big_endian_ = words[1] == "binary_big_endian";
        if(!ascii_ && !big_endian_ && words[1] != "binary_little_endian")
          throw Soup_error(at_line() + "unknown format " + shown_token(words[1].data(), words[1].data() + words[1].size()));
      }
      else if(words[0] == "element")
      {
        std::int64_t count = 0;
        if(words.size() != 3 || !parse_integer(words[2].data(), words[2].data() + words[2].size(), count) || count < 0)
          throw Soup_error(at_line() + "expected 'element NAME COUNT' with a count from 0 to 2^63 - 1");
        for(const Element& e : elements_)
          if(e.name == words[1] && (e.name == "vertex" || e.name == "face"))
            throw Soup_error(at_line() + "a second " + e.name + " element");
        elements_.push_back({words[1], std::uint64_t(count), {}});
      }
      else if(words[0] == "property")
      {
        if(elements_.empty())
          throw Soup_error(at_line() + "a property before any element");
        Property property;
        if(words.size() == 5 && words[1] == "list")
        {
          property.list = true;
          property.count_type = checked_type(words[2]);
          property.type = checked_type(words[3]);
          if(!integral(property.count_type))
            throw Soup_error(at_line() + "a list count must be of an integer type");
        }
        else if(words.size() == 3)
          property.type = checked_type(words[1]);
        else
          throw Soup_error(at_line() + "expected 'property TYPE NAME' or 'property list TYPE TYPE NAME'");
        property.name = words.back();
        Element& e = elements_.back();
        if(e.name == "vertex" && !property.list)
          property.role = property.name == "x" ? X : property.name == "y" ? Y : property.name == "z" ? Z : OTHER;
        if(e.name == "face" && property.list && (property.name == "vertex_indices" || property.name == "vertex_index"))
        {
          if(!integral(property.type))
            throw Soup_error(at_line() + "the face element's " + property.name + " are not of an integer type");
          property.role = INDICES;
        }
        for(const Property& q : e.properties)
          if(property.role != OTHER && q.role == property.role)
            throw Soup_error(at_line() + "a second " + property.name + " property");
        e.properties.push_back(property);
      }
      else if(words[0] == "end_header")
        ended = true;
      else
        throw Soup_error(at_line() + "unknown header keyword " +
                         shown_token(words[0].data(), words[0].data() + words[0].size()));
    }
    if(!ended)
      throw Soup_error("the header has no end_header line");
    if(!format)
      throw Soup_error("the header has no format line");
    ++line_; // the body's first line
    for(const Element& e : elements_)
    {
      const char* needed[] = {"x", "y", "z"};
      if(e.name == "vertex")
        for(int r = X; r <= Z; ++r)
        {
          bool found = false;
          for(const Property& q : e.properties)
            found = found || q.role == Role(r);
          if(!found)
            throw Soup_error(std::string("the vertex element has no property ") + needed[r - X]);
        }
      if(e.name == "face" && e.count > 0)
      {
        bool found = false;
        for(const Property& q : e.properties)
          found = found || q.role == INDICES;
        if(!found)
          throw Soup_error("the face element has no integer list property vertex_indices or vertex_index");
      }
    }
  }

  // The smallest number of bytes one instance of `e` takes.
  std::uint64_t minimum_size(const Element& e) const
  {
    std::uint64_t size = 0;
    for(const Property& q : e.properties)
      size += ascii_ ? 2 : size_of(q.list ? q.count_type : q.type);
    return size;
  }

  std::uint64_t bytes_left() const { return p_ < s_.size() ? s_.size() - p_ : 0; }

  void element(const Element& e)
  {
    const bool vertices = e.name == "vertex", faces = e.name == "face";
    has_vertices_ = has_vertices_ || vertices;
    const std::uint64_t size = minimum_size(e);
    if(size == 0)
      return; // nothing to read, however many instances are announced
    // +1: the last value of an ASCII file needs no separator after it
    if(e.count > (bytes_left() + (ascii_ ? 1 : 0)) / size)
      throw Soup_error("the header announces " + std::to_string(e.count) + " " + e.name + " elements of at least " +
                       std::to_string(size) + " bytes each, more than the " + std::to_string(bytes_left()) +
                       " bytes after the header hold");
    if(vertices)
      soup_.points.reserve(soup_.points.size() + std::size_t(e.count)); // bounded by the file's size
    for(std::uint64_t i = 0; i < e.count; ++i)
    {
      std::array<double, 3> point{0, 0, 0};
      std::vector<std::size_t> polygon;
      for(const Property& q : e.properties)
      {
        const Where what{&e, i, &q};
        if(!q.list)
        {
          const double value = scalar(q.type, what);
          if(q.role >= X && q.role <= Z)
            point[q.role - X] = value;
          continue;
        }
        const double count = scalar(q.count_type, what);
        if(count < 0)
          throw Soup_error(what.str() + ": negative list count " + std::to_string(std::int64_t(count)));
        const std::uint64_t n = std::uint64_t(count);
        if(n > (bytes_left() + (ascii_ ? 1 : 0)) / (ascii_ ? 2 : size_of(q.type)))
          throw Soup_error(what.str() + ": a list of " + std::to_string(n) + " values, more than the " +
                           std::to_string(bytes_left()) + " bytes left hold");
        if(q.role == INDICES) // the values are not seen yet: the vector grows with them past that
          polygon.reserve(std::size_t((std::min)(n, std::uint64_t(1024))));
        for(std::uint64_t k = 0; k < n; ++k)
        {
          const double index = scalar(q.type, what);
          if(q.role != INDICES)
            continue;
          if(index < 0)
            throw Soup_error("face " + std::to_string(i) + " has a negative vertex index " +
                             std::to_string(std::int64_t(index)));
          polygon.push_back(std::size_t(index));
        }
      }
      if(vertices)
      {
        if(!(std::isfinite(point[0]) && std::isfinite(point[1]) && std::isfinite(point[2])))
          throw Soup_error(non_finite(point, "vertex", std::size_t(i)));
        soup_.points.push_back(point);
      }
      else if(faces)
      {
        if(polygon.size() < 3)
          throw Soup_error("face " + std::to_string(i) + " has " + std::to_string(polygon.size()) +
                           " vertices, at least 3 are needed");
        soup_.polygons.push_back(std::move(polygon));
      }
    }
  }

  // Where a value is, for messages: built only when one is needed.
  struct Where
  {
    const Element* e;
    std::uint64_t i;
    const Property* q;
    std::string str() const { return e->name + " " + std::to_string(i) + ", property " + q->name; }
  };

  // One value of type t: every integer type fits a double exactly.
  double scalar(Type t, const Where& what)
  {
    return ascii_ ? ascii_scalar(t, what) : binary_scalar(t, what);
  }

  double binary_scalar(Type t, const Where& what)
  {
    const std::size_t n = size_of(t);
    if(bytes_left() < n)
      throw Soup_error("the file ends in " + what.str());
    unsigned char b[8];
    std::memcpy(b, s_.data() + p_, n);
    p_ += n;
    const bool swap = big_endian_ != host_is_big_endian();
    if(swap)
      for(std::size_t k = 0; k < n / 2; ++k)
        std::swap(b[k], b[n - 1 - k]);
    switch(t)
    {
    case INT8: { std::int8_t v; std::memcpy(&v, b, 1); return v; }
    case UINT8: return b[0];
    case INT16: { std::int16_t v; std::memcpy(&v, b, 2); return v; }
    case UINT16: { std::uint16_t v; std::memcpy(&v, b, 2); return v; }
    case INT32: { std::int32_t v; std::memcpy(&v, b, 4); return v; }
    case UINT32: { std::uint32_t v; std::memcpy(&v, b, 4); return v; }
    case FLOAT32: { float v; std::memcpy(&v, b, 4); return v; }
    default: { double v; std::memcpy(&v, b, 8); return v; }
    }
  }

  static bool host_is_big_endian()
  {
    const std::uint16_t one = 1;
    unsigned char first;
    std::memcpy(&first, &one, 1);
    return first == 0;
  }

  double ascii_scalar(Type t, const Where& what)
  {
    while(p_ < s_.size() && is_space(s_[p_]))
      line_ += s_[p_++] == '\n';
    const char* begin = s_.data() + p_;
    while(p_ < s_.size() && !is_space(s_[p_]))
      ++p_;
    const char* end = s_.data() + p_;
    if(begin == end)
      throw Soup_error("the file ends in " + what.str());
    if(!integral(t))
    {
      double value;
      if(!parse_double(begin, end, value))
        throw Soup_error(at_line() + shown_token(begin, end) + " is not a number (" + what.str() + ")");
      // a float property holds a float, as in a binary file and in CGAL's reader
      return t == FLOAT32 ? double(float(value)) : value;
    }
    static const double lowest[] = {-128, 0, -32768, 0, -2147483648.0, 0};
    static const double highest[] = {127, 255, 32767, 65535, 2147483647.0, 4294967295.0};
    std::int64_t value;
    if(!parse_integer(begin, end, value) || double(value) < lowest[t] || double(value) > highest[t])
      throw Soup_error(at_line() + shown_token(begin, end) + " is not an integer of the property's type (" + what.str() + ")");
    return double(value);
  }
};

inline Polygon_soup read_PLY_soup(const std::string& bytes) { return Ply_soup_reader(bytes).read(); }

} // namespace internal
} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_IO_INTERNAL_PLY_SOUP_H
