// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_INTERNAL_PART_SALIENCY_H
#define CGAL_MESH_SALIENCY_INTERNAL_PART_SALIENCY_H

#include <CGAL/license/Mesh_saliency.h>

#include <CGAL/Mesh_saliency/internal/boundary_strength.h>
#include <CGAL/Mesh_saliency/internal/mesh_arrays.h>
#include <CGAL/Mesh_saliency/internal/parallel_blocks.h>
#include <CGAL/Mesh_saliency/internal/rings.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Mesh_saliency {
namespace internal {

// Solid angle of the spherical triangle spanned by three unit vectors (Van Oosterom and
// Strackee 1983), in [0, 2 pi]: the Gauss area A_G of paper Eq. 22. Unlike the angle-sum
// formula it stays accurate for the tiny triangles of a smooth mesh.
inline double solid_angle(const Vec3& a, const Vec3& b, const Vec3& c)
{
  const double numerator = std::fabs(dot(a, cross(b, c)));
  const double denominator = 1.0 + dot(a, b) + dot(b, c) + dot(c, a);
  return 2.0 * std::atan2(numerator, denominator);
}

// Per-face effective area of paper Eq. 23, made scale-free: surface and Gauss areas have
// different units, so each is taken relative to its total over the mesh before the blend,
// A_E(f) = delta A_S(f) / A_S(M) + (1 - delta) A_G(f) / A_G(M). The values sum to 1 over
// the mesh, which makes the relative part size of a face set the sum of its values.
// With `parallel`, the per-face values are computed on TBB's threads; the total is summed in
// face order all the same, so that the values are the sequential ones bit for bit.
inline std::vector<double> relative_effective_areas(const Mesh_arrays& mesh, double delta, bool parallel = false)
{
  std::vector<double> gauss(mesh.number_of_faces);
  for_each_block(mesh.number_of_faces, parallel, [&](std::size_t first, std::size_t last) {
    for(std::size_t f = first; f < last; ++f)
    {
      const auto& fv = mesh.face_vertices[f];
      gauss[f] = solid_angle(mesh.vertex_normals[fv[0]], mesh.vertex_normals[fv[1]], mesh.vertex_normals[fv[2]]);
    }
  });
  double total_gauss = 0;
  for(double g : gauss) total_gauss += g;
  // A flat mesh has no Gauss area: then only the surface area counts.
  const double surface_weight = total_gauss > 0 ? delta : 1.0;
  const double surface_scale = mesh.total_area > 0 ? surface_weight / mesh.total_area : 0.0;
  const double gauss_scale = total_gauss > 0 ? (1.0 - surface_weight) / total_gauss : 0.0;
  std::vector<double> effective(mesh.number_of_faces);
  for_each_block(mesh.number_of_faces, parallel, [&](std::size_t first, std::size_t last) {
    for(std::size_t f = first; f < last; ++f)
      effective[f] = surface_scale * mesh.face_areas[f] + gauss_scale * gauss[f];
  });
  return effective;
}

struct Part_weights
{
  double protrusion = 0.5, boundary = 0.3, part_size = 0.2; // sum to 1
};

// Part saliency PS(P) = a PD(P) + b RS(P) + c BS(P) (paper Eq. 15) of a face set P, kept
// up to date in O(1) per added or removed face:
//  - PD(P) = 1 - |sum A_f n_f| / sum A_f: the vector area of a patch equals that of its
//    boundary loop (Stokes), so |sum A_f n_f| is the area of the part's base and PD is
//    1 - base / surface (Hoffman and Singh's protrusion, surface / base, mapped to [0, 1):
//    0 for a flat patch, 1/2 for a hemisphere, -> 1 for a long finger or a closed part);
//  - RS(P) = sum of the relative effective areas of its faces, in [0, 1];
//  - BS(P) = mean edge strength over the edges between P and the rest of the mesh, in [0, 1].
class Part_saliency_state
{
public:
  Part_saliency_state(const Mesh_arrays& mesh, const std::vector<double>& relative_areas, Part_weights weights)
    : mesh_(mesh), relative_areas_(relative_areas), weights_(weights), in_part_(mesh.number_of_faces, 0)
  {}

