// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_INTERNAL_OPPOSITE_FEATURES_H
#define CGAL_MESH_SALIENCY_INTERNAL_OPPOSITE_FEATURES_H

#include <CGAL/license/Mesh_saliency.h>

#include <CGAL/Mesh_saliency/internal/mesh_arrays.h>

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_saliency {
namespace internal {

// Fast opposite feature selection (paper Eq. 21, Alg. 1): the pair of features (a, b)
// maximising the perimeter |ab| + |bO| + |Oa| of the triangle they make with the centre O,
// in O(m^2) for m features. Alg. 1 as printed overwrites its left point at every outer
// step; this returns the maximising pair. With one feature, both members are that feature.
// Ties go to the first pair in the order of `features`.
// \pre `features` is not empty.
// The search is quadratic: with more than `maximum_opposite_candidates` features (a rough or
// zigzag surface can make local maxima of one vertex in 18), only that many of the most
// salient take part, so that a call costs O(m) plus a constant (a zigzag triangle strip of 1M
// vertices has 54,817 features, and took more than 120 s). The development split's 190 models
// have at most 482 features, so none of their results depends on it.
constexpr std::size_t maximum_opposite_candidates = 1024;

inline std::pair<Index, Index> opposite_features(const Mesh_arrays& mesh, const std::vector<double>& saliency,
                                                 std::vector<Index> features, const Vec3& centre)
{
  if(features.size() > maximum_opposite_candidates)
  {
    const auto more_salient = [&](Index u, Index v) {
      return saliency[u] > saliency[v] || (saliency[u] == saliency[v] && u < v);
    };
    std::nth_element(features.begin(), features.begin() + maximum_opposite_candidates, features.end(), more_salient);
    features.resize(maximum_opposite_candidates);
    std::sort(features.begin(), features.end()); // the order that breaks ties, as without the cap
  }
  std::pair<Index, Index> best{features.front(), features.front()};
  double best_perimeter = -1;
  for(std::size_t i = 0; i < features.size(); ++i)
  {
    const Vec3& a = mesh.points[features[i]];
    const double a_to_centre = distance(a, centre);
    for(std::size_t j = i + 1; j < features.size(); ++j)
    {
      const Vec3& b = mesh.points[features[j]];
      const double perimeter = distance(a, b) + distance(b, centre) + a_to_centre;
      if(perimeter > best_perimeter)
      {
        best_perimeter = perimeter;
        best = {features[i], features[j]};
      }
    }
  }
  return best;
}

} // namespace internal
} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_INTERNAL_OPPOSITE_FEATURES_H
