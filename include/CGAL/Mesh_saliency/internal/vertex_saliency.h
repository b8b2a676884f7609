// Copyright (c) 2026 The Mesh_saliency authors.
// This file is part of the Mesh_saliency package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_INTERNAL_VERTEX_SALIENCY_H
#define CGAL_MESH_SALIENCY_INTERNAL_VERTEX_SALIENCY_H

#include <CGAL/Mesh_saliency/internal/boundary_strength.h>
#include <CGAL/Mesh_saliency/internal/protrusion_degree.h>
#include <CGAL/Mesh_saliency/internal/part_saliency.h>
#include <CGAL/Mesh_saliency/internal/rings.h>
#include <CGAL/Mesh_saliency/internal/parallel_blocks.h>
#include <CGAL/Mesh_saliency/parameters.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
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
        boundary_strength(mesh, ring.faces(), [&ring](std::size_t f) { return ring.contains_face(f); });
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

// Computes the normalised factors and the saliency of every vertex, indexed as in `mesh`.
inline std::vector<double> compute_vertex_saliency(const Mesh_arrays& mesh, const Saliency_settings& settings,
                                                   Vertex_factors& factors, bool parallel = false)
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

#endif // CGAL_MESH_SALIENCY_INTERNAL_VERTEX_SALIENCY_H
