// Copyright (c) 2026 The Mesh_saliency authors.
// This file is part of the Mesh_saliency package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_INTERNAL_SEGMENTATION_H
#define CGAL_MESH_SALIENCY_INTERNAL_SEGMENTATION_H

#include <CGAL/Mesh_saliency/internal/boundary_graph_cut.h>
#include <CGAL/Mesh_saliency/internal/dual_graph.h>
#include <CGAL/Mesh_saliency/internal/opposite_features.h>
#include <CGAL/Mesh_saliency/internal/part_saliency.h>
#include <CGAL/Mesh_saliency/internal/region_growing.h>
#include <CGAL/Mesh_saliency/internal/salient_features.h>
#include <CGAL/Mesh_saliency/internal/vertex_saliency.h>
#include <CGAL/number_type_config.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_saliency {
namespace internal {

struct Segmentation_settings
{
  double saliency_threshold = 0.1;       // S_T
  double minimum_part_size = 0.07;       // PR_min
  std::size_t maximum_number_of_segments = 16;
  std::size_t number_of_segments = 0;    // target; 0: automatic
  double effective_area_weight = 0.5;    // delta
  unsigned fuzzy_region_depth = 0;       // face rings; 0: automatic, fuzzy_region_width of the mesh's size
  double fuzzy_region_width = 0.2;       // automatic depth: this times sqrt(surface area), in mean edge lengths
  double sliver_fraction = 0.005;        // segments below this fraction of the surface area join a neighbour
  unsigned maximum_band_depth = 64;      // deeper fuzzy regions are cut in several passes
  std::size_t maximum_iteration_depth = 64;
  Segmentation_variant variant = Segmentation_variant::MINIMA_RULE;
  double concavity_threshold = 3.0; // MINIMA_RULE: a crease edge is this many times more concave than the mesh's mean
  double crease_fraction = 0.4;      // MINIMA_RULE: boundaries with less of their length on creases merge
  double protrusion_ratio = 7.0;     // MINIMA_RULE: ... unless the smaller side is this many times the disk its boundary spans
  Saliency_settings saliency;

  void check(const char* function_name) const
  {
    auto fail = [&](const std::string& what) {
      throw std::invalid_argument(std::string(function_name) + ": " + what);
    };
    if(!(saliency_threshold >= 0 && saliency_threshold < 1))
      fail("saliency_threshold must lie in [0, 1)");
    if(!(minimum_part_size >= 0 && minimum_part_size < 1))
      fail("minimum_part_size must lie in [0, 1)");
    if(maximum_number_of_segments < 1)
      fail("maximum_number_of_segments must be at least 1");
    if(!(effective_area_weight >= 0 && effective_area_weight <= 1))
      fail("effective_area_weight must lie in [0, 1]");
    if(!(fuzzy_region_width > 0) || !std::isfinite(fuzzy_region_width))
      fail("fuzzy_region_width must be finite and positive");
    if(!(sliver_fraction >= 0 && sliver_fraction < 1))
      fail("sliver_fraction must lie in [0, 1)");
    if(maximum_band_depth < 1)
      fail("maximum_band_depth must be at least 1");
    if(maximum_iteration_depth < 1)
      fail("maximum_iteration_depth must be at least 1");
    if(!(concavity_threshold >= 0) || !std::isfinite(concavity_threshold))
      fail("concavity_threshold must be finite and non-negative");
    if(!(crease_fraction >= 0 && crease_fraction <= 1))
      fail("crease_fraction must lie in [0, 1]");
    if(!(protrusion_ratio >= 0)) // +infinity: no boundary is kept for its protrusion
      fail("protrusion_ratio must be non-negative");
    saliency.check(function_name);
  }
};

// Wall-clock and processor seconds spent in each phase, for the benchmark driver.
struct Phase_time
{
  double wall = 0, cpu = 0;
};
struct Segmentation_timings
{
  Phase_time features, region_growing, boundary_smoothing, finishing;
};

class Phase_clock
{
public:
  explicit Phase_clock(Phase_time& total)
    : total_(total), wall_start_(std::chrono::steady_clock::now()), cpu_start_(std::clock())
  {}
  ~Phase_clock()
  {
    total_.wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
    total_.cpu += double(std::clock() - cpu_start_) / CLOCKS_PER_SEC;
  }

private:
  Phase_time& total_;
  std::chrono::steady_clock::time_point wall_start_;
  std::clock_t cpu_start_;
};

// Per-face segment ids, and the segments' faces, with merging of a segment into a neighbour.
class Segment_table
{
public:
  Segment_table(const Mesh_arrays& mesh, std::vector<Index>& segment_of) : mesh_(mesh), segment_of_(segment_of) {}

