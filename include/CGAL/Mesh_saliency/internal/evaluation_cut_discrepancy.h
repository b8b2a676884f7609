// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_INTERNAL_EVALUATION_CUT_DISCREPANCY_H
#define CGAL_MESH_SALIENCY_INTERNAL_EVALUATION_CUT_DISCREPANCY_H

#include <CGAL/license/Mesh_saliency.h>

// d(v, C) for all v at once: one multi-source Dijkstra from the cut vertices
// C along the mesh edges, O(m log m), instead of one search per cut vertex.

#include <CGAL/Mesh_saliency/internal/evaluation_labels.h>
#include <CGAL/Mesh_saliency/internal/evaluation_mesh.h>

#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <optional>
#include <vector>

namespace CGAL {
namespace Mesh_saliency {
namespace internal {

// Endpoints of the interior edges whose two faces lie in different segments,
// sorted and without duplicates.
inline std::vector<std::size_t> cut_vertices(const Evaluation_mesh& m, const Dense_labels& s)
{
  std::vector<bool> is_cut(m.number_of_vertices, false);
  for(const Evaluation_edge& e : m.edges)
    if(e.f0 != no_face && e.f1 != no_face && s.label[e.f0] != s.label[e.f1])
      is_cut[e.v0] = is_cut[e.v1] = true;
  std::vector<std::size_t> result;
  for(std::size_t v = 0; v < is_cut.size(); ++v)
    if(is_cut[v])
      result.push_back(v);
  return result;
}

// Geodesic (along edges) distance of every vertex to the nearest of `sources`;
// +infinity where none is reachable. Empty when `sources` is empty.
inline std::vector<double> distances_to(const Evaluation_mesh& m,
                                        const std::vector<std::size_t>& sources)
{
  std::vector<double> distance;
  if(sources.empty())
    return distance;
  distance.assign(m.number_of_vertices, 0.);
  const auto index = get(boost::vertex_index, m.graph);
  boost::dijkstra_shortest_paths(
    m.graph, sources.begin(), sources.end(), boost::dummy_property_map(),
    boost::make_iterator_property_map(distance.begin(), index),
    get(&Evaluation_edge_length::length, m.graph), index, std::less<double>(),
    std::plus<double>(), (std::numeric_limits<double>::infinity)(), 0.,
    boost::default_dijkstra_visitor());
  return distance;
}

// Pooled mean of d(v, C2) over C1 and d(v, C1) over C2, divided by the
// average radius. Unreachable vertices (another connected component without a
// cut) are left out of the mean rather than making it infinite; a zero
// average radius (all face centroids at one point) has no length unit.
inline std::optional<double> cut_discrepancy(const Evaluation_mesh& m,
                                             const std::vector<std::size_t>& cut1,
                                             const std::vector<double>& distance_to_cut1,
                                             const std::vector<std::size_t>& cut2,
                                             const std::vector<double>& distance_to_cut2)
{
  if(cut1.empty() || cut2.empty() || !(m.average_radius > 0))
    return std::nullopt;
  double sum = 0;
  std::size_t count = 0;
  for(std::size_t v : cut1)
    if(std::isfinite(distance_to_cut2[v]))
    {
      sum += distance_to_cut2[v];
      ++count;
    }
  for(std::size_t v : cut2)
    if(std::isfinite(distance_to_cut1[v]))
    {
      sum += distance_to_cut1[v];
      ++count;
    }
  if(count == 0)
    return std::nullopt;
  return sum / double(count) / m.average_radius;
}

} // namespace internal
} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_INTERNAL_EVALUATION_CUT_DISCREPANCY_H
