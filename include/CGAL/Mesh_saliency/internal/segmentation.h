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
#include <CGAL/Mesh_saliency/internal/segment_hierarchy.h>
#include <CGAL/Mesh_saliency/internal/segment_table.h>
#include <CGAL/Mesh_saliency/internal/vertex_saliency.h>
#include <CGAL/number_type_config.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <time.h> // clock_gettime (POSIX)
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
  double sub_part_fraction = 1.0 / 3.0; // MINIMA_RULE: sub-parts are cut from a segment up to this fraction of it; 0: none
  double sub_part_growth_size = 0.5;    // MINIMA_RULE: a sub-part takes every face it reaches up to this times PR_min
  double sub_part_inner_depth = 0.5;    // MINIMA_RULE: the cut may move a sub-part's boundary inwards by this fraction of its depth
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
    if(!(sub_part_fraction >= 0 && sub_part_fraction < 1))
      fail("sub_part_fraction must lie in [0, 1)");
    if(!(sub_part_growth_size >= 0) || !std::isfinite(sub_part_growth_size))
      fail("sub_part_growth_size must be finite and non-negative");
    if(!(sub_part_inner_depth > 0 && sub_part_inner_depth <= 1))
      fail("sub_part_inner_depth must lie in (0, 1]");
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
    : total_(total), wall_start_(std::chrono::steady_clock::now()), cpu_start_(cpu_seconds())
  {}
  ~Phase_clock()
  {
    total_.wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
    total_.cpu += cpu_seconds() - cpu_start_;
  }

  // The calling thread's processor time where POSIX offers it: the phases run on one thread,
  // and a process clock would also count the other threads of a program that segments
  // several meshes at once (psb_benchmark --jobs).
  static double cpu_seconds()
  {
#ifdef CLOCK_THREAD_CPUTIME_ID
    timespec t;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
#else
    return double(std::clock()) / CLOCKS_PER_SEC;
#endif
  }

private:
  Phase_time& total_;
  std::chrono::steady_clock::time_point wall_start_;
  double cpu_start_;
};

// Face rings spanning `width` times the square root of the surface area, in mean edge
// lengths: the same room for the minimum cut on a coarse and on a fine sampling of a shape,
// 0.13 sqrt(faces) rings on a mesh of near-equilateral triangles (13 at 10,000 faces). At
// least 8, so that the cut can still straighten a jagged boundary on a coarse mesh (below
// about 4,000 faces).
inline unsigned automatic_fuzzy_region_depth(const Mesh_arrays& mesh, double width)
{
  return unsigned(std::clamp(rings_spanning(mesh, width), 8.0, 1e6));
}

inline double area_of(const Mesh_arrays& mesh, const std::vector<Index>& faces)
{
  double sum = 0;
  for(Index f : faces) sum += mesh.face_areas[f];
  return sum;
}

// Whether vertex v has faces and all of them are `member`s: a seed inside a region.
template <class Member>
bool all_faces_around(const Mesh_arrays& mesh, Index v, const Member& member)
{
  for(std::size_t j = mesh.vertex_faces.begin(v); j < mesh.vertex_faces.end(v); ++j)
    if(!member(mesh.vertex_faces.items[j])) return false;
  return mesh.vertex_faces.size(v) > 0;
}

// Sets flag[v] for every vertex of the faces: those vertices seed no more.
inline void flag_vertices(const Mesh_arrays& mesh, const std::vector<Index>& faces, std::vector<char>& flag)
{
  for(Index f : faces)
    for(Index v : mesh.face_vertices[f]) flag[v] = 1;
}

// The two steps of one iteration of the segmentation, on the faces that `available` allows:
// saliency-optimised region growing from a seed vertex, then the minimum cut of the grown
// part's boundary. A fuzzy region deeper than `maximum_band_depth` rings is not cut at once
// (the max flow grows faster than the band): the cut runs on bands of that depth, each
// centred on the previous cut, as many times as it takes to cover the full depth, or until
// the boundary stays put.
class Part_cutter
{
public:
  Part_cutter(const Mesh_arrays& mesh, const Dual_graph& graph, const Segmentation_settings& settings,
              Segmentation_timings& time)
    : mesh_(mesh), graph_(graph), time_(time), workspace_(mesh.number_of_faces),
      relative_areas_(relative_effective_areas(mesh, settings.effective_area_weight)),
      part_(mesh, relative_areas_, settings.saliency.part_weights()), in_part_(mesh.number_of_faces, 0)
  {
    const unsigned full_depth = settings.fuzzy_region_depth > 0
                                    ? settings.fuzzy_region_depth
                                    : automatic_fuzzy_region_depth(mesh, settings.fuzzy_region_width);
    cut_.fuzzy_region_depth = (std::min)(full_depth, settings.maximum_band_depth);
    band_passes_ = (full_depth + cut_.fuzzy_region_depth - 1) / cut_.fuzzy_region_depth;
  }