  std::size_t add(std::vector<Index> faces)
  {
    for(Index f : faces) segment_of_[f] = Index(faces_.size());
    area_.push_back(0);
    for(Index f : faces) area_.back() += mesh_.face_areas[f];
    faces_.push_back(std::move(faces));
    return faces_.size() - 1;
  }
  std::size_t size() const { return faces_.size(); }
  std::size_t number_alive() const
  {
    return std::count_if(faces_.begin(), faces_.end(), [](const auto& f) { return !f.empty(); });
  }

  // The neighbour sharing the longest boundary with segment s, or no_index.
  Index best_neighbour(std::size_t s) const
  {
    std::map<Index, double> shared;
    for(Index f : faces_[s])
      for(int side = 0; side < 3; ++side)
      {
        const Index g = mesh_.face_neighbors[f][side];
        if(g == no_index || segment_of_[g] == s || segment_of_[g] == no_index)
          continue;
        const auto& fv = mesh_.face_vertices[f];
        shared[segment_of_[g]] += distance(mesh_.points[fv[side]], mesh_.points[fv[(side + 1) % 3]]);
      }
    Index best = no_index;
    double best_length = -1;
    for(const auto& [t, length] : shared)
      if(length > best_length) { best_length = length; best = t; }
    return best;
  }

  void merge_into(std::size_t s, std::size_t t)
  {
    for(Index f : faces_[s]) segment_of_[f] = Index(t);
    faces_[t].insert(faces_[t].end(), faces_[s].begin(), faces_[s].end());
    area_[t] += area_[s];
    faces_[s].clear();
    area_[s] = 0;
  }

  // Merges, smallest first, the segments below `minimum_area` and then as many as needed to
  // have at most `maximum_count`, each into the neighbour with the longest shared boundary.
  // A segment without neighbour (a whole connected component) is left alone.
  void merge_small(double minimum_area, std::size_t maximum_count)
  {
    std::vector<char> isolated(faces_.size(), 0);
    while(true)
    {
      std::size_t smallest = no_index;
      for(std::size_t s = 0; s < faces_.size(); ++s)
        if(!faces_[s].empty() && !isolated[s] && (smallest == no_index || area_[s] < area_[smallest]))
          smallest = s;
      if(smallest == no_index || (area_[smallest] >= minimum_area && number_alive() <= maximum_count))
        return;
      const Index t = best_neighbour(smallest);
      if(t == no_index)
        isolated[smallest] = 1;
      else
        merge_into(smallest, t);
    }
  }

