// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_INTERNAL_VERTEX_FACTORS_H
#define CGAL_MESH_SALIENCY_INTERNAL_VERTEX_FACTORS_H

#include <CGAL/license/Mesh_saliency.h>

// The three factors of the vertex saliency on every vertex's k-ring, and their normalisation.

#include <CGAL/Mesh_saliency/internal/boundary_strength.h>
#include <CGAL/Mesh_saliency/internal/mesh_arrays.h>
#include <CGAL/Mesh_saliency/internal/parallel_blocks.h>
#include <CGAL/Mesh_saliency/internal/protrusion_degree.h>
#include <CGAL/Mesh_saliency/internal/rings.h>
#include <CGAL/Mesh_saliency/internal/vertex_saliency.h>

#include <algorithm>
#include <cstddef>
#include <limits>
#include <utility>

namespace CGAL {
namespace Mesh_saliency {
namespace internal {

inline void compute_vertex_factors(const Mesh_arrays& mesh, const Saliency_settings& settings, K_ring& workspace,
                                   std::size_t first, std::size_t last, Vertex_factors& out)
{
  // The loop works on a local K_ring, moved in from the thread's workspace and back: the
  // compiler then keeps its members (epoch, array pointers) in registers, which it could not
  // through a reference, as any store of an index might alias them (6% more instructions).
  K_ring ring = std::move(workspace);
  const double inverse_total_area = mesh.total_area > 0 ? 1.0 / mesh.total_area : 0.0;
  for(std::size_t v = first; v < last; ++v)
  {
    if(mesh.vertex_faces.size(v) == 0 && mesh.vertex_neighbors.size(v) == 0)
    {
      out.protrusion[v] = out.boundary_strength[v] = out.relative_size[v] = 0;
      out.has_ring[v] = 0;
      continue;
    }
    ring.collect(v, unsigned(settings.number_of_rings));
    out.has_ring[v] = 1;
    out.protrusion[v] = protrusion_degree(ring, settings.convex_protrusion_only);
    out.boundary_strength[v] =
        boundary_strength(mesh, ring.outer_faces(), [&ring](std::size_t f) { return ring.contains_face(f); });
    double area = 0;
    for(std::size_t f : ring.faces())
      area += mesh.face_areas[f];
    out.relative_size[v] = area * inverse_total_area;
  }
  workspace = std::move(ring);
}

// Min-max normalisation to [0, 1] over the vertices that have a ring (the others get 0),
// with a floor on the range: plain min-max would stretch the sampling noise of a shape
// without features (a sphere) over [0, 1]; with the floor, variations smaller than it stay
// small. A factor that is constant over the mesh normalises to 0 everywhere.
inline void normalize_min_max(Array<double>& values, const Array<char>& has_ring, double range_floor,
                              bool parallel = false)
{
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for(std::size_t i = 0; i < values.size(); ++i)
    if(has_ring[i])
    {
      lo = (std::min)(lo, values[i]);
      hi = (std::max)(hi, values[i]);
    }
  const double range = (std::max)(hi - lo, range_floor);
  for_each_block(values.size(), parallel, [&](std::size_t first, std::size_t last) {
    for(std::size_t i = first; i < last; ++i)
      values[i] = (has_ring[i] && range > 0) ? (values[i] - lo) / range : 0.0;
  });
}

// The raw factors of every vertex, with TBB if `parallel` (and TBB is linked): every vertex
// is computed on its own, so the values are the same as sequentially.
inline void compute_all_vertex_factors(const Mesh_arrays& mesh, const Saliency_settings& settings,
                                       Vertex_factors& factors, bool parallel)
{
  const std::size_t n = mesh.number_of_vertices;
  factors.protrusion.resize(n);
  factors.boundary_strength.resize(n);
  factors.relative_size.resize(n);
  factors.has_ring.resize(n);
  for_each_block_with_workspace(
      n, parallel, [&mesh] { return K_ring(mesh); },
      [&](K_ring& ring, std::size_t first, std::size_t last) {
        compute_vertex_factors(mesh, settings, ring, first, last, factors);
      });
}

} // namespace internal
} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_INTERNAL_VERTEX_FACTORS_H