  bool contains(std::size_t f) const { return in_part_[f] != 0; }
  std::size_t size() const { return size_; }

  void insert(std::size_t f) { apply(f, +1); }
  void remove(std::size_t f) { apply(f, -1); }

  // Empties the part, given its faces: O(|faces|), so one state serves many parts in turn.
  template <class FaceRange>
  void clear(const FaceRange& faces)
  {
    for(auto f : faces)
      in_part_[f] = 0;
    size_ = 0;
    area_ = relative_size_ = boundary_sum_ = 0;
    boundary_count_ = 0;
    vector_area_ = Vec3{0, 0, 0};
  }

  double protrusion_degree() const { return protrusion_of(vector_area_, area_); }
  double relative_size() const { return std::clamp(relative_size_, 0.0, 1.0); }
  double boundary_strength() const { return mean_strength(boundary_sum_, boundary_count_); }
  double saliency() const { return combine(protrusion_degree(), relative_size(), boundary_strength()); }

  // PS(P + {f}) for a face f not in P, without changing P.
  double saliency_with(std::size_t f) const
  {
    double sum = boundary_sum_;
    long long count = boundary_count_;
    edge_changes(f, +1, sum, count);
    const double area = area_ + mesh_.face_areas[f];
    const Vec3 vector_area = vector_area_ + mesh_.face_areas[f] * mesh_.face_normals[f];
    return combine(protrusion_of(vector_area, area), std::clamp(relative_size_ + relative_areas_[f], 0.0, 1.0),
                   mean_strength(sum, count));
  }

private:
  // The running sum of edge strengths drifts by rounding as faces come and go (it can end a
  // few ulps below 0): clamped, as the other factors are.
  static double mean_strength(double sum, long long count)
  {
    return count > 0 ? std::clamp(sum / double(count), 0.0, 1.0) : 0.0;
  }
  static double protrusion_of(const Vec3& vector_area, double area)
  {
    return area > 0 ? std::clamp(1.0 - std::sqrt(dot(vector_area, vector_area)) / area, 0.0, 1.0) : 0.0;
  }
  double combine(double pd, double rs, double bs) const
  {
    return weights_.protrusion * pd + weights_.part_size * rs + weights_.boundary * bs;
  }
  // The boundary edges of P change only around f: an edge to a face of P stops being a
  // boundary edge when f joins, an edge to a face outside becomes one.
  void edge_changes(std::size_t f, int sign, double& sum, long long& count) const
  {
    for(Index g : mesh_.face_neighbors[f])
    {
      if(g == no_index || g == f)
        continue;
      const double w = edge_strength(mesh_, f, g);
      const int s = in_part_[g] ? -sign : sign;
      sum += s * w;
      count += s;
    }
  }
  void apply(std::size_t f, int sign)
  {
    if((sign > 0) == contains(f))
      throw std::logic_error("CGAL::Mesh_saliency::Part_saliency: face inserted twice or removed while absent");
    edge_changes(f, sign, boundary_sum_, boundary_count_);
    in_part_[f] = sign > 0;
    area_ += sign * mesh_.face_areas[f];
    vector_area_ = vector_area_ + (sign * mesh_.face_areas[f]) * mesh_.face_normals[f];
    relative_size_ += sign * relative_areas_[f];
    size_ = sign > 0 ? size_ + 1 : size_ - 1;
    if(size_ == 0) // drop accumulated rounding
    {
      area_ = relative_size_ = boundary_sum_ = 0;
      vector_area_ = Vec3{0, 0, 0};
    }
  }

  const Mesh_arrays& mesh_;
  const std::vector<double>& relative_areas_;
  Part_weights weights_;
  std::vector<char> in_part_;
  std::size_t size_ = 0;
  double area_ = 0, relative_size_ = 0, boundary_sum_ = 0;
  long long boundary_count_ = 0;
  Vec3 vector_area_{0, 0, 0};
};

} // namespace internal
} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_INTERNAL_PART_SALIENCY_H