  // Minima rule: two segments whose shared boundary does not run along a concave crease are
  // not two parts. The concavity of an edge is (1 - cos dihedral) / 2 where the surface folds
  // inwards, 0 where it is convex; a crease edge is more than `crease_factor` times as
  // concave as the length-weighted mean over all edges of the mesh (relative, so that it does
  // not depend on the sampling density). A boundary's score is the fraction of its length on
  // crease edges: a mean would let a few very concave edges (where the boundary crosses the
  // foot of a third part) keep a flat boundary.
  // Merging goes in two rounds, never below `minimum_count` segments. First the weak
  // boundaries, whose score is below `threshold`, lowest score first (the smaller side first
  // on a tie). Then, while there are more than `maximum_count` segments, any boundary, the
  // least salient first: least score times the square root of the smaller side's relative
  // area (Hoffman and Singh's salience grows with the boundary's strength and the part's
  // size). So a target count is reached by merging small pieces rather than whole parts.
  // (Measured on the development split with a target: 1 - RI 0.131, against 0.154 with the
  // score alone in both rounds and 0.134 with the product in both.)
  // A boundary below `threshold` is not weak when it is short for the smaller side: that
  // side's area is at least `protrusion_ratio` times the area of a disk with the boundary's
  // length as perimeter, l^2 / (4 pi). This is Hoffman and Singh's protrusion (part area over
  // base area) with the base measured by the boundary, and the short-cut rule (people cut
  // parts where the cut is short). A capped limb of radius r and length L has the ratio
  // 2 + 2 L / r, so 7 keeps limbs longer than 2.5 radii that meet the body without a crease (a
  // human's legs), and no flat or blob-like piece (a disk has 1, a hemisphere 2). The length
  // is the shared boundary's, not the side's whole perimeter: a neck between two pieces
  // counts even where the pieces also border others (measured: the whole perimeter gives
  // 1 - RI 0.132-0.134 instead of 0.129 on the development split).
  void merge_weak_boundaries(double threshold, std::size_t maximum_count, std::size_t minimum_count,
                             double crease_factor, double protrusion_ratio)
  {
    struct Boundary { double length = 0, concavity = 0; };
    std::map<std::pair<Index, Index>, Boundary> boundaries;
    auto for_each_edge = [&](auto&& visit) {
      for(std::size_t f = 0; f < mesh_.number_of_faces; ++f)
        for(int side = 0; side < 3; ++side)
        {
          const Index g = mesh_.face_neighbors[f][side];
          if(g == no_index || g < f)
            continue;
          const auto& fv = mesh_.face_vertices[f];
          const double length = distance(mesh_.points[fv[side]], mesh_.points[fv[(side + 1) % 3]]);
          const Index third = opposite_vertex(g, fv[side], fv[(side + 1) % 3]);
          const bool concave = dot(mesh_.face_normals[f], mesh_.points[third] - mesh_.points[fv[side]]) > 0;
          const double concavity = concave ? 0.5 * (1.0 - dot(mesh_.face_normals[f], mesh_.face_normals[g])) : 0.0;
          visit(Index(f), g, length, concavity);
        }
    };
    Boundary all_edges;
    for_each_edge([&](Index, Index, double length, double concavity) {
      all_edges.length += length;
      all_edges.concavity += length * concavity;
    });
    const double mean_concavity = all_edges.length > 0 ? all_edges.concavity / all_edges.length : 0.0;
    // a boundary's score: the fraction of its length on crease edges, whose concavity is at
    // least `crease_factor` times the mesh's mean
    for_each_edge([&](Index f, Index g, double length, double concavity) {
      if(segment_of_[f] == segment_of_[g] || segment_of_[f] == no_index || segment_of_[g] == no_index)
        return;
      Boundary& b = boundaries[std::minmax(segment_of_[f], segment_of_[g])];
      b.length += length;
      if(concavity > crease_factor * mean_concavity)
        b.concavity += length;
    });
    const double total_area = std::accumulate(area_.begin(), area_.end(), 0.0);
    while(!boundaries.empty())
    {
      const std::size_t alive = number_alive();
      if(alive <= minimum_count)
        return;
      auto weakest = boundaries.end();
      for(int round = 0; round < 2 && weakest == boundaries.end(); ++round)
      {
        if(round == 1 && alive <= maximum_count)
          return;
        std::pair<double, double> weakest_key{std::numeric_limits<double>::infinity(), 0.0};
        for(auto it = boundaries.begin(); it != boundaries.end(); ++it)
        {
          const double score = it->second.length > 0 ? it->second.concavity / it->second.length : 0.0;
          const double smaller_area = (std::min)(area_[it->first.first], area_[it->first.second]);
          const double length = it->second.length;
          const bool short_boundary = smaller_area * 4.0 * CGAL_PI >= protrusion_ratio * length * length;
          if(round == 0 && (score >= threshold || short_boundary))
            continue;
          const double smaller = total_area > 0 ? smaller_area / total_area : 0.0; // all faces degenerate: 0
          const std::pair<double, double> key{round == 0 ? score : score * std::sqrt(smaller), smaller};
          if(key < weakest_key) { weakest_key = key; weakest = it; }
        }
      }
      if(weakest == boundaries.end())
        return;
      // the smaller segment joins the larger, which keeps the larger's id
      Index kept = weakest->first.first, gone = weakest->first.second;
      if(area_[gone] > area_[kept]) std::swap(kept, gone);
      merge_into(gone, kept);
      std::map<std::pair<Index, Index>, Boundary> updated;
      for(const auto& [key, b] : boundaries)
      {
        Index a = key.first == gone ? kept : key.first, c = key.second == gone ? kept : key.second;
        if(a == c) continue;
        Boundary& u = updated[std::minmax(a, c)];
        u.length += b.length;
        u.concavity += b.concavity;
      }
      boundaries.swap(updated);
    }
  }

  // Renumbers the surviving segments 0..n-1 in their order of creation; returns n.
  std::size_t compact()
  {
    std::vector<Index> new_id(faces_.size(), no_index);
    Index next = 0;
    for(std::size_t s = 0; s < faces_.size(); ++s)
      if(!faces_[s].empty()) new_id[s] = next++;
    for(Index& id : segment_of_)
      if(id != no_index) id = new_id[id];
    return next;
  }

private:
  Index opposite_vertex(Index face, Index a, Index b) const
  {
    for(Index c : mesh_.face_vertices[face])
      if(c != a && c != b) return c;
    return a;
  }

