// Copyright (c) 2026 The Mesh_saliency authors.
// This file is part of the Mesh_saliency package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_IO_READ_MESH_H
#define CGAL_MESH_SALIENCY_IO_READ_MESH_H

#include <CGAL/Mesh_saliency/IO/internal/off_check.h>
#include <CGAL/Mesh_saliency/IO/internal/read_steps.h>

#include <CGAL/IO/OFF.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/boost/graph/IO/OFF.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>
#include <string>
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
  /// triangulate the faces that are not triangles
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

/*!
  \ingroup PkgMeshSaliencyRef

  reads the polygon mesh file `fname` into `g` (which should be empty), as
  `CGAL::IO::read_polygon_mesh()` does, then repairs and triangulates as `options` say.
  An OFF file (extension `.off`, any case) is read with `read_OFF_checked()`, so checked
  first; PLY, OBJ, STL and the other formats go to \cgal's readers unchecked.

  \tparam PolygonMesh a model of `MutableFaceGraph` with an internal point property map

  \returns what was done to the file's polygons to make the mesh, one sentence each; empty
           when the mesh is the file as it is
  \throws Mesh_read_error naming the file and the problem, when the file cannot be opened, is
          refused or cannot be read; `g` is then empty
*/
template <class PolygonMesh>
std::vector<std::string> read_polygon_mesh_checked(const std::string& fname, PolygonMesh& g,
                                                   const Mesh_read_options& options = Mesh_read_options())
{
  std::string extension = fname.substr(std::min(fname.size(), fname.find_last_of('.')));
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  std::ifstream in(fname, std::ios::binary);
  if(!in)
    throw Mesh_read_error(fname + ": cannot open the file");
  if(extension == ".off")
  {
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if(in.bad())
      throw Mesh_read_error(fname + ": cannot read the file");
    return read_OFF_checked(bytes, fname, g, options);
  }
  in.close();
  // CGAL's other readers report malformed input by exceptions too (std::length_error, ...).
  auto guarded = [&](auto read) {
    try
    {
      return read();
    }
    catch(const std::exception& e)
    {
      throw Mesh_read_error(fname + ": CGAL's reader failed (" + e.what() + ")");
    }
  };
  return internal::read_and_repair<PolygonMesh, Mesh_read_error>(
    g, fname, options.repair, options.triangulate,
    [&](PolygonMesh& m) { return guarded([&] { return CGAL::IO::read_polygon_mesh(fname, m); }); },
    [&](auto& points, auto& polygons) {
      return guarded([&] { return CGAL::IO::read_polygon_soup(fname, points, polygons); });
    });
}

} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_IO_READ_MESH_H