  Face_workspace& workspace() { return workspace_; }

  template <class Available>
  std::vector<Index> grow(Index seed, const Available& available, const Growth_settings& growth)
  {
    Phase_clock clock(time_.region_growing);
    std::vector<Index> grown = grow_region(mesh_, graph_, workspace_, part_, seed, available, growth);
    part_.clear(grown);
    return grown;
  }

  // `inner_depth`: see Graph_cut_settings::inner_terminal_fraction.
  template <class Available>
  std::vector<Index> smooth(const std::vector<Index>& grown, const Available& available, double inner_depth = 1.0)
  {
    Phase_clock clock(time_.boundary_smoothing);
    cut_.inner_terminal_fraction = inner_depth;
    for(Index f : grown) in_part_[f] = 1;
    std::vector<Index> smoothed = smooth_part_boundary(mesh_, graph_, workspace_, grown, in_part_, available, cut_);
    for(unsigned pass = 1; pass < band_passes_ && !smoothed.empty(); ++pass)
    {
      std::vector<Index> moved = smooth_part_boundary(mesh_, graph_, workspace_, smoothed, in_part_, available, cut_);
      const bool stayed = moved.size() == smoothed.size();
      smoothed.swap(moved);
      if(stayed)
        break;
    }
    for(Index f : smoothed) in_part_[f] = 0;
    return smoothed;
  }

private:
  const Mesh_arrays& mesh_;
  const Dual_graph& graph_;
  Segmentation_timings& time_;
  Face_workspace workspace_;
  std::vector<double> relative_areas_;
  Part_saliency_state part_;
  std::vector<char> in_part_;
  Graph_cut_settings cut_;
  unsigned band_passes_ = 1;
};

// Sub-parts (MINIMA_RULE). A part of the main loop is at least PR_min of the surface, and its
// growth runs past the smaller protrusions on its way (a table's legs, a fish's fins), which
// the merging cannot bring back. So every segment is searched again: from each feature inside
// it, most salient first, a region grows within the segment (taking every face it reaches up
// to `sub_part_growth_size` times PR_min, then as in the main loop) and its boundary is cut.
// A sub-part is thinner than the fuzzy region, so the cut's inside terminals are not its
// deepest ring (a few faces, which the shortest cut would circle) but every face deeper than
// `sub_part_inner_depth` of its depth. A result between the sliver size and
// `sub_part_fraction` of the segment's remaining area becomes a segment of its own; the
// merging then keeps it only where a concave crease or a short boundary sets it apart. A
// feature that the growth reached, or a vertex of a new segment, seeds no more.
// (Measured on the development split, 1 - RI without a target / by model: 0.130 / 0.131
// without sub-parts; 0.117 / 0.114 with them and the deepest ring as terminal; 0.114 / 0.110
// with half the depth. The fraction and the growth size have a plateau at 0.25-0.35 and
// 0.4-0.6 of PR_min.)
inline void cut_sub_parts(const Mesh_arrays& mesh, const std::vector<double>& saliency,
                          const std::vector<Index>& features, const Segmentation_settings& settings,
                          double sliver_area, Part_cutter& cutter, Segment_table& segments,
                          const std::vector<Index>& segment_of)
{
  if(!(settings.sub_part_fraction > 0))
    return;
  Growth_settings growth;
  growth.minimum_part_size = settings.sub_part_growth_size * settings.minimum_part_size;
  std::vector<Index> seeds = features;
  std::stable_sort(seeds.begin(), seeds.end(), [&](Index u, Index v) { return saliency[u] > saliency[v]; });
  std::vector<char> tried(mesh.number_of_vertices, 0);
  const std::size_t existing = segments.size();
  for(std::size_t s = 0; s < existing; ++s)
  {
    const auto in_segment = [&](Index f) { return segment_of[f] == Index(s); };
    bool split = false;
    for(Index seed : seeds)
    {
      if(tried[seed] || !all_faces_around(mesh, seed, in_segment))
        continue;
      tried[seed] = 1;
      const double largest = settings.sub_part_fraction * segments.area(s);
      growth.maximum_area = largest;
      const std::vector<Index> grown = cutter.grow(seed, in_segment, growth);
      if(grown.empty() || area_of(mesh, grown) > largest)
      {
        flag_vertices(mesh, grown, tried);
        continue;
      }
      std::vector<Index> smoothed = cutter.smooth(grown, in_segment, settings.sub_part_inner_depth);
      const double area = area_of(mesh, smoothed);
      if(smoothed.empty() || area > largest || area < sliver_area)
      {
        flag_vertices(mesh, grown, tried);
        continue;
      }
      flag_vertices(mesh, smoothed, tried);
      segments.split_off(s, std::move(smoothed));
      split = true;
    }
    if(split)
      segments.prune(s);
  }
}

