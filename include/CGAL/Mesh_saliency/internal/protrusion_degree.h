// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_INTERNAL_PROTRUSION_DEGREE_H
#define CGAL_MESH_SALIENCY_INTERNAL_PROTRUSION_DEGREE_H

#include <CGAL/license/Mesh_saliency.h>

#include <CGAL/Mesh_saliency/internal/rings.h>

#include <cmath>

namespace CGAL {
namespace Mesh_saliency {
namespace internal {

inline Vec3 crown_centroid(const K_ring& ring, std::size_t i)
{
  const auto& points = ring.mesh().points;
  Vec3 c{0, 0, 0};
  for(const Index* u = ring.crown_begin(i); u != ring.crown_end(i); ++u)
    c = c + points[*u];
  return (1.0 / double(ring.crown_end(i) - ring.crown_begin(i))) * c;
}

// Diameter of a crown by a double sweep (farthest point from the centroid, then the
// farthest point from that one): linear instead of quadratic in the crown size, and
// exact for the near-circular crowns of a manifold neighbourhood; never more than the
// true diameter and never less than half of it.
inline double crown_diameter(const K_ring& ring, std::size_t i, const Vec3& centroid)
{
  const auto& points = ring.mesh().points;
  auto farthest_from = [&](const Vec3& q) {
    Index best = *ring.crown_begin(i);
    double best_d = -1;
    for(const Index* u = ring.crown_begin(i); u != ring.crown_end(i); ++u)
    {
      const double d = squared_distance(points[*u], q);
      if(d > best_d) { best_d = d; best = *u; }
    }
    return best;
  };
  const Index a = farthest_from(centroid);
  const Index b = farthest_from(points[a]);
  return distance(points[a], points[b]);
}

// Protrusion degree of the ring's centre vertex (paper Eq. 12, with the k terms of Eq. 19):
// the length of the polyline through the crown centroids c_0 = v, c_1, ..., c_K divided by
// the diameter of the outermost crown C_K. 0 when there is no crown or the crown has no extent.
// Where the ring is cut open by a border of the mesh, its crowns are lopsided and their
// centroids drift sideways even on a flat patch; there only the path's component along
// the vertex normal counts, so that a flat open border is not mistaken for a protrusion.
// With convex_only, a vertex that lies behind the outermost crown centroid along its
// outward normal (a pit, not a protrusion) gets 0 (outward: as Mesh_arrays::orientation says).
inline double protrusion_degree(const K_ring& ring, bool convex_only)
{
  const std::size_t K = ring.number_of_crowns() - 1;
  if(K == 0)
    return 0;
  const auto& mesh = ring.mesh();
  const std::size_t v = *ring.crown_begin(0);
  double path_length = 0;
  Vec3 previous = mesh.points[v], c = previous;
  const Vec3& normal = mesh.vertex_normals[v];
  for(std::size_t i = 1; i <= K; ++i)
  {
    c = crown_centroid(ring, i);
    path_length += ring.touches_border() ? std::fabs(dot(c - previous, normal)) : distance(previous, c);
    previous = c;
  }
  if(convex_only && mesh.orientation * dot(mesh.points[v] - c, normal) <= 0)
    return 0;
  const double diameter = crown_diameter(ring, K, c);
  return diameter > 0 ? path_length / diameter : 0;
}

} // namespace internal
} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_INTERNAL_PROTRUSION_DEGREE_H
