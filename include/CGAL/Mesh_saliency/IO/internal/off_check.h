// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_IO_INTERNAL_OFF_CHECK_H
#define CGAL_MESH_SALIENCY_IO_INTERNAL_OFF_CHECK_H

#include <CGAL/license/Mesh_saliency.h>

// A strict grammar for OFF files, a subset of what CGAL 5.5's OFF reader
// (CGAL/IO/OFF/File_header_OFF_impl.h, File_scanner_OFF.h, CGAL/IO/OFF.h) reads with the same
// meaning, chosen so that nothing in it reaches one of that reader's bugs:
// - COFF vertex and face lines whose colour count is not 0, 1, 3 or 4, or changes from one line
//   to the next (the scanner's has_vcolors()/has_fcolors() flags stay on once set), make
//   scan_color() read past the end of the line's values; STOFF without C makes scan_texture()
//   read at an uninitialised index (first_color_index is only set for COFF);
// - colour values outside [0, 255] (or [0, 1] as fractions), and negative or huge face sizes and
//   indices, are converted from double to unsigned char / int / std::size_t: undefined behaviour;
// - an edge count of 2^30 or more overflows `2 * n_h` (int) in the header parser, in ASCII
//   and binary headers alike;
// - the reader resizes its arrays to the announced counts before reading anything, and a
//   face's vector to its announced size: a count larger than the file is an allocation of
//   whatever size the header says;
// - 4OFF vertices with w = 0 fail CGAL_assertion(w != 0) or divide by zero.
// The checker allocates nothing in proportion to the counts and reads each byte once.

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_saliency {
namespace internal {

class Off_checker
{
public:
  explicit Off_checker(const std::string& bytes) : s_(bytes) {}

  // Empty when CGAL's reader may be given the bytes, else what is wrong.
  std::string problem()
  {
    std::string why = header();
    if(why.empty())
      why = binary_ ? binary_body() : ascii_body();
    return why;
  }

private:
  const std::string& s_;
  std::size_t p_ = 0;
  bool textures_ = false, colors_ = false, normals_ = false, homogeneous_ = false, dimensional_ = false;
  bool binary_ = false;
  std::uint64_t vertices_ = 0, faces_ = 0;
  std::string kind_ = "OFF";

  static bool space(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }
  static bool digit(char c) { return c >= '0' && c <= '9'; }

  // Positions asked for only grow: counting from the last one keeps the check linear.
  mutable std::size_t counted_ = 0, lines_ = 1;
  std::size_t line_of(std::size_t pos) const
  {
    if(pos < counted_)
      counted_ = 0, lines_ = 1;
    for(; counted_ < pos && counted_ < s_.size(); ++counted_)
      lines_ += s_[counted_] == '\n';
    return lines_;
  }
  std::string at_line(std::size_t pos) const { return "line " + std::to_string(line_of(pos)); }

  static std::string shown(const std::string& token)
  {
    std::string t;
    for(char c : token.substr(0, 24))
      t += (std::isprint(static_cast<unsigned char>(c)) ? c : '?');
    return "'" + t + (token.size() > 24 ? "...'" : "'");
  }

  // What CGAL's skip_comment_OFF() skips: white space and lines starting with '#'.
  void skip_comments()
  {
    for(;;)
    {
      while(p_ < s_.size() && space(s_[p_]))
        ++p_;
      if(p_ < s_.size() && s_[p_] == '#')
      {
        while(p_ < s_.size() && s_[p_] != '\n')
          ++p_;
        continue;
      }
      return;
    }
  }

  // A decimal count that fits in an int, as CGAL reads it.
  bool count(std::uint64_t& value, const char* what, std::string& why)
  {
    while(p_ < s_.size() && space(s_[p_]))
      ++p_;
    const std::size_t begin = p_;
    while(p_ < s_.size() && digit(s_[p_]))
      ++p_;
    std::size_t end = p_;
    while(end < s_.size() && !space(s_[end]))
      ++end;
    const std::string token = s_.substr(begin, end - begin);
    if(begin == p_ || (p_ < s_.size() && !space(s_[p_]) && s_[p_] != '#'))
    {
      why = "the header's " + std::string(what) + " count (" + at_line(begin) + ") is " +
            (token.empty() ? std::string("missing") : shown(token) + ", not a count") +
            (token.size() > 0 && token[0] == '-' ? " (negative)" : "");
      return false;
    }
    value = p_ - begin > 10 ? std::uint64_t(-1) : std::strtoull(token.c_str(), nullptr, 10);
    if(value > 2147483647)
    {
      why = "the header's " + std::string(what) + " count " + shown(token) + " is too large for an int";
      return false;
    }
    return true;
  }

  std::string header()
  {
    skip_comments();
    if(p_ == s_.size())
      return "no OFF header: the file is empty";
    const std::size_t begin = p_;
    while(p_ < s_.size() && std::isalnum(static_cast<unsigned char>(s_[p_])))
      ++p_;
    const std::string keyword = s_.substr(begin, p_ - begin);
    std::size_t j = 0;
    auto take = [&](const char* prefix) {
      const std::size_t n = std::char_traits<char>::length(prefix);
      if(keyword.compare(j, n, prefix) != 0)
        return false;
      j += n;
      return true;
    };
    textures_ = take("ST");
    colors_ = take("C");
    normals_ = take("N");
    homogeneous_ = take("4");
    dimensional_ = take("n");
    if(keyword.size() != j + 3 || keyword.compare(j, 3, "OFF") != 0)
    {
      std::size_t end = begin;
      while(end < s_.size() && !space(s_[end]))
        ++end;
      return "not an OFF file: it starts with " + shown(s_.substr(begin, end - begin)) +
             ", not OFF, COFF, NOFF, STOFF, 4OFF, nOFF or a combination such as STCNOFF";
    }
    kind_ = keyword;
    if(p_ == s_.size() || !space(s_[p_]))
      return "the header " + kind_ + " is not followed by white space";
    ++p_; // CGAL's header parser consumes the character after the keyword
    if(textures_ && !colors_)
      return kind_ + " (texture coordinates without colours) is refused: CGAL 5.5's reader then reads "
                     "the texture coordinates at an uninitialised position (File_scanner_OFF::scan_texture())";
    skip_comments();
    if(p_ < s_.size() && !digit(s_[p_]))
    {
      const std::size_t word = p_;
      while(p_ < s_.size() && std::isalnum(static_cast<unsigned char>(s_[p_])))
        ++p_;
      if(s_.compare(word, p_ - word, "BINARY") != 0 || p_ - word != 6)
      {
        std::size_t end = word;
        while(end < s_.size() && !space(s_[end]))
          ++end;
        return "after " + kind_ + " the header has " + shown(s_.substr(word, end - word)) +
               ", expected the counts or BINARY";
      }
      binary_ = true;
      if(p_ == s_.size())
        return "binary header cut short after BINARY";
      // CGAL consumes the character after BINARY, and the rest of its line if it is not '\n'.
      if(s_[p_++] != '\n')
        while(p_ < s_.size() && s_[p_++] != '\n')
        {
        }
      return binary_counts();
    }
    std::string why;
    std::uint64_t dimension = 3, edges = 0;
    if(dimensional_ && !count(dimension, "dimension", why))
      return why;
    if(!count(vertices_, "vertex", why) || !count(faces_, "face", why) || !count(edges, "edge", why))
      return why;
    if(dimension != 3)
      return "nOFF of dimension " + std::to_string(dimension) + ": only dimension 3 is read";
    if(edges >= (std::uint64_t(1) << 30))
      return "the header's edge count " + std::to_string(edges) +
             " overflows CGAL 5.5's header parser (2 * edges as int)";
    // The shortest vertex line, "0 0 0\n", takes 6 bytes, the shortest face line 8.
    const std::uint64_t rest = s_.size() - p_;
    if(vertices_ * 6 + faces_ * 8 > rest + 2)
      return "the header announces " + std::to_string(vertices_) + " vertices and " + std::to_string(faces_) +
             " faces, but the file has only " + std::to_string(rest) + " bytes after it";
    return "";
  }

  std::uint32_t word32(std::size_t at) const
  {
    std::uint32_t w = 0;
    for(int k = 0; k < 4; ++k)
      w = (w << 8) | static_cast<unsigned char>(s_[at + k]);
    return w;
  }
  std::int32_t int32(std::size_t at) const
  {
    const std::uint32_t w = word32(at);
    return w <= 0x7fffffffu ? std::int32_t(w) : std::int32_t(-std::int64_t(~w) - 1);
  }
  float float32(std::size_t at) const
  {
    const std::uint32_t w = word32(at);
    float f;
    static_assert(sizeof(f) == 4, "32-bit float");
    std::memcpy(&f, &w, 4);
    return f;
  }

  std::size_t vertex_floats() const
  {
    const std::size_t h = homogeneous_ ? 1 : 0;
    return 3 + h + (normals_ ? 3 + h : 0) + (textures_ ? 2 + h : 0);
  }

  std::string binary_counts()
  {
    if(colors_)
      return "binary " + kind_ + " is refused: CGAL 5.5's reader does not read the colours of binary OFF, "
                                 "it takes them for the next coordinates";
    const std::size_t words = dimensional_ ? 4 : 3;
    if(s_.size() - p_ < 4 * words)
      return "binary header cut short: " + std::to_string(words) + " counts of 4 bytes expected";
    if(dimensional_)
    {
      if(int32(p_) != 3)
        return "binary nOFF of dimension " + std::to_string(int32(p_)) + ": only dimension 3 is read";
      p_ += 4;
    }
    const std::int32_t v = int32(p_), f = int32(p_ + 4), e = int32(p_ + 8);
    p_ += 12;
    if(v < 0 || f < 0)
      return "binary header announces " + std::to_string(v) + " vertices and " + std::to_string(f) +
             " faces: a count is negative";
    if(e < 0 || e >= (1 << 30))
      return "binary header's edge count " + std::to_string(e) +
             " is out of [0, 2^30): CGAL 5.5's header parser computes 2 * edges as int";
    vertices_ = std::uint64_t(v);
    faces_ = std::uint64_t(f);
    // The smallest face takes 16 bytes: its size and three indices.
    const std::uint64_t rest = s_.size() - p_, need = vertices_ * 4 * vertex_floats() + faces_ * 16;
    if(need > rest)
      return "binary header announces " + std::to_string(vertices_) + " vertices and " + std::to_string(faces_) +
             " faces (at least " + std::to_string(need) + " bytes), but the file has only " + std::to_string(rest) +
             " bytes after it";
    return "";
  }

  std::string binary_body()
  {
    const std::size_t h = homogeneous_ ? 1 : 0, floats = vertex_floats();
    for(std::uint64_t i = 0; i < vertices_; ++i, p_ += 4 * floats)
      for(std::size_t k = 0; k < floats; ++k)
      {
        const float x = float32(p_ + 4 * k);
        if(!std::isfinite(x))
          return "binary vertex " + std::to_string(i) + " has a value that is not a finite number";
        // w of the point, of the normal and of the texture coordinates
        const bool w = h && (k == 3 || (normals_ && k == 7) || (textures_ && k + 1 == floats));
        if(w && x == 0)
          return "binary vertex " + std::to_string(i) + " has a homogeneous coordinate 0";
      }
    for(std::uint64_t i = 0; i < faces_; ++i)
    {
      if(s_.size() - p_ < 4)
        return "binary face " + std::to_string(i) + " is cut short by the end of the file";
      const std::int32_t n = int32(p_);
      p_ += 4;
      if(n < 3)
        return "binary face " + std::to_string(i) + " has " + std::to_string(n) + " vertices; a face needs 3";
      if(std::uint64_t(n) > (s_.size() - p_) / 4)
        return "binary face " + std::to_string(i) + " announces " + std::to_string(n) +
               " vertices, more than the rest of the file holds";
      for(std::int32_t k = 0; k < n; ++k, p_ += 4)
      {
        const std::int32_t id = int32(p_);
        if(id < 0 || std::uint64_t(id) >= vertices_)
          return "binary face " + std::to_string(i) + " has vertex index " + std::to_string(id) + ", out of [0, " +
                 std::to_string(vertices_) + ")";
      }
    }
    return "";
  }

  // The values of the next line as CGAL's scanner takes it: after white space and comment
  // lines, up to the end of the line or a '#'. A value is a plain decimal number, which CGAL's
  // iformat(double) reads whole, as strtod does.
  struct Line
  {
    std::size_t begin = 0;
    std::vector<double> values;
    std::vector<bool> integral; // written without '.', exponent or sign
  };

  std::string next_line(Line& line, const char* element, std::uint64_t index)
  {
    auto what = [&] { return kind_ + " " + element + " " + std::to_string(index); };
    skip_comments();
    line.begin = p_;
    line.values.clear();
    line.integral.clear();
    if(p_ == s_.size())
      return "the file ends before " + what();
    std::size_t end = s_.find('\n', p_);
    if(end == std::string::npos)
      end = s_.size();
    // '#' is looked for in this line only: searching the rest of the file made the check
    // quadratic (100k faces: 4 s).
    const std::size_t stop = std::size_t(std::find(s_.begin() + p_, s_.begin() + end, '#') - s_.begin());
    std::size_t q = p_;
    p_ = end;
    while(q < stop)
    {
      while(q < stop && space(s_[q]))
        ++q;
      if(q == stop)
        break;
      const std::size_t t = q;
      while(q < stop && !space(s_[q]))
        ++q;
      const std::string token = s_.substr(t, q - t);
      bool integral = true;
      if(!plain_number(token, integral))
        return what() + " (" + at_line(line.begin) + ") has " + shown(token) + ", not a number";
      errno = 0;
      const double d = std::strtod(token.c_str(), nullptr);
      if(errno == ERANGE || !std::isfinite(d))
        return what() + " (" + at_line(line.begin) + ") has " + shown(token) + ", out of the range of double";
      line.values.push_back(d);
      line.integral.push_back(integral);
    }
    return "";
  }

  // [+-]? (digits [. digits?] | . digits) ([eE] [+-]? digits)?
  static bool plain_number(const std::string& t, bool& integral)
  {
    std::size_t i = 0, digits = 0;
    integral = true;
    if(i < t.size() && (t[i] == '+' || t[i] == '-'))
    {
      integral = false;
      ++i;
    }
    while(i < t.size() && digit(t[i]))
      ++i, ++digits;
    if(i < t.size() && t[i] == '.')
    {
      integral = false;
      ++i;
      while(i < t.size() && digit(t[i]))
        ++i, ++digits;
    }
    if(digits == 0)
      return false;
    if(i < t.size() && (t[i] == 'e' || t[i] == 'E'))
    {
      integral = false;
      ++i;
      if(i < t.size() && (t[i] == '+' || t[i] == '-'))
        ++i;
      std::size_t e = 0;
      while(i < t.size() && digit(t[i]))
        ++i, ++e;
      if(e == 0)
        return false;
    }
    return i == t.size();
  }

  // Colour values as CGAL's scan_color() converts them: integers in [0, 255], else fractions
  // in [0, 1] scaled by 255; one value is an index in a colour map (clamped to 148 by CGAL).
  static bool fit_color(const std::vector<double>& v, std::size_t first, std::size_t n)
  {
    bool integers = true;
    for(std::size_t k = first; k < first + n && k < first + 3; ++k)
    {
      if(v[k] < 0 || v[k] > 255)
        return false;
      integers = integers && std::floor(v[k]) == v[k];
    }
    if(n == 1 || integers)
      return true;
    for(std::size_t k = first; k < first + 3; ++k)
      if(v[k] > 1)
        return false;
    return true;
  }

  static std::string colour_counts() { return "0, 1, 3 or 4"; }

  std::string ascii_body()
  {
    const std::size_t h = homogeneous_ ? 1 : 0;
    const std::size_t base = 3 + h, normal = normals_ ? 3 + h : 0, texture = textures_ ? 2 + h : 0;
    const std::size_t fixed = base + normal + texture;
    std::size_t vertex_colors = std::size_t(-1), face_colors = std::size_t(-1);
    Line line;
    for(std::uint64_t i = 0; i < vertices_; ++i)
    {
      std::string why = next_line(line, "vertex", i);
      if(!why.empty())
        return why;
      const std::size_t n = line.values.size();
      auto where = [&] { return kind_ + " vertex line " + std::to_string(line_of(line.begin)); };
      if(!colors_)
      {
        if(n != fixed)
          return where() + " has " + std::to_string(n) + " values, expected " + std::to_string(fixed);
      }
      else
      {
        const std::size_t c = n >= fixed ? n - fixed : std::size_t(-1);
        if(c == std::size_t(-1) || c == 2 || c > 4)
          return where() + " has " + std::to_string(n) + " values, expected " + std::to_string(fixed) + " plus " +
                 colour_counts() + " for the colour";
        if(vertex_colors != std::size_t(-1) && c != vertex_colors)
          return where() + " has " + std::to_string(c) + " colour values, the vertex lines before it " +
                 std::to_string(vertex_colors);
        vertex_colors = c;
        if(c > 0 && !fit_color(line.values, base + normal, c))
          return where() + " has a colour value outside [0, 255] (or [0, 1] as fractions)";
      }
      if(h && (line.values[3] == 0 || (normals_ && line.values[7] == 0) || (textures_ && line.values[n - 1] == 0)))
        return where() + " has a homogeneous coordinate 0";
    }
    for(std::uint64_t i = 0; i < faces_; ++i)
    {
      std::string why = next_line(line, "face", i);
      if(!why.empty())
        return why;
      auto where = [&] { return kind_ + " face line " + std::to_string(line_of(line.begin)); };
      const std::size_t n = line.values.size();
      if(n == 0)
        return where() + " is empty";
      if(!line.integral[0] || line.values[0] < 3)
        return where() + " announces " + shown_number(line.values[0]) + " vertices; a face needs a whole number of "
                       "at least 3";
      if(line.values[0] > double(n - 1))
        return where() + " announces " + shown_number(line.values[0]) + " vertices but has " +
               std::to_string(n - 1) + " indices";
      const std::size_t size = std::size_t(line.values[0]);
      for(std::size_t k = 1; k <= size; ++k)
      {
        if(line.values[k] < 0)
          return where() + " has the negative vertex index " + shown_number(line.values[k]);
        if(!line.integral[k] || line.values[k] >= double(vertices_))
          return where() + " has vertex index " + shown_number(line.values[k]) + ", not a whole number in [0, " +
                 std::to_string(vertices_) + ")";
      }
      if(colors_)
      {
        const std::size_t c = n - 1 - size;
        if(c == 2 || c > 4)
          return where() + " has " + std::to_string(c) + " values after its indices, expected " + colour_counts() +
                 " for the colour";
        if(face_colors != std::size_t(-1) && c != face_colors)
          return where() + " has " + std::to_string(c) + " colour values, the face lines before it " +
                 std::to_string(face_colors);
        face_colors = c;
        if(c > 0 && !fit_color(line.values, 1 + size, c))
          return where() + " has a colour value outside [0, 255] (or [0, 1] as fractions)";
      }
    }
    return "";
  }

  static std::string shown_number(double d)
  {
    std::string t = std::to_string(d);
    if(t.find('.') != std::string::npos)
    {
      while(t.back() == '0')
        t.pop_back();
      if(t.back() == '.')
        t.pop_back();
    }
    return t;
  }
};

} // namespace internal
} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_IO_INTERNAL_OFF_CHECK_H
