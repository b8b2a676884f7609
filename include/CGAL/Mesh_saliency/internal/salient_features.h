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

#include <CGAL/Mesh_saliency/internal/parallel_blocks.h>
#include <CGAL/Mesh_saliency/internal/rings.h>

#include <vector>

namespace CGAL {
namespace Mesh_saliency {
namespace internal {

// Salient feature points (paper §5.1, Alg. 1 lines 1-5): the vertices whose saliency
// exceeds `threshold` and is the maximum over their `rings`-ring. Ties on a plateau go to the
// smallest index, so that a flat maximum gives one feature, not many. In increasing order;
// with `parallel`, the vertices are tested on TBB's threads (the same features).
inline std::vector<Index> salient_features(const Mesh_arrays& mesh, const std::vector<double>& saliency,
                                           double threshold, unsigned rings = 3, bool parallel = false)
{
  auto beats = [&](Index u, std::size_t v) { return saliency[u] > saliency[v] || (saliency[u] == saliency[v] && u < v); };
  std::vector<char> is_feature(mesh.number_of_vertices, 0);
  for_each_block_with_workspace(
      mesh.number_of_vertices, parallel, [&] { return K_ring(mesh); },
      [&](K_ring& ring, std::size_t first, std::size_t last) {
        for(std::size_t v = first; v < last; ++v)
        {
          if(!(saliency[v] > threshold) || mesh.vertex_faces.size(v) == 0)
            continue;
          bool beaten = false;
          if(rings > 0)
          {
            // Most vertices have a neighbour that beats them: the 1-ring (the first crown) tells
            // without collecting the ring.
            for(std::size_t j = mesh.vertex_neighbors.begin(v); j < mesh.vertex_neighbors.end(v) && !beaten; ++j)
              beaten = beats(mesh.vertex_neighbors.items[j], v);
            if(beaten)
              continue;
            ring.collect(v, rings);
            for(std::size_t i = 2; i < ring.number_of_crowns() && !beaten; ++i)
              for(const Index* u = ring.crown_begin(i); u != ring.crown_end(i) && !beaten; ++u)
                beaten = beats(*u, v);
          }
          is_feature[v] = !beaten;
        }
      });
  std::vector<Index> features;
  for(std::size_t v = 0; v < mesh.number_of_vertices; ++v)
    if(is_feature[v]) features.push_back(Index(v));
  return features;
}

} // namespace internal
} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_INTERNAL_SALIENT_FEATURES_H
