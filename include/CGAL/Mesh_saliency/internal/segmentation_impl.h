// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_INTERNAL_SEGMENTATION_IMPL_H
#define CGAL_MESH_SALIENCY_INTERNAL_SEGMENTATION_IMPL_H

#include <CGAL/license/Mesh_saliency.h>

// The definitions of segmentation.h's functions (see compiled_core.h).

#include <CGAL/Mesh_saliency/internal/opposite_features.h>
#include <CGAL/Mesh_saliency/internal/segmentation.h>
#include <CGAL/Mesh_saliency/internal/segmentation_steps.h>

#include <algorithm>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_saliency {
namespace internal {

// The saliency-optimised segmentation (paper §5): salient features, fast opposite feature
// selection, saliency-optimised region growing and minimum-cut boundary smoothing,
// iterated on the unsegmented remainder until the segment budget, the iteration depth or
// the features run out; the remainder's connected components are the last segments. With
// MINIMA_RULE, sub-parts are then cut from the segments. These are the hierarchy's leaves
// (cut further if a target count asks for more); the hierarchy's merges then take them down
// to one segment per connected component: with MINIMA_RULE, the segments that no concave
// crease sets apart first, then the least salient boundaries; with PAPER, the smallest segment
// into its neighbour.
CGAL_MESH_SALIENCY_CORE_INLINE
void build_segment_hierarchy(const Mesh_arrays& input_mesh, const std::vector<double>& saliency,
                             const Segmentation_settings& settings, Segment_hierarchy_data& hierarchy,
                             Segmentation_timings* timings)
{
  Segmentation_timings local_timings;
  Segmentation_timings& time = timings ? *timings : local_timings;
  // A noisy mesh (a scan, a quantised file) is segmented on a smoothed copy, and its boundaries'
  // creases must be deep as well as long (see Noise_settings and set_crease_magnitude()). The
  // saliency is left as it is: measured, smoothing it changes nothing; the noise's harm is in
  // the cuts and the creases of the merging.
  Mesh_arrays smoothed_mesh;
  bool noisy = false;
  {
    Phase_clock clock(time.features);
    noisy = smooth_noisy_mesh(input_mesh, settings.noise, smoothed_mesh, settings.parallel) > 0;
  }
  const Mesh_arrays& mesh = noisy ? smoothed_mesh : input_mesh;
  const std::size_t n = mesh.number_of_faces;
  hierarchy = Segment_hierarchy_data();
  std::vector<Index> segment_of(n, no_index);
  if(n == 0)
    return;

  const Dual_graph graph = make_dual_graph(mesh);
  Part_cutter cutter(mesh, graph, settings, time);
  Segment_table segments(mesh, segment_of);
  if(noisy)
    segments.set_crease_magnitude(settings.noise.crease_magnitude, settings.noise.shortness_relief,
                                  settings.noise.relief_carried_ratio);

  std::vector<Index> features;
  {
    Phase_clock clock(time.features);
    features = salient_features(mesh, saliency, settings.saliency_threshold, 3, settings.parallel);
  }

  // Area-weighted centroid of the remainder, kept up to date as parts are taken out of it
  // (each face's centroid computed again when it leaves: no array of n centroids to fill).
  const auto face_centroid = [&mesh](std::size_t f) {
    const auto& fv = mesh.face_vertices[f];
    return (1.0 / 3.0) * (mesh.points[fv[0]] + mesh.points[fv[1]] + mesh.points[fv[2]]);
  };
  Vec3 moment{0, 0, 0};
  double remaining_area = 0;
  for(std::size_t f = 0; f < n; ++f)
  {
    moment = moment + mesh.face_areas[f] * face_centroid(f);
    remaining_area += mesh.face_areas[f];
  }
  std::size_t remaining_faces = n;
  auto available = [&](Index f) { return segment_of[f] == no_index; };
  auto vertex_is_free = [&](Index v) { return all_faces_around(mesh, v, available); };

  // MINIMA_RULE grows more parts than it keeps, and then merges those that no concave
  // boundary separates; with a target count, as many as without (at least twice the
  // target), so that the target only decides where the merging stops.
  const std::size_t target = settings.number_of_segments;
  const bool merge_by_concavity = settings.variant == Segmentation_variant::MINIMA_RULE;
  const std::size_t growth_budget = (std::max)(settings.maximum_number_of_segments, (merge_by_concavity ? 2 : 1) * target);
  std::vector<char> used(mesh.number_of_vertices, 0);
  Growth_settings growth;
  growth.minimum_part_size = settings.minimum_part_size;
  // A part that would leave less than PR_min of the surface is the body, not a part: refused
  // (before and after the smoothing), and its growth given up as soon as it is that large
  // (measured: this refusal takes 1 - RI from 0.140 to 0.134 on the development split).
  const double minimum_remainder = settings.minimum_part_size * mesh.total_area;
  const double remainder_crease_ratio =
      !merge_by_concavity ? 0.0 : noisy ? settings.noise.remainder_crease_ratio : settings.remainder_crease_ratio;
  Remainder_boundary_test remainder_test(mesh, segments.mean_concavity(), settings.concavity_threshold,
                                         remainder_crease_ratio * settings.crease_fraction,
                                         noisy ? settings.noise.crease_magnitude : 0.0, settings.protrusion_ratio);
  for(std::size_t iteration = 0;
      iteration < settings.maximum_iteration_depth && segments.size() + 1 < growth_budget; ++iteration)
  {
    std::vector<Index> candidates;
    for(Index v : features)
      if(!used[v] && vertex_is_free(v)) candidates.push_back(v);
    if(candidates.empty() || remaining_faces == 0)
      break;

    const Vec3 centre = (remaining_area > 0 ? 1.0 / remaining_area : 0.0) * moment;
    const auto [a, b] = opposite_features(mesh, saliency, std::move(candidates), centre);
    const Index seed = saliency[b] > saliency[a] ? b : a;
    used[seed] = 1;

    growth.maximum_area = remaining_area - minimum_remainder;
    const std::vector<Index> grown = cutter.grow(seed, available, growth);
    if(grown.empty() || grown.size() >= remaining_faces || remaining_area - area_of(mesh, grown) < minimum_remainder)
      continue;

    std::vector<Index> smoothed = cutter.smooth(grown, available);
    if(smoothed.empty() || smoothed.size() >= remaining_faces ||
       remaining_area - area_of(mesh, smoothed) < minimum_remainder || !remainder_test.sets_apart(smoothed, segment_of))
    {
      // Any vertex this growth reached would seed the same body again: none seeds any more.
      // (On a development-split octopus the body otherwise took the remaining 56 iterations,
      // and the method was only 6 times faster than SDF there.)
      flag_vertices(mesh, grown, used);
      continue;
    }
    for(Index f : smoothed)
    {
      moment = moment + (-mesh.face_areas[f]) * face_centroid(f);
      remaining_area -= mesh.face_areas[f];
    }
    remaining_faces -= smoothed.size();
    segments.add(std::move(smoothed));
  }

  // Slivers left by the cuts join their neighbour first, so that they neither count against
  // a target number of segments nor weigh in the scores of the boundaries.
  const double sliver_area = settings.sliver_fraction * mesh.total_area;
  const std::size_t any_count = (std::numeric_limits<std::size_t>::max)();
  {
    Phase_clock clock(time.finishing);
    for(auto& component : face_components(graph, mesh, available, cutter.workspace()))
      segments.add(std::move(component));
    segments.merge_small(sliver_area, any_count);
  }
  if(merge_by_concavity)
  {
    cut_sub_parts(mesh, saliency, features, settings, sliver_area, cutter, segments, segment_of);
    Phase_clock clock(time.finishing);
    segments.split_disconnected(graph, cutter.workspace()); // a sub-part may cut its segment in two
    segments.merge_small(sliver_area, any_count);
  }
  // A boundary with hardly any crease, and not short for its smaller side, is no part boundary at
  // any level: it merges before the leaves are numbered, so that the levels finer than the
  // automatic one only bring back boundaries that nearly passed. A target above the segments
  // left is reached by cut pieces instead (split_to_count). On the development split's 190
  // models, 1 - RI with the human counts: 0.1061 with this, 0.1143 without, chosen by all five
  // folds (the value: 0.75 against 0.5 and 1, measured before short_boundary_score, 0.1106
  // against 0.1111 and 0.1110); the automatic level does not change.
  if(merge_by_concavity && settings.settled_crease_ratio > 0)
    segments.merge_weak_boundaries(settings.settled_crease_ratio * settings.crease_fraction,
                                   settings.maximum_number_of_segments, settings.concavity_threshold,
                                   settings.protrusion_ratio, true);
  split_to_count(mesh, graph, saliency, settings, target, cutter, segments, segment_of);

  Phase_clock clock(time.finishing);
  std::vector<std::pair<Index, Index>> merges;
  segments.log_merges(&merges);
  const std::vector<Index> leaf = segments.alive_numbering(hierarchy.leaves);
  hierarchy.leaf_of.resize(n);
  for(std::size_t f = 0; f < n; ++f) hierarchy.leaf_of[f] = leaf[segment_of[f]];
  if(merge_by_concavity)
    hierarchy.automatic = segments.merge_weak_boundaries(settings.crease_fraction, settings.maximum_number_of_segments,
                                                         settings.concavity_threshold, settings.protrusion_ratio, false,
                                                         settings.short_boundary_score);
  else
  {
    // the paper's pipeline: the smallest segments join a neighbour while there are more than the budget
    hierarchy.automatic = (std::min)(hierarchy.leaves, settings.maximum_number_of_segments);
    segments.merge_small(0.0, 1);
  }
  segments.log_merges(nullptr);
  hierarchy.merges.reserve(merges.size());
  for(const auto& [gone, kept] : merges)
    hierarchy.merges.emplace_back(leaf[gone], leaf[kept]);
  hierarchy.automatic = hierarchy.clamp(hierarchy.automatic);
}

CGAL_MESH_SALIENCY_CORE_INLINE
std::size_t segment_mesh(const Mesh_arrays& mesh, const std::vector<double>& saliency,
                         const Segmentation_settings& settings, std::vector<Index>& segment_of,
                         Segmentation_timings* timings)
{
  Segment_hierarchy_data hierarchy;
  build_segment_hierarchy(mesh, saliency, settings, hierarchy, timings);
  return hierarchy.level(settings.number_of_segments > 0 ? settings.number_of_segments : hierarchy.automatic,
                         segment_of);
}

} // namespace internal
} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_INTERNAL_SEGMENTATION_IMPL_H
