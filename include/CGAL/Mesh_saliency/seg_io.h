// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_SEG_IO_H
#define CGAL_MESH_SALIENCY_SEG_IO_H

#include <CGAL/license/Mesh_saliency.h>

#include <CGAL/Mesh_saliency/IO/write_file.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <cerrno>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <istream>
#include <iterator>
#include <limits>
#include <ostream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Mesh_saliency {

/*!
  \ingroup PkgMeshSaliencyRef

  Error reading or writing a `.seg` file. `what()` names the file and, for a parse error,
  the 1-based line, in the form `FILE:LINE: message`.
*/
class Seg_io_error : public std::runtime_error
{
public:
  /// \cond SKIP_IN_MANUAL
  Seg_io_error(const std::string& file, std::size_t line, const std::string& message)
    : std::runtime_error(file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " +
                         message),
      file_(file), line_(line)
  {}
  /// \endcond

  /// The file name (or the stream name given to `read_seg()`).
  const std::string& file() const { return file_; }
  /// The 1-based line of the error; 0 when the error concerns the whole file.
  std::size_t line() const { return line_; }

private:
  std::string file_;
  std::size_t line_;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// A token as it may appear in an error message: control and non-ASCII bytes as \xHH (a NUL
// byte would end what()), and at most 40 characters.
inline std::string printable_token(const std::string& token)
{
  static const char* const hex = "0123456789abcdef";
  std::string out;
  for(std::size_t i = 0; i < token.size() && i < 40; ++i)
  {
    const unsigned char c = static_cast<unsigned char>(token[i]);
    if(c >= 0x20 && c < 0x7f)
      out += char(c);
    else
      out += std::string("\\x") + hex[c >> 4] + hex[c & 15];
  }
  return token.size() > 40 ? out + "..." : out;
}

} // namespace internal
/// \endcond

/*!
  \ingroup PkgMeshSaliencyRef

  Reads a segmentation in the Princeton benchmark's `.seg` format: one line per face, in
  the face order of the mesh file, each line the non-negative integer segment id of that
  face. Spaces, tabs and a carriage return around the number are accepted, and so is a
  missing newline at the end of the last line; nothing else.

  \param in the stream to read
  \param name the name used in error messages (usually the file name)
  \param expected_number_of_lines the number of faces of the mesh, or
    `std::size_t(-1)` to accept any number of lines

  \returns the ids in line order

  \throws Seg_io_error naming `name` and the line, when a line is empty, is not an
    integer, is negative or does not fit a `std::size_t`, or when the number of lines
    differs from `expected_number_of_lines`.
*/
inline std::vector<std::size_t>
read_seg(std::istream& in, const std::string& name,
         std::size_t expected_number_of_lines = (std::numeric_limits<std::size_t>::max)())
{
  const bool check_count = expected_number_of_lines != (std::numeric_limits<std::size_t>::max)();
  std::vector<std::size_t> ids;
  if(check_count)
    ids.reserve(expected_number_of_lines);
  std::string line;
  std::size_t number = 0;
  while(std::getline(in, line))
  {
    ++number;
    const char* const blanks = " \t\r";
    const std::size_t first = line.find_first_not_of(blanks);
    if(first == std::string::npos)
      throw Seg_io_error(name, number, "empty line, expected a segment id");
    const std::size_t last = line.find_last_not_of(blanks);
    const std::string token = line.substr(first, last - first + 1);
    if(token[0] == '-')
      throw Seg_io_error(name, number, "negative segment id '" + internal::printable_token(token) + "'");
    if(token.find_first_not_of("0123456789") != std::string::npos)
      throw Seg_io_error(name, number, "'" + internal::printable_token(token) + "' is not a non-negative integer");
    errno = 0;
    const unsigned long long value = std::strtoull(token.c_str(), nullptr, 10);
    if(errno == ERANGE || value > (std::numeric_limits<std::size_t>::max)())
      throw Seg_io_error(name, number, "segment id '" + internal::printable_token(token) + "' is too large");
    if(check_count && number > expected_number_of_lines)
      throw Seg_io_error(name, number, "more lines than the " +
                                         std::to_string(expected_number_of_lines) +
                                         " faces of the mesh");
    ids.push_back(static_cast<std::size_t>(value));
  }
  if(in.bad())
    throw Seg_io_error(name, number + 1, "read error");
  if(check_count && ids.size() != expected_number_of_lines)
    throw Seg_io_error(name, number + 1, "end of file after " + std::to_string(ids.size()) +
                                           " lines, the mesh has " +
                                           std::to_string(expected_number_of_lines) + " faces");
  return ids;
}

/*!
  \ingroup PkgMeshSaliencyRef

  Reads the `.seg` file `filename`, see `read_seg(std::istream&, const std::string&, std::size_t)`.

  \throws Seg_io_error also when the file cannot be opened.
*/
inline std::vector<std::size_t>
read_seg(const std::string& filename,
         std::size_t expected_number_of_lines = (std::numeric_limits<std::size_t>::max)())
{
  std::ifstream in(filename);
  if(!in)
    throw Seg_io_error(filename, 0, std::string("cannot open: ") + std::strerror(errno));
  return read_seg(in, filename, expected_number_of_lines);
}