  const Mesh_arrays& mesh_;
  std::vector<Index>& segment_of_;
  std::vector<std::vector<Index>> faces_;
  std::vector<double> area_;
};

// Face rings spanning `width` times the square root of the surface area, in mean edge
// lengths: the same room for the minimum cut on a coarse and on a fine sampling of a shape,
// 0.13 sqrt(faces) rings on a mesh of near-equilateral triangles (13 at 10,000 faces). At
// least 8, so that the cut can still straighten a jagged boundary on a coarse mesh (below
// about 4,000 faces).
inline unsigned automatic_fuzzy_region_depth(const Mesh_arrays& mesh, double width)
{
  if(mesh.number_of_faces == 0)
    return 8;
  double length_sum = 0;
  for(const auto& fv : mesh.face_vertices)
    for(int side = 0; side < 3; ++side)
      length_sum += distance(mesh.points[fv[side]], mesh.points[fv[(side + 1) % 3]]);
  const double mean_edge = length_sum / (3.0 * double(mesh.number_of_faces));
  const double rings = mean_edge > 0 ? width * std::sqrt(mesh.total_area) / mean_edge : 0.0;
  return unsigned(std::clamp(rings, 8.0, 1e6));
}

// The saliency-optimised segmentation (paper §5): salient features, fast opposite feature
// selection, saliency-optimised region growing and minimum-cut boundary smoothing,
// iterated on the unsegmented remainder until the segment budget, the iteration depth or
// the features run out; the remainder's connected components are the last segments.
// Writes segment_of[f] in [0, n) for every face and returns n.
inline std::size_t segment_mesh(const Mesh_arrays& mesh, const std::vector<double>& saliency,
                                const Segmentation_settings& settings, std::vector<Index>& segment_of,
                                Segmentation_timings* timings = nullptr)
{
  Segmentation_timings local_timings;
  Segmentation_timings& time = timings ? *timings : local_timings;
  const std::size_t n = mesh.number_of_faces;
  segment_of.assign(n, no_index);
  if(n == 0)
    return 0;

  const Dual_graph graph = make_dual_graph(mesh);
  Face_workspace workspace(n);
  const std::vector<double> relative_areas = relative_effective_areas(mesh, settings.effective_area_weight);
  Part_saliency_state part(mesh, relative_areas, settings.saliency.part_weights());
  std::vector<char> in_part(n, 0);
  Segment_table segments(mesh, segment_of);

  std::vector<Index> features;
  {
    Phase_clock clock(time.features);
    features = salient_features(mesh, saliency, settings.saliency_threshold);
  }

  // Area-weighted centroid of the remainder, kept up to date as parts are taken out of it.
  Vec3 moment{0, 0, 0};
  double remaining_area = 0;
  std::vector<Vec3> face_centroid(n);
  for(std::size_t f = 0; f < n; ++f)
  {
    const auto& fv = mesh.face_vertices[f];
    face_centroid[f] = (1.0 / 3.0) * (mesh.points[fv[0]] + mesh.points[fv[1]] + mesh.points[fv[2]]);
    moment = moment + mesh.face_areas[f] * face_centroid[f];
    remaining_area += mesh.face_areas[f];
  }
  std::size_t remaining_faces = n;
  const auto area_of = [&](const std::vector<Index>& faces) {
    double sum = 0;
    for(Index f : faces) sum += mesh.face_areas[f];
    return sum;
  };
  auto available = [&](Index f) { return segment_of[f] == no_index; };
  auto vertex_is_free = [&](Index v) {
    for(std::size_t j = mesh.vertex_faces.begin(v); j < mesh.vertex_faces.end(v); ++j)
      if(!available(mesh.vertex_faces.items[j])) return false;
    return mesh.vertex_faces.size(v) > 0;
  };

  const std::size_t budget = (settings.number_of_segments > 0 ? settings.number_of_segments
                                                              : settings.maximum_number_of_segments);
  // MINIMA_RULE grows more parts than it keeps, and then merges those that no concave
  // boundary separates: with a target count, as many as without (at least twice the
  // target), so that the target only decides where the merging stops.
  const bool merge_by_concavity = settings.variant == Segmentation_variant::MINIMA_RULE;
  const std::size_t growth_budget =
      merge_by_concavity && settings.number_of_segments > 0
          ? (std::max)(settings.maximum_number_of_segments, 2 * budget) : budget;
  std::vector<char> used(mesh.number_of_vertices, 0);
  Growth_settings growth;
  growth.minimum_part_size = settings.minimum_part_size;
  // A part that would leave less than PR_min of the surface is the body, not a part: refused
  // (before and after the smoothing), and its growth given up as soon as it is that large
  // (measured: this refusal takes 1 - RI from 0.140 to 0.134 on the development split).
  const double minimum_remainder = settings.minimum_part_size * mesh.total_area;
  // A band deeper than `maximum_band_depth` rings is not cut at once (the max flow grows
  // faster than the band): the cut runs on bands of that depth, each centred on the previous
  // cut, as many times as it takes to cover the full depth, or until the boundary stays put.
  const unsigned full_depth = settings.fuzzy_region_depth > 0
                                  ? settings.fuzzy_region_depth
                                  : automatic_fuzzy_region_depth(mesh, settings.fuzzy_region_width);
  const unsigned band_depth = (std::min)(full_depth, settings.maximum_band_depth);
  const unsigned band_passes = (full_depth + band_depth - 1) / band_depth;
  const Graph_cut_settings cut{band_depth};
  for(std::size_t iteration = 0;
      iteration < settings.maximum_iteration_depth && segments.size() + 1 < growth_budget; ++iteration)
  {
    std::vector<Index> candidates;
    for(Index v : features)
      if(!used[v] && vertex_is_free(v)) candidates.push_back(v);
    if(candidates.empty() && settings.number_of_segments > 0)
    {
      // A target count asks for more parts than there are features: seed at the most
      // salient free vertex instead.
      Index best = no_index;
      for(std::size_t v = 0; v < mesh.number_of_vertices; ++v)
        if(!used[v] && vertex_is_free(Index(v)) && (best == no_index || saliency[v] > saliency[best]))
          best = Index(v);
      if(best != no_index) candidates.push_back(best);
    }
    if(candidates.empty() || remaining_faces == 0)
      break;

    const Vec3 centre = (remaining_area > 0 ? 1.0 / remaining_area : 0.0) * moment;
    const auto [a, b] = opposite_features(mesh, candidates, centre);
    const Index seed = saliency[b] > saliency[a] ? b : a;
    used[seed] = 1;

    std::vector<Index> grown;
    {
      Phase_clock clock(time.region_growing);
      growth.maximum_area = remaining_area - minimum_remainder;
      grown = grow_region(mesh, graph, workspace, part, seed, available, growth);
      part.clear(grown);
    }
    if(grown.empty() || grown.size() >= remaining_faces || remaining_area - area_of(grown) < minimum_remainder)
      continue;

    std::vector<Index> smoothed;
    {
      Phase_clock clock(time.boundary_smoothing);
      for(Index f : grown) in_part[f] = 1;
      smoothed = smooth_part_boundary(mesh, graph, workspace, grown, in_part, available, cut);
      for(unsigned pass = 1; pass < band_passes && !smoothed.empty(); ++pass)
      {
        std::vector<Index> moved = smooth_part_boundary(mesh, graph, workspace, smoothed, in_part, available, cut);
        const bool stayed = moved.size() == smoothed.size();
        smoothed.swap(moved);
        if(stayed)
          break;
      }
      for(Index f : smoothed) in_part[f] = 0;
    }
    if(smoothed.empty() || smoothed.size() >= remaining_faces ||
       remaining_area - area_of(smoothed) < minimum_remainder)
    {
      // Any vertex this growth reached would seed the same body again: none seeds any more.
      // (On a development-split octopus the body otherwise took the remaining 56 iterations,
      // and the method was only 6 times faster than SDF there.)
      for(Index f : grown)
        for(Index v : mesh.face_vertices[f]) used[v] = 1;
      continue;
    }
    for(Index f : smoothed)
    {
      moment = moment + (-mesh.face_areas[f]) * face_centroid[f];
      remaining_area -= mesh.face_areas[f];
    }
    remaining_faces -= smoothed.size();
    segments.add(std::move(smoothed));
  }

  Phase_clock clock(time.finishing);
  for(auto& component : face_components(graph, mesh, available))
    segments.add(std::move(component));
  // Slivers left by the cuts join their neighbour first, so that they neither count against
  // a target number of segments nor weigh in the scores of the boundaries.
  const double sliver_area = settings.sliver_fraction * mesh.total_area;
  segments.merge_small(sliver_area, (std::numeric_limits<std::size_t>::max)());
  if(merge_by_concavity)
    segments.merge_weak_boundaries(settings.crease_fraction, budget,
                                   settings.number_of_segments > 0 ? settings.number_of_segments : 1,
                                   settings.concavity_threshold, settings.protrusion_ratio);
  // Without the merging, the smallest segments join a neighbour while there are more than the budget.
  segments.merge_small(sliver_area, budget);
  return segments.compact();
}

} // namespace internal
} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_INTERNAL_SEGMENTATION_H
