// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_INTERNAL_SALIENT_FEATURES_H
#define CGAL_MESH_SALIENCY_INTERNAL_SALIENT_FEATURES_H

#include <CGAL/license/Mesh_saliency.h>

#include <CGAL/Mesh_saliency/internal/rings.h>

#include <vector>

namespace CGAL {
namespace Mesh_saliency {
namespace internal {

// Salient feature points (paper §5.1, Alg. 1 lines 1-5): the vertices whose saliency
// exceeds `threshold` and is the maximum over their `rings`-ring. Ties on a plateau go to the
// smallest index, so that a flat maximum gives one feature, not many.
inline std::vector<Index> salient_features(const Mesh_arrays& mesh, const std::vector<double>& saliency,
                                           double threshold, unsigned rings = 3)
{
  std::vector<Index> features;
  K_ring ring(mesh);
  for(std::size_t v = 0; v < mesh.number_of_vertices; ++v)
  {
    if(!(saliency[v] > threshold) || mesh.vertex_faces.size(v) == 0)
      continue;
    // Most vertices have a neighbour that beats them: the 1-ring, a part of the ring, tells
    // without collecting it.
    bool beaten = false;
    for(std::size_t j = mesh.vertex_neighbors.begin(v); j < mesh.vertex_neighbors.end(v) && !beaten; ++j)
    {
      const Index u = mesh.vertex_neighbors.items[j];
      beaten = saliency[u] > saliency[v] || (saliency[u] == saliency[v] && u < v);
    }
    if(beaten && rings > 0)
      continue;
    ring.collect(v, rings);
    bool is_maximum = true;
    for(std::size_t i = 1; i < ring.number_of_crowns() && is_maximum; ++i)
      for(const Index* u = ring.crown_begin(i); u != ring.crown_end(i); ++u)
        if(saliency[*u] > saliency[v] || (saliency[*u] == saliency[v] && *u < v))
        {
          is_maximum = false;
          break;
        }
    if(is_maximum)
      features.push_back(Index(v));
  }
  return features;
}

} // namespace internal
} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_INTERNAL_SALIENT_FEATURES_H