// With a target count above the number of segments the pipeline found, pieces are cut from
// the largest segments until there are as many: from the most salient inner vertex not tried
// yet, a region takes every face it reaches up to the sliver size (at most a third of the
// segment), and the minimum cut smooths its boundary. A small piece at a salient tip costs the
// least agreement with a segmentation that has one segment fewer (measured on the development
// split, out of fold, 1 - RI by model: 0.1143 with sliver-sized pieces, 0.1146 with 1 % of
// the area, 0.1155 with PR_min / 2; halving a segment costs the most). Where no vertex gives a piece,
// the region grown as it is, or else half the segment, or else one face, is taken: fewer
// segments than asked are left only when every segment is one face.
inline void split_to_count(const Mesh_arrays& mesh, const Dual_graph& graph, const std::vector<double>& saliency,
                           const Segmentation_settings& settings, std::size_t count, Part_cutter& cutter,
                           Segment_table& segments, const std::vector<Index>& segment_of)
{
  std::size_t alive = segments.number_alive();
  if(alive >= count)
    return;
  // the largest segments first: a heap of (area, id), entries dropped when stale
  std::vector<std::pair<double, std::size_t>> heap;
  auto push = [&](std::size_t t) {
    if(segments.faces(t).size() > 1)
    {
      heap.emplace_back(segments.area(t), t);
      std::push_heap(heap.begin(), heap.end());
    }
  };
  for(std::size_t t = 0; t < segments.size(); ++t) push(t);
  std::vector<char> tried(mesh.number_of_vertices, 0);
  constexpr int tries_per_cut = 8;
  while(alive < count && !heap.empty())
  {
    std::pop_heap(heap.begin(), heap.end());
    const double area = heap.back().first; // not a structured binding: lambdas capture s (C++17)
    const std::size_t s = heap.back().second;
    heap.pop_back();
    if(area != segments.area(s) || segments.faces(s).size() < 2)
      continue; // stale
    const auto in_segment = [&](Index f) { return segment_of[f] == Index(s); };
    const std::size_t size = segments.faces(s).size();
    std::vector<Index> seeds;
    for(Index f : segments.faces(s))
      for(Index v : mesh.face_vertices[f])
        if(!tried[v] && all_faces_around(mesh, v, in_segment)) { tried[v] = 1; seeds.push_back(v); }
    for(Index v : seeds) tried[v] = 0;
    std::stable_sort(seeds.begin(), seeds.end(), [&](Index u, Index v) { return saliency[u] > saliency[v]; });
    if(seeds.size() > std::size_t(tries_per_cut)) seeds.resize(tries_per_cut);
    Growth_settings growth;
    growth.minimum_part_size = 1.0;
    growth.maximum_area = (std::min)(segments.area(s) / 3.0, settings.sliver_fraction * mesh.total_area);
    std::vector<Index> piece, fallback;
    for(Index seed : seeds)
    {
      tried[seed] = 1;
      const std::vector<Index> grown = cutter.grow(seed, in_segment, growth);
      if(grown.empty() || grown.size() >= size)
        continue;
      if(fallback.empty()) fallback = grown;
      piece = cutter.smooth(grown, in_segment, settings.sub_part_inner_depth);
      if(!piece.empty() && piece.size() < size)
        break;
      piece.clear();
    }
    if(piece.empty()) piece = fallback;
    if(piece.empty())
    {
      Growth_settings half;
      half.minimum_part_size = 1.0; // every face it reaches, up to half the segment
      half.maximum_area = 0.5 * segments.area(s);
      piece = cutter.grow(mesh.face_vertices[segments.faces(s).front()][0], in_segment, half);
      if(piece.empty() || piece.size() >= size)
        piece.assign(1, segments.faces(s).front()); // a few faces without an inner vertex
    }
    const std::size_t cut = segments.split_off(s, std::move(piece));
    segments.prune(s);
    std::vector<std::size_t> changed = segments.split_disconnected(s, graph, cutter.workspace()); // the rest may be in pieces
    changed.push_back(s);
    changed.push_back(cut);
    alive += changed.size() - 1;
    for(std::size_t t : changed) push(t);
  }
}

