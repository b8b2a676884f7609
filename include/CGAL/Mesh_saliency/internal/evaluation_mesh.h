// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_INTERNAL_EVALUATION_MESH_H
#define CGAL_MESH_SALIENCY_INTERNAL_EVALUATION_MESH_H

#include <CGAL/license/Mesh_saliency.h>

// The part of a mesh the segmentation metrics need, copied once into plain
// arrays indexed by face and vertex index: every metric of one comparison,
// and every comparison of one model in the benchmark, then shares it, and
// Surface_mesh and Polyhedron_3 run the same numeric code.

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/number_utils.h>

#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <boost/graph/graph_traits.hpp>

#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_saliency {
namespace internal {

constexpr std::size_t no_face = (std::numeric_limits<std::size_t>::max)();

struct Evaluation_edge_length
{
  double length;
};

// Directed (both ways) vertex graph of the mesh, weighted by Euclidean edge length.
typedef boost::compressed_sparse_row_graph<boost::directedS, boost::no_property,
                                           Evaluation_edge_length>
  Evaluation_vertex_graph;

struct Evaluation_edge
{
  std::size_t v0, v1; // vertex indices
  std::size_t f0, f1; // face indices, `no_face` on the border
};

struct Evaluation_mesh
{
  std::size_t number_of_vertices = 0;
  std::vector<double> face_areas; // indexed by face index
  double total_area = 0;
  // Area-weighted mean distance of the face centroids to the area-weighted
  // centroid of the surface: the length unit of the cut discrepancy.
  double average_radius = 0;
  std::vector<Evaluation_edge> edges;
  Evaluation_vertex_graph graph;

  std::size_t number_of_faces() const { return face_areas.size(); }
};

// Face indices of `tm` as a dense vector in `faces(tm)` order, checked to be a
// permutation of 0..n-1: the metrics index arrays with them.
template <class TriangleMesh, class FaceIndexMap>
std::vector<std::size_t> checked_face_indices(const TriangleMesh& tm, FaceIndexMap fim)
{
  const std::size_t n = static_cast<std::size_t>(num_faces(tm));
  std::vector<std::size_t> result;
  result.reserve(n);
  std::vector<bool> seen(n, false);
  for(auto f : faces(tm))
  {
    const std::size_t i = static_cast<std::size_t>(get(fim, f));
    if(i >= n || seen[i])
      throw std::invalid_argument("Mesh_saliency evaluation: the face index map is not a "
                                  "bijection onto 0.." + std::to_string(n) + "-1");
    seen[i] = true;
    result.push_back(i);
  }
  if(result.size() != n)
    throw std::invalid_argument("Mesh_saliency evaluation: num_faces() disagrees with faces() (a "
                                "CGAL::Surface_mesh with removed elements needs collect_garbage() first)");
  return result;
}

template <class TriangleMesh>
void check_triangle_mesh(const TriangleMesh& tm)
{
  if(faces(tm).empty())
    throw std::invalid_argument("Mesh_saliency evaluation: the mesh has no face");
  if(!CGAL::is_triangle_mesh(tm))
    throw std::invalid_argument("Mesh_saliency evaluation: the mesh is not a triangle mesh");
}

template <class TriangleMesh, class NamedParameters>
Evaluation_mesh make_evaluation_mesh(const TriangleMesh& tm, const NamedParameters& np,
                                     bool with_vertex_graph = true)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GetGeomTraits<TriangleMesh, NamedParameters>::type Traits;
  typedef typename Traits::Point_3 Point_3;

  check_triangle_mesh(tm);

  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  const Traits traits = choose_parameter<Traits>(get_parameter(np, CGAL::internal_np::geom_traits));
  const auto fim = CGAL::get_initialized_face_index_map(tm, np);
  const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);

  Evaluation_mesh m;
  const std::size_t n = static_cast<std::size_t>(num_faces(tm));
  m.number_of_vertices = static_cast<std::size_t>(num_vertices(tm));
  for(auto v : vertices(tm))
    if(static_cast<std::size_t>(get(vim, v)) >= m.number_of_vertices)
      throw std::invalid_argument("Mesh_saliency evaluation: a vertex index is out of range");

  const std::vector<std::size_t> face_index = checked_face_indices(tm, fim);
  m.face_areas.assign(n, 0.);
  std::vector<double> centroids(3 * n, 0.);
  double sx = 0, sy = 0, sz = 0;
  std::size_t k = 0;
  for(auto f : faces(tm))
  {
    const std::size_t i = face_index[k++];
    const double a = CGAL::to_double(CGAL::Polygon_mesh_processing::face_area(f, tm, np));
    const auto h = halfedge(f, tm);
    const Point_3 c = traits.construct_centroid_3_object()(
      get(vpm, source(h, tm)), get(vpm, target(h, tm)), get(vpm, target(next(h, tm), tm)));
    centroids[3 * i] = CGAL::to_double(c.x());
    centroids[3 * i + 1] = CGAL::to_double(c.y());
    centroids[3 * i + 2] = CGAL::to_double(c.z());
    m.face_areas[i] = a;
    m.total_area += a;
    sx += a * centroids[3 * i];
    sy += a * centroids[3 * i + 1];
    sz += a * centroids[3 * i + 2];
  }
  if(!(m.total_area > 0) || !std::isfinite(m.total_area))
    throw std::invalid_argument("Mesh_saliency evaluation: the mesh area is zero or not finite");
  sx /= m.total_area;
  sy /= m.total_area;
  sz /= m.total_area;
  for(std::size_t i = 0; i < n; ++i)
  {
    const double dx = centroids[3 * i] - sx, dy = centroids[3 * i + 1] - sy,
                 dz = centroids[3 * i + 2] - sz;
    m.average_radius += m.face_areas[i] * std::sqrt(dx * dx + dy * dy + dz * dz);
  }
  m.average_radius /= m.total_area;

  std::vector<std::pair<std::size_t, std::size_t>> arcs;
  std::vector<Evaluation_edge_length> lengths;
  m.edges.reserve(static_cast<std::size_t>(num_edges(tm)));
  arcs.reserve(2 * static_cast<std::size_t>(num_edges(tm)));
  lengths.reserve(arcs.capacity());
  if(!with_vertex_graph)
    return m;
  for(auto e : edges(tm))
  {
    const auto h = halfedge(e, tm);
    const auto f0 = face(h, tm), f1 = face(opposite(h, tm), tm);
    Evaluation_edge ee;
    ee.v0 = static_cast<std::size_t>(get(vim, source(h, tm)));
    ee.v1 = static_cast<std::size_t>(get(vim, target(h, tm)));
    ee.f0 = f0 == GT::null_face() ? no_face : static_cast<std::size_t>(get(fim, f0));
    ee.f1 = f1 == GT::null_face() ? no_face : static_cast<std::size_t>(get(fim, f1));
    m.edges.push_back(ee);
    const double l = CGAL::to_double(CGAL::approximate_sqrt(
      traits.compute_squared_distance_3_object()(get(vpm, source(h, tm)), get(vpm, target(h, tm)))));
    arcs.emplace_back(ee.v0, ee.v1);
    lengths.push_back(Evaluation_edge_length{l});
    arcs.emplace_back(ee.v1, ee.v0);
    lengths.push_back(Evaluation_edge_length{l});
  }
  m.graph = Evaluation_vertex_graph(boost::edges_are_unsorted_multi_pass, arcs.begin(), arcs.end(),
                                    lengths.begin(), m.number_of_vertices);
  return m;
}

} // namespace internal
} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_INTERNAL_EVALUATION_MESH_H
