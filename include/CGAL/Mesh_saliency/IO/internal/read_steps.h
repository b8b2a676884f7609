// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_IO_INTERNAL_READ_STEPS_H
#define CGAL_MESH_SALIENCY_IO_INTERNAL_READ_STEPS_H

#include <CGAL/license/Mesh_saliency.h>

#include <CGAL/Mesh_saliency/IO/internal/triangulate_polygons.h>

#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <cstddef>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_saliency {
namespace internal {

// Splits each polygon that passes through a vertex more than once into polygons that do not
// (the loop between two passes, and what is left), in time linear in the polygons' sizes:
// CGAL's split_pinched_polygons_in_polygon_soup() starts its scan over after each split, which
// is quadratic (a polygon of 300,000 references took 10 s, 1.5 million more than 120 s). The
// points must have been merged (one index per position) and consecutive repeats are dropped,
// as repair_polygon_soup() would. Returns the number of polygons split; the loops are added at
// the end, a polygon reduced to fewer than 3 vertices is left for the repair to remove.
inline std::size_t split_pinched_polygons(std::vector<std::vector<std::size_t>>& polygons, std::size_t number_of_points)
{
  constexpr std::size_t absent = std::size_t(-1);
  std::vector<std::size_t> position(number_of_points, absent), walk;
  std::vector<std::vector<std::size_t>> loops;
  std::size_t split = 0;
  for(std::vector<std::size_t>& polygon : polygons)
  {
    if(polygon.size() <= 3)
      continue;
    walk.clear();
    const std::size_t loops_before = loops.size();
    for(std::size_t v : polygon)
    {
      if(!walk.empty() && walk.back() == v)
        continue;
      if(position[v] == absent)
      {
        position[v] = walk.size();
        walk.push_back(v);
        continue;
      }
      // the loop since v's last pass is a polygon of its own; the walk goes on from v
      const std::size_t from = position[v];
      loops.emplace_back(walk.begin() + std::ptrdiff_t(from), walk.end());
      for(std::size_t k = from + 1; k < walk.size(); ++k)
        position[walk[k]] = absent;
      walk.resize(from + 1);
    }
    for(std::size_t v : walk)
      position[v] = absent;
    if(loops.size() > loops_before)
    {
      polygon = walk;
      ++split;
    }
  }
  for(std::vector<std::size_t>& loop : loops)
    polygons.push_back(std::move(loop));
  return split;
}

// The steps of CGAL::Polygon_mesh_processing::IO::read_polygon_mesh() (read the soup, repair,
// orient, check, convert), done here because that function reads from a file name only and
// does not say what it changed. The mesh is first read as it is, so that a file that is a
// valid polygon mesh gives exactly what CGAL::IO::read_polygon_mesh() gives.
template <class PolygonMesh, class Error, class Direct, class Soup>
std::vector<std::string> read_and_repair(PolygonMesh& g, const std::string& name, bool repair, bool triangulate,
                                         Direct direct, Soup soup)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  using Point = typename boost::property_traits<
    typename boost::property_map<PolygonMesh, CGAL::vertex_point_t>::type>::value_type;
  std::vector<std::string> notes;
  bool read = false;
  try
  {
    read = direct(g);
  }
  catch(const Error&)
  {
    CGAL::clear(g); // the documented state after a refusal
    throw;
  }
  if(!read)
  {
    CGAL::clear(g);
    if(!repair)
      throw Error(name + ": CGAL's reader cannot make a polygon mesh of it (malformed, or its faces are not a "
                         "consistently oriented 2-manifold)");
    std::vector<Point> points;
    std::vector<std::vector<std::size_t>> polygons;
    if(!soup(points, polygons))
      throw Error(name + ": CGAL's reader cannot read it, not even as a polygon soup");
    const std::size_t points_read = points.size(), polygons_read = polygons.size();
    PMP::merge_duplicate_points_in_polygon_soup(points, polygons);
    const std::size_t split = split_pinched_polygons(polygons, points.size());
    const std::size_t polygons_split = polygons.size();
    PMP::repair_polygon_soup(points, polygons);
    std::string note = "not a polygon mesh as it is: read as a polygon soup of " + std::to_string(points_read) +
                       " points and " + std::to_string(polygons_read) + " polygons and repaired (";
    if(split > 0)
      note += std::to_string(split) + " polygons through a vertex more than once split into " +
              std::to_string(polygons_split - polygons_read + split) + ", ";
    note += std::to_string(points_read - points.size()) + " duplicate or unused points and " +
            std::to_string(polygons_split - polygons.size()) + " degenerate or duplicate polygons removed)";
    notes.push_back(note);
    const std::vector<std::vector<std::size_t>> before = polygons;
    const std::size_t points_before = points.size();
    const bool manifold = PMP::orient_polygon_soup(points, polygons);
    std::size_t reversed = 0;
    for(std::size_t i = 0; i < polygons.size() && i < before.size(); ++i)
      reversed += polygons[i] != before[i];
    notes.push_back("soup oriented: " + std::to_string(reversed) + " polygons changed" +
                    (manifold ? std::string()
                              : ", " + std::to_string(points.size() - points_before) +
                                  " points duplicated at non-manifold vertices or edges"));
    if(!PMP::is_polygon_soup_a_polygon_mesh(polygons))
      throw Error(name + ": even repaired and oriented, its polygons do not make a polygon mesh");
    PMP::polygon_soup_to_polygon_mesh(points, polygons, g);
  }
  if(triangulate && !CGAL::is_triangle_mesh(g))
  {
    std::size_t polygonal = 0;
    const std::string refused = triangulate_polygons(g, polygonal);
    if(!refused.empty())
    {
      CGAL::clear(g);
      throw Error(name + ": its non-triangular faces cannot be triangulated: " + refused);
    }
    notes.push_back(std::to_string(polygonal) + " non-triangular faces triangulated");
  }
  if(faces(g).empty())
  {
    const std::string what = vertices(g).empty() ? "no faces nor vertices" : "vertices but no faces";
    CGAL::clear(g);
    throw Error(name + ": " + what + ", nothing to segment");
  }
  return notes;
}

} // namespace internal
} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_IO_INTERNAL_READ_STEPS_H