/*!
  \ingroup PkgMeshSaliencyRef

  Reads the `.seg` file `filename` into a face property map of `tm`: line \f$i\f$ (1-based)
  goes to the \f$i\f$-th face of `faces(tm)`. After CGAL reads an OFF file into a
  `CGAL::Surface_mesh` or a `CGAL::Polyhedron_3` (`CGAL::IO::read_polygon_mesh()`), that is
  the face order of the file (tested).

  \tparam TriangleMesh a model of `FaceListGraph`
  \tparam FaceSegmentMap a model of `WritablePropertyMap` with
    `boost::graph_traits<TriangleMesh>::%face_descriptor` as key type and an integral value type

  \returns the number of segments, taken as the largest id plus one

  \throws Seg_io_error when the file cannot be opened, a line is malformed, the number of
    lines differs from `num_faces(tm)`, or an id does not fit the map's value type or is
    `std::numeric_limits<std::size_t>::max()` (the number of segments would overflow); the map
    is then left unchanged. Control and non-ASCII bytes of a malformed line appear in the
    message as hexadecimal escapes.
*/
template <class TriangleMesh, class FaceSegmentMap>
std::size_t read_seg(const std::string& filename, const TriangleMesh& tm, FaceSegmentMap segment_ids)
{
  typedef typename boost::property_traits<FaceSegmentMap>::value_type Id;
  static_assert(std::is_integral<Id>::value, "segment ids must be integers");
  const std::vector<std::size_t> ids =
    read_seg(filename, static_cast<std::size_t>(std::distance(faces(tm).begin(), faces(tm).end())));
  for(std::size_t i = 0; i < ids.size(); ++i)
    if(static_cast<unsigned long long>(ids[i]) >
       static_cast<unsigned long long>((std::numeric_limits<Id>::max)()))
      throw Seg_io_error(filename, i + 1, "segment id " + std::to_string(ids[i]) +
                                            " does not fit the map's value type");
    else if(ids[i] == (std::numeric_limits<std::size_t>::max)())
      throw Seg_io_error(filename, i + 1, "segment id " + std::to_string(ids[i]) +
                                            " is too large (the number of segments, largest id + 1, overflows)");
  std::size_t number_of_segments = 0, k = 0;
  for(auto f : faces(tm))
  {
    put(segment_ids, f, static_cast<Id>(ids[k]));
    number_of_segments = (std::max)(number_of_segments, ids[k] + 1);
    ++k;
  }
  return number_of_segments;
}

/*!
  \ingroup PkgMeshSaliencyRef

  Writes `ids` in the `.seg` format, one id per line.

  \tparam Id an integral type
  \throws Seg_io_error (naming `name`) when an id is negative or the stream fails.
*/
template <class Id>
void write_seg(std::ostream& out, const std::vector<Id>& ids, const std::string& name = "<stream>")
{
  static_assert(std::is_integral<Id>::value, "segment ids must be integers");
  std::size_t line = 0;
  for(const Id& id : ids)
  {
    ++line;
    if(std::is_signed<Id>::value && id < Id(0))
      throw Seg_io_error(name, line, "negative segment id " + std::to_string(id));
    out << id << '\n';
  }
  out.flush();
  if(!out)
    throw Seg_io_error(name, 0, "write error");
}

/*!
  \ingroup PkgMeshSaliencyRef

  Writes `ids` into the file `filename` in the `.seg` format, through `write_file_checked()`:
  the file is written whole or left as it was, and something that is not a regular file is
  never replaced.

  \throws Seg_io_error when the file is refused, cannot be created or written, or an id is
  negative.
*/
template <class Id>
void write_seg(const std::string& filename, const std::vector<Id>& ids)
{
  try
  {
    write_file_checked(filename, [&](std::ostream& out) {
      write_seg(out, ids, filename);
      return true;
    });
  }
  catch(const File_write_error& e)
  {
    throw Seg_io_error(filename, 0, std::string(e.what()).substr(filename.size() + 2));
  }
}

/*!
  \ingroup PkgMeshSaliencyRef

  Writes the ids of a face property map of `tm` into `filename`, one line per face in the
  order of `faces(tm)`.

  \tparam FaceSegmentMap a model of `ReadablePropertyMap` with
    `boost::graph_traits<TriangleMesh>::%face_descriptor` as key type and an integral value type

  \throws Seg_io_error when the file cannot be created or written, or an id is negative.
*/
template <class TriangleMesh, class FaceSegmentMap>
void write_seg(const std::string& filename, const TriangleMesh& tm, FaceSegmentMap segment_ids)
{
  typedef typename boost::property_traits<FaceSegmentMap>::value_type Id;
  typedef std::remove_cv_t<std::remove_reference_t<Id>> Plain_id;
  std::vector<Plain_id> ids;
  for(auto f : faces(tm))
    ids.push_back(get(segment_ids, f));
  write_seg(filename, ids);
}

} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_SEG_IO_H
