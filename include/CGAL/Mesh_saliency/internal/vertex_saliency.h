// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_INTERNAL_VERTEX_SALIENCY_H
#define CGAL_MESH_SALIENCY_INTERNAL_VERTEX_SALIENCY_H

#include <CGAL/license/Mesh_saliency.h>

// The vertex saliency's settings and entry point; its definition is in vertex_saliency_impl.h,
// the factors in vertex_factors.h.

#include <CGAL/Mesh_saliency/internal/compiled_core.h>
#include <CGAL/Mesh_saliency/internal/mesh_arrays.h>
#include <CGAL/Mesh_saliency/internal/part_saliency.h>
#include <CGAL/Mesh_saliency/parameters.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_saliency {
namespace internal {

struct Saliency_settings
{
  int number_of_rings = 3;
  double protrusion_weight = 0.5;
  double boundary_weight = 0.3;
  double part_size_weight = 0.2;
  bool convex_protrusion_only = true;

  // Throws std::invalid_argument naming the function and the parameter.
  void check(const char* function_name) const
  {
    auto fail = [&](const std::string& what) {
      throw std::invalid_argument(std::string(function_name) + ": " + what);
    };
    if(number_of_rings < 1)
      fail("number_of_rings must be at least 1");
    const double w[3] = {protrusion_weight, boundary_weight, part_size_weight};
    for(double x : w)
      if(!(x >= 0) || !std::isfinite(x))
        fail("the weights protrusion_weight, boundary_weight, part_size_weight must be finite and non-negative");
    if(w[0] + w[1] + w[2] <= 0)
      fail("at least one of protrusion_weight, boundary_weight, part_size_weight must be positive");
  }

  Part_weights part_weights() const
  {
    const double sum = protrusion_weight + boundary_weight + part_size_weight;
    return Part_weights{protrusion_weight / sum, boundary_weight / sum, part_size_weight / sum};
  }
};

// Reads and checks the saliency parameters; throws std::invalid_argument naming `function_name`.
template <class NamedParameters>
Saliency_settings saliency_settings(const NamedParameters& np, const char* function_name)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  Saliency_settings s;
  s.number_of_rings = choose_parameter(get_parameter(np, internal_np::number_of_rings), s.number_of_rings);
  s.protrusion_weight = choose_parameter(get_parameter(np, internal_np::protrusion_weight), s.protrusion_weight);
  s.boundary_weight = choose_parameter(get_parameter(np, internal_np::boundary_weight), s.boundary_weight);
  s.part_size_weight = choose_parameter(get_parameter(np, internal_np::part_size_weight), s.part_size_weight);
  s.convex_protrusion_only =
      choose_parameter(get_parameter(np, internal_np::convex_protrusion_only), s.convex_protrusion_only);
  s.check(function_name);
  return s;
}

// The three factors of every vertex, raw (before normalisation over the mesh). Arrays (see
// mesh_arrays.h): compute_vertex_factors() writes every element, on TBB's threads.
struct Vertex_factors
{
  Array<double> protrusion, boundary_strength, relative_size;
  Array<char> has_ring; // false for an isolated vertex
};

// Computes the normalised factors and the saliency of every vertex, indexed as in `mesh`,
// on TBB's threads if `parallel` (and TBB is linked): the same values as sequentially.
CGAL_MESH_SALIENCY_CORE_INLINE
std::vector<double> compute_vertex_saliency(const Mesh_arrays& mesh, const Saliency_settings& settings,
                                            Vertex_factors& factors, bool parallel = false);

} // namespace internal
} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_INTERNAL_VERTEX_SALIENCY_H
