// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_IO_READ_MESH_H
#define CGAL_MESH_SALIENCY_IO_READ_MESH_H

#include <CGAL/license/Mesh_saliency.h>

#include <CGAL/Mesh_saliency/IO/internal/obj_soup.h>
#include <CGAL/Mesh_saliency/IO/internal/off_check.h>
#include <CGAL/Mesh_saliency/IO/internal/ply_soup.h>
#include <CGAL/Mesh_saliency/IO/internal/read_steps.h>
#include <CGAL/Mesh_saliency/IO/internal/stl_soup.h>

#include <CGAL/IO/OFF.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/IO/OFF.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <new>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace CGAL {
namespace Mesh_saliency {

/*!
  \ingroup PkgMeshSaliencyRef

  A file that `read_polygon_mesh_checked()` refuses or cannot read. `what()` is of the form
  `FILE: problem`, for instance `m.off: COFF vertex line 12 has 4 values, expected 3 plus 0, 1,
  3 or 4 for the colour`.
*/
class Mesh_read_error : public std::runtime_error
{
public:
  /// \cond SKIP_IN_MANUAL
  using std::runtime_error::runtime_error;
  /// \endcond
};

/*!
  \ingroup PkgMeshSaliencyRef

  What `read_polygon_mesh_checked()` may do to the polygons of a file.
*/
struct Mesh_read_options
{
  /// if the file is not a valid polygon mesh as it is, read it as a polygon soup, repair and
  /// orient it as `CGAL::Polygon_mesh_processing::IO::read_polygon_mesh()` does
  bool repair = false;
  /// triangulate the faces that are not triangles: a polygon convex in its plane as a fan, a
  /// non-convex one of at most 64 corners whose edges do not cross (seen along its normal) with
  /// `CGAL::Polygon_mesh_processing::triangulate_face()`; a file with any other polygon (with
  /// coincident corners, without area, crossing itself) is refused
  bool triangulate = false;
};

/*!
  \ingroup PkgMeshSaliencyRef

  The problem that makes the OFF file `bytes` unfit for \cgal's OFF reader, or an empty
  string. The check is a strict grammar (the OFF variants `OFF`, `COFF`, `NOFF`, `STCOFF`,
  `4OFF`, `nOFF` of dimension 3 and their combinations, ASCII and binary): every value is a
  plain decimal number, a vertex line has exactly the values its header announces, colours
  are in range, a face has at least 3 vertices and whole indices in range, and the counts of
  the header fit in the file. It refuses the inputs on which \cgal 5.5's OFF reader reads
  out of bounds, overflows or allocates what a header announces (`STOFF` without colours,
  and binary `COFF`, which it misreads, among them); it reads each byte once and allocates
  nothing in proportion to the announced counts.
*/
inline std::string OFF_problem(const std::string& bytes)
{
  return internal::Off_checker(bytes).problem();
}

/*!
  \ingroup PkgMeshSaliencyRef

  reads the OFF file whose content is `bytes` into `g` (which should be empty), after
  `OFF_problem()` found nothing wrong, with \cgal's reader (`CGAL::IO::read_OFF()`), then
  repairs and triangulates as `options` say. `name` is the file name used in messages.

  \tparam PolygonMesh a model of `MutableFaceGraph` with an internal point property map

  \returns what was done to the file's polygons to make the mesh, one sentence each; empty
           when the mesh is the file as it is
  \throws Mesh_read_error naming the problem, when the file is refused or \cgal's reader
          fails; `g` is then empty
*/
template <class PolygonMesh>
std::vector<std::string> read_OFF_checked(const std::string& bytes, const std::string& name, PolygonMesh& g,
                                          const Mesh_read_options& options = Mesh_read_options())
{
  const std::string problem = OFF_problem(bytes);
  if(!problem.empty())
    throw Mesh_read_error(name + ": " + problem);
  return internal::read_and_repair<PolygonMesh, Mesh_read_error>(
    g, name, options.repair, options.triangulate,
    [&](PolygonMesh& m) {
      std::istringstream in(bytes);
      return CGAL::IO::read_OFF(in, m);
    },
    [&](auto& points, auto& polygons) {
      std::istringstream in(bytes);
      return CGAL::IO::read_OFF(in, points, polygons);
    });
}

namespace internal {

// The soup of a checked PLY, OBJ or STL reader, made a mesh as CGAL's readers would (one vertex
// per point, the faces in file order) when it is one as it is, else repaired as `options` say.
template <class PolygonMesh>
std::vector<std::string> read_soup_checked(Polygon_soup& soup, const std::string& name, PolygonMesh& g,
                                           const Mesh_read_options& options)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  using Point = typename boost::property_traits<
    typename boost::property_map<PolygonMesh, CGAL::vertex_point_t>::type>::value_type;
  std::vector<Point> points;
  points.reserve(soup.points.size());
  for(const auto& p : soup.points)
    points.emplace_back(p[0], p[1], p[2]);
  soup.points = {};
  return read_and_repair<PolygonMesh, Mesh_read_error>(
    g, name, options.repair, options.triangulate,
    [&](PolygonMesh& m) {
      if(!PMP::is_polygon_soup_a_polygon_mesh(soup.polygons))
        return false;
      PMP::polygon_soup_to_polygon_mesh(points, soup.polygons, m);
      return true;
    },
    [&](std::vector<Point>& out_points, std::vector<std::vector<std::size_t>>& out_polygons) {
      out_points = std::move(points);
      out_polygons = std::move(soup.polygons);
      return true;
    });
}

// The lower-case extension of `fname`, with its dot ("" when there is none).
inline std::string lower_extension(const std::string& fname)
{
  const std::size_t slash = fname.find_last_of('/'), dot = fname.find_last_of('.');
  std::string extension = dot == std::string::npos || (slash != std::string::npos && dot < slash) ? "" : fname.substr(dot);
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return extension;
}

// The reading of read_polygon_mesh_checked() once the file's bytes are in memory; `extension`
// (".off", ".ply", ".obj" or ".stl") says the format. The fuzzer's way in.
template <class PolygonMesh>
std::vector<std::string> read_bytes_checked(const std::string& bytes, const std::string& extension,
                                            const std::string& name, PolygonMesh& g, const Mesh_read_options& options)
{
  if(extension == ".off")
    return read_OFF_checked(bytes, name, g, options);
  Polygon_soup soup;
  try
  {
    if(extension == ".ply")
      soup = read_PLY_soup(bytes);
    else if(extension == ".obj")
      soup = read_OBJ_soup(bytes);
    else if(extension == ".stl")
      soup = read_STL_soup(bytes);
    else
      throw Soup_error("the format " + (extension.empty() ? std::string("(no extension)") : "'" + extension + "'") +
                       " is not read: the programs read OFF, PLY, OBJ and STL files, each checked before a mesh is "
                       "made of it (CGAL's other readers, GOCAD .ts among them, are not checked)");
  }
  catch(const Soup_error& e)
  {
    throw Mesh_read_error(name + ": " + e.what());
  }
  catch(const std::bad_alloc&)
  {
    throw Mesh_read_error(name + ": not enough memory to read it");
  }
  return read_soup_checked(soup, name, g, options);
}

} // namespace internal

