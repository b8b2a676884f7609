// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_INTERNAL_BOUNDARY_STRENGTH_H
#define CGAL_MESH_SALIENCY_INTERNAL_BOUNDARY_STRENGTH_H

#include <CGAL/license/Mesh_saliency.h>

#include <CGAL/Mesh_saliency/internal/mesh_arrays.h>

namespace CGAL {
namespace Mesh_saliency {
namespace internal {

// Strength (1 - N_i . N_j) / 2 of the edge between faces f and g (paper Eq. 14), in [0, 1]:
// 0 where the surface is flat, 1/2 at a right-angle crease, 1 where it folds back.
inline double edge_strength(const Mesh_arrays& mesh, std::size_t f, std::size_t g)
{
  return 0.5 * (1.0 - dot(mesh.face_normals[f], mesh.face_normals[g]));
}

// Boundary strength of a face set given by a membership test (paper Eq. 14): the mean
// edge strength over the edges between a face of the set and a face outside it. Border
// edges of an open mesh have no second normal and are not part boundaries. 0 when the
// set has no such edge (it covers its whole component).
template <class FaceRange, class Contains>
double boundary_strength(const Mesh_arrays& mesh, const FaceRange& faces, const Contains& contains)
{
  double sum = 0;
  std::size_t count = 0;
  for(std::size_t f : faces)
    for(Index g : mesh.face_neighbors[f])
      if(g != no_index && !contains(g))
      {
        sum += edge_strength(mesh, f, g);
        ++count;
      }
  return count > 0 ? sum / double(count) : 0;
}

} // namespace internal
} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_INTERNAL_BOUNDARY_STRENGTH_H