// The saliency-optimised segmentation (paper §5): salient features, fast opposite feature
// selection, saliency-optimised region growing and minimum-cut boundary smoothing,
// iterated on the unsegmented remainder until the segment budget, the iteration depth or
// the features run out; the remainder's connected components are the last segments. With
// MINIMA_RULE, sub-parts are then cut from the segments. These are the hierarchy's leaves
// (cut further if a target count asks for more); the hierarchy's merges then take them down
// to one segment per connected component: with MINIMA_RULE, the segments that no concave
// crease sets apart first, then the least salient boundaries; with PAPER, the smallest segment
// into its neighbour.
inline void build_segment_hierarchy(const Mesh_arrays& mesh, const std::vector<double>& saliency,
                                    const Segmentation_settings& settings, Segment_hierarchy_data& hierarchy,
                                    Segmentation_timings* timings = nullptr)
{
  Segmentation_timings local_timings;
  Segmentation_timings& time = timings ? *timings : local_timings;
  const std::size_t n = mesh.number_of_faces;
  hierarchy = Segment_hierarchy_data();
  std::vector<Index> segment_of(n, no_index);
  if(n == 0)
    return;

  const Dual_graph graph = make_dual_graph(mesh);
  Part_cutter cutter(mesh, graph, settings, time);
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
  for(std::size_t iteration = 0;
      iteration < settings.maximum_iteration_depth && segments.size() + 1 < growth_budget; ++iteration)
  {
    std::vector<Index> candidates;
    for(Index v : features)
      if(!used[v] && vertex_is_free(v)) candidates.push_back(v);
    if(candidates.empty() || remaining_faces == 0)
      break;

    const Vec3 centre = (remaining_area > 0 ? 1.0 / remaining_area : 0.0) * moment;
    const auto [a, b] = opposite_features(mesh, candidates, centre);
    const Index seed = saliency[b] > saliency[a] ? b : a;
    used[seed] = 1;

    growth.maximum_area = remaining_area - minimum_remainder;
    const std::vector<Index> grown = cutter.grow(seed, available, growth);
    if(grown.empty() || grown.size() >= remaining_faces || remaining_area - area_of(mesh, grown) < minimum_remainder)
      continue;

    std::vector<Index> smoothed = cutter.smooth(grown, available);
    if(smoothed.empty() || smoothed.size() >= remaining_faces ||
       remaining_area - area_of(mesh, smoothed) < minimum_remainder)
    {
      // Any vertex this growth reached would seed the same body again: none seeds any more.
      // (On a development-split octopus the body otherwise took the remaining 56 iterations,
      // and the method was only 6 times faster than SDF there.)
      flag_vertices(mesh, grown, used);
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

  // Slivers left by the cuts join their neighbour first, so that they neither count against
  // a target number of segments nor weigh in the scores of the boundaries.
  const double sliver_area = settings.sliver_fraction * mesh.total_area;
  const std::size_t any_count = (std::numeric_limits<std::size_t>::max)();
  {
    Phase_clock clock(time.finishing);
    for(auto& component : face_components(graph, mesh, available))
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
  split_to_count(mesh, graph, saliency, settings, target, cutter, segments, segment_of);

  Phase_clock clock(time.finishing);
  std::vector<std::pair<Index, Index>> merges;
  segments.log_merges(&merges);
  const std::vector<Index> leaf = segments.alive_numbering(hierarchy.leaves);
  hierarchy.leaf_of.resize(n);
  for(std::size_t f = 0; f < n; ++f) hierarchy.leaf_of[f] = leaf[segment_of[f]];
  if(merge_by_concavity)
    hierarchy.automatic = segments.merge_weak_boundaries(settings.crease_fraction, settings.maximum_number_of_segments,
                                                         settings.concavity_threshold, settings.protrusion_ratio);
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

// The segmentation: the hierarchy's level with the target number of segments, or its
// automatic level. Writes segment_of[f] in [0, n) for every face and returns n.
inline std::size_t segment_mesh(const Mesh_arrays& mesh, const std::vector<double>& saliency,
                                const Segmentation_settings& settings, std::vector<Index>& segment_of,
                                Segmentation_timings* timings = nullptr)
{
  Segment_hierarchy_data hierarchy;
  build_segment_hierarchy(mesh, saliency, settings, hierarchy, timings);
  return hierarchy.level(settings.number_of_segments > 0 ? settings.number_of_segments : hierarchy.automatic,
                         segment_of);
}

} // namespace internal
} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_INTERNAL_SEGMENTATION_H
