// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_INTERNAL_VERTEX_SALIENCY_IMPL_H
#define CGAL_MESH_SALIENCY_INTERNAL_VERTEX_SALIENCY_IMPL_H

#include <CGAL/license/Mesh_saliency.h>

// The definition of vertex_saliency.h's function (see compiled_core.h).

#include <CGAL/Mesh_saliency/internal/parallel_blocks.h>
#include <CGAL/Mesh_saliency/internal/vertex_factors.h>
#include <CGAL/Mesh_saliency/internal/vertex_saliency.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Mesh_saliency {
namespace internal {

CGAL_MESH_SALIENCY_CORE_INLINE
std::vector<double> compute_vertex_saliency(const Mesh_arrays& mesh, const Saliency_settings& settings,
                                            Vertex_factors& factors, bool parallel)
{
  const std::size_t n = mesh.number_of_vertices;
  compute_all_vertex_factors(mesh, settings, factors, parallel);

  // Range floors: PD 1/2 is a hemispherical cap (tan(pi/4)/2); BS 0.1 a mean dihedral
  // angle of 37 degrees; ring sizes vary with the sampling, so RS is floored at its mean.
  double mean_relative_size = 0;
  std::size_t with_ring = 0;
  for(std::size_t v = 0; v < n; ++v)
    if(factors.has_ring[v])
    {
      mean_relative_size += factors.relative_size[v];
      ++with_ring;
    }
  if(with_ring > 0)
    mean_relative_size /= double(with_ring);
  normalize_min_max(factors.protrusion, factors.has_ring, 0.5, parallel);
  normalize_min_max(factors.boundary_strength, factors.has_ring, 0.1, parallel);
  normalize_min_max(factors.relative_size, factors.has_ring, mean_relative_size, parallel);

  const Part_weights w = settings.part_weights();
  std::vector<double> saliency(n);
  for_each_block(n, parallel, [&](std::size_t first, std::size_t last) {
    for(std::size_t v = first; v < last; ++v)
      saliency[v] = std::clamp(w.protrusion * factors.protrusion[v] + w.boundary * factors.boundary_strength[v] +
                                   w.part_size * factors.relative_size[v],
                               0.0, 1.0);
  });
  return saliency;
}

} // namespace internal
} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_INTERNAL_VERTEX_SALIENCY_IMPL_H