/*!
  \ingroup PkgMeshSaliencyRef

  reads the polygon mesh file `fname` into `g` (which should be empty), then repairs and
  triangulates as `options` say. The format is the extension's (any case): OFF, PLY (ASCII and
  binary), OBJ and STL (ASCII and binary); every other extension is refused. Each file is
  checked before a mesh is made of it: an OFF file by `read_OFF_checked()`; a PLY, OBJ or STL
  file is read by the package's own reader into a polygon soup whose indices are all in range,
  coordinates finite and counts held by the file's bytes (nothing is allocated from an announced
  count the file cannot hold), then made a mesh as CGAL's readers would (the faces in file
  order) when it is one as it is, else repaired as
  `CGAL::Polygon_mesh_processing::IO::read_polygon_mesh()` does. Polygons that pass through a
  vertex more than once are split in linear time.

  \tparam PolygonMesh a model of `MutableFaceGraph` with an internal point property map

  \returns what was done to the file's polygons to make the mesh, one sentence each; empty
           when the mesh is the file as it is
  \throws Mesh_read_error naming the file and the problem, when the file does not exist, is
          not a regular file (a directory, a device, a FIFO), cannot be read, is refused, or
          has no faces; `g` is then empty
*/
template <class PolygonMesh>
std::vector<std::string> read_polygon_mesh_checked(const std::string& fname, PolygonMesh& g,
                                                   const Mesh_read_options& options = Mesh_read_options())
{
  std::string bytes;
  {
    std::error_code error;
    const std::filesystem::file_status status = std::filesystem::status(fname, error);
    if(status.type() == std::filesystem::file_type::not_found)
      throw Mesh_read_error(fname + ": no such file");
    if(error || status.type() != std::filesystem::file_type::regular)
      throw Mesh_read_error(fname + ": not a regular file (a directory, a device or a FIFO), not read");
    std::ifstream in(fname, std::ios::binary);
    if(!in)
      throw Mesh_read_error(fname + ": cannot open the file");
    try
    {
      bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    catch(const std::exception&)
    {
      throw Mesh_read_error(fname + ": cannot read the file");
    }
    if(in.bad())
      throw Mesh_read_error(fname + ": cannot read the file");
  }
  return internal::read_bytes_checked(bytes, internal::lower_extension(fname), fname, g, options);
}

} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_IO_READ_MESH_H
