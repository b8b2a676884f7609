// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_INTERNAL_SEGMENTATION_STEPS_H
#define CGAL_MESH_SALIENCY_INTERNAL_SEGMENTATION_STEPS_H

#include <CGAL/license/Mesh_saliency.h>

// The steps of the segmentation that segmentation_impl.h puts together: the part cutter
// (region growing, then the boundary's minimum cut), the sub-parts, the split to a target count.

#include <CGAL/Mesh_saliency/internal/boundary_graph_cut.h>
#include <CGAL/Mesh_saliency/internal/dual_graph.h>
#include <CGAL/Mesh_saliency/internal/mesh_arrays.h>
#include <CGAL/Mesh_saliency/internal/parallel_blocks.h>
#include <CGAL/Mesh_saliency/internal/part_saliency.h>
#include <CGAL/Mesh_saliency/internal/region_growing.h>
#include <CGAL/Mesh_saliency/internal/rings.h>
#include <CGAL/Mesh_saliency/internal/salient_features.h>
#include <CGAL/Mesh_saliency/internal/segment_table.h>
#include <CGAL/Mesh_saliency/internal/segmentation.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Mesh_saliency {
namespace internal {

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

// MINIMA_RULE: whether a part that the main loop cut is set apart from the remainder (the faces
// with no segment yet) as the merging would keep a boundary (Segment_table::merge_weak_boundaries):
// its boundary with the remainder runs along crease edges over at least `threshold` of its
// length (on a noisy mesh, scaled by the boundary's mean concavity over `crease_magnitude` times
// the mesh's mean, when that is below 1), or it is short for the part. A part that is neither is
// a piece of a smooth body that the cut left where it found no better place: refused, it does not
// come back as body chunks whose boundaries with each other are each short for one of them,
// which the merging keeps (the limbed sphere of pipeline_scaling at 1.31M faces came back in 10
// segments). Its boundary with the parts taken before does not count: a body chunk next to a
// limb borders the limb's crease.
class Remainder_boundary_test
{
public:
  Remainder_boundary_test(const Mesh_arrays& mesh, double mean_concavity, double crease_factor, double threshold,
                          double crease_magnitude, double protrusion_ratio)
    : mesh_(mesh), mean_concavity_(mean_concavity), crease_factor_(crease_factor), threshold_(threshold),
      crease_magnitude_(crease_magnitude), protrusion_ratio_(protrusion_ratio)
  {}

  bool sets_apart(const std::vector<Index>& part, const std::vector<Index>& segment_of)
  {
    if(!(threshold_ > 0))
      return true;
    in_part_.resize(mesh_.number_of_faces, 0);
    for(Index f : part) in_part_[f] = 1;
    double length = 0, crease = 0, magnitude = 0;
    for(Index f : part)
      for(int side = 0; side < 3; ++side)
      {
        const Index g = mesh_.face_neighbors[f][side];
        if(g == no_index || in_part_[g] || segment_of[g] != no_index)
          continue;
        const Edge_geometry e = edge_geometry(mesh_, f, side);
        length += e.length;
        magnitude += e.length * e.concavity();
        if(e.concavity() > crease_factor_ * mean_concavity_)
          crease += e.length;
      }
    for(Index f : part) in_part_[f] = 0;
    if(!(length > 0)) // no boundary with the remainder (a whole component): nothing to judge
      return true;
    const double score = crease / length * Segment_table::crease_depth(magnitude, length, crease_magnitude_, mean_concavity_);
    return score >= threshold_ || Segment_table::shortness(area_of(mesh_, part), length, protrusion_ratio_) >= 1;
  }

private:
  const Mesh_arrays& mesh_;
  double mean_concavity_, crease_factor_, threshold_, crease_magnitude_, protrusion_ratio_;
  std::vector<char> in_part_;
};

// The two steps of one iteration of the segmentation, on the faces that `available` allows:
// saliency-optimised region growing from a seed vertex, then the minimum cut of the grown
// part's boundary. A fuzzy region deeper than `maximum_band_depth` rings is cut coarse to
// fine: the max flow costs more than the region's size (its augmenting paths lengthen with
// the depth), and on a fine mesh most of that region is far from where the cut ends up. First
// a cut of the whole region with clusters of faces as its nodes (radius r = 1.4 times the
// cube root of the depth, 7 rings at 149), then a cut of the faces within 3 r rings of that
// coarse boundary, which brings it onto the mesh's own edges: the max flow then works on a
// graph about r^2 times smaller than the region plus a band of depth 6 r along the boundary.
class Part_cutter
{
public:
  Part_cutter(const Mesh_arrays& mesh, const Dual_graph& graph, const Segmentation_settings& settings,
              Segmentation_timings& time)
    : mesh_(mesh), graph_(graph), time_(time), workspace_(mesh.number_of_faces),
      relative_areas_(std::make_shared<const std::vector<double>>(
          relative_effective_areas(mesh, settings.effective_area_weight, settings.parallel))),
      part_weights_(settings.saliency.part_weights()), part_(mesh, *relative_areas_, part_weights_),
      in_part_(mesh.number_of_faces, 0)
  {
    const unsigned full_depth = settings.fuzzy_region_depth > 0
                                    ? settings.fuzzy_region_depth
                                    : automatic_fuzzy_region_depth(mesh, settings.fuzzy_region_width);
    cut_.fuzzy_region_depth = full_depth;
    if(full_depth > settings.maximum_band_depth)
    {
      // (Measured on 38 development models Loop-subdivided twice, automatic depths 60-120,
      // against cuts in passes of 64-ring bands, 1 - RI automatic / by model: clean 0.123 /
      // 0.120 -> 0.118 / 0.102, with noise of 0.2 edge lengths 0.172 / 0.149 -> 0.161 / 0.139,
      // the cuts 2-3 times faster; a fine band of 2 r: 0.115 / 0.104 and 0.175 / 0.160.)
      cut_.cluster_radius = (std::max)(1u, unsigned(std::lround(1.4 * std::cbrt(double(full_depth)))));
      fine_cut_ = cut_;
      fine_cut_.cluster_radius = 0;
      fine_cut_.fuzzy_region_depth = 3 * cut_.cluster_radius;
    }
  }

  // A cutter for another thread: the same mesh, settings and effective areas, scratch space and
  // timings of its own. Its parts are those `prototype` would cut: nothing carries over from
  // one part to the next (the part's state and the workspaces are emptied after each).
  Part_cutter(const Part_cutter& prototype, Segmentation_timings& time)
    : mesh_(prototype.mesh_), graph_(prototype.graph_), time_(time), workspace_(mesh_.number_of_faces),
      relative_areas_(prototype.relative_areas_), part_weights_(prototype.part_weights_),
      part_(mesh_, *relative_areas_, part_weights_), in_part_(mesh_.number_of_faces, 0), cut_(prototype.cut_),
      fine_cut_(prototype.fine_cut_)
  {}

  Face_workspace& workspace() { return workspace_; }
  Segmentation_timings& timings() { return time_; }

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
    fine_cut_.inner_terminal_fraction = inner_depth;
    for(Index f : grown) in_part_[f] = 1;
    std::vector<Index> smoothed = smooth_part_boundary(mesh_, graph_, workspace_, cut_workspace_, grown, in_part_, available, cut_);
    if(cut_.cluster_radius > 0 && !smoothed.empty())
      smoothed = smooth_part_boundary(mesh_, graph_, workspace_, cut_workspace_, smoothed, in_part_, available, fine_cut_);
    for(Index f : smoothed) in_part_[f] = 0;
    return smoothed;
  }

private:
  const Mesh_arrays& mesh_;
  const Dual_graph& graph_;
  Segmentation_timings& time_;
  Face_workspace workspace_;
  Boundary_cut_workspace cut_workspace_;
  std::shared_ptr<const std::vector<double>> relative_areas_; // shared with the other threads' cutters
  Part_weights part_weights_;
  Part_saliency_state part_;
  std::vector<char> in_part_;
  Graph_cut_settings cut_, fine_cut_;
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
// (Measured on the first 95 development models, 1 - RI without a target / by model: 0.130 /
// 0.131 without sub-parts; 0.117 / 0.114 with them and the deepest ring as terminal; 0.114 /
// 0.110 with half the depth. On the 190, out of fold: 0.1084 / 0.1061 from a quarter of the
// depth on, chosen by all five folds over half (0.1098 / 0.1081) and over 0.05-0.15 and 0.75
// (in sample 0.1088-0.1089 / 0.1068-0.1072 and 0.1115 / 0.1084). The fraction and the growth
// size have a plateau at 0.25-0.35 and 0.4-0.6 of PR_min.)
//
// The segments are searched independently: a search grows only within its segment, and a vertex
// it stops seeding has a face in that segment, so it could seed no other. With `settings.parallel`
// the searches run on TBB's threads, each with a cutter of its own; the sub-parts are then split
// off in the order of the segments, so that the ids are those of the sequential search.
inline void cut_sub_parts(const Mesh_arrays& mesh, const std::vector<double>& saliency,
                          const std::vector<Index>& features, const Segmentation_settings& settings,
                          double sliver_area, Part_cutter& cutter, Segment_table& segments,
                          const std::vector<Index>& segment_of)
{
  if(!(settings.sub_part_fraction > 0))
    return;
  std::vector<Index> seeds = features;
  std::stable_sort(seeds.begin(), seeds.end(), [&](Index u, Index v) { return saliency[u] > saliency[v]; });
  const std::size_t existing = segments.size();
  std::vector<std::vector<std::vector<Index>>> found(existing);

  // The sub-parts of segment s, in the order they are found. `taken` holds the faces of those
  // found so far: out of the segment from then on, as if already split off.
  const auto search = [&](std::size_t s, Part_cutter& part_cutter, Stamped_set& taken, Stamped_set& tried) {
    taken.clear();
    tried.clear();
    const auto in_segment = [&](Index f) { return segment_of[f] == Index(s) && !taken.contains(f); };
    const auto seed_no_more = [&](const std::vector<Index>& faces) {
      for(Index f : faces)
        for(Index v : mesh.face_vertices[f]) tried.insert(v);
    };
    Growth_settings growth;
    growth.minimum_part_size = settings.sub_part_growth_size * settings.minimum_part_size;
    double area_left = segments.area(s);
    for(Index seed : seeds)
    {
      if(tried.contains(seed) || !all_faces_around(mesh, seed, in_segment))
        continue;
      tried.insert(seed);
      const double largest = settings.sub_part_fraction * area_left;
      growth.maximum_area = largest;
      const std::vector<Index> grown = part_cutter.grow(seed, in_segment, growth);
      if(grown.empty() || area_of(mesh, grown) > largest)
      {
        seed_no_more(grown);
        continue;
      }
      std::vector<Index> smoothed = part_cutter.smooth(grown, in_segment, settings.sub_part_inner_depth);
      const double area = area_of(mesh, smoothed);
      if(smoothed.empty() || area > largest || area < sliver_area)
      {
        seed_no_more(grown);
        continue;
      }
      seed_no_more(smoothed);
      for(Index f : smoothed) taken.insert(f);
      area_left -= area; // as Segment_table::split_off() takes it from the segment's area
      found[s].push_back(std::move(smoothed));
    }
  };

  bool searched = false;
  if(settings.parallel && existing > 1 && mesh.number_of_faces >= minimum_parallel_size)
  {
    // the largest segments first: a search costs about its segment's size
    std::vector<std::size_t> order(existing);
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return segments.faces(a).size() > segments.faces(b).size();
    });
    struct Searcher
    {
      explicit Searcher(const Part_cutter& prototype, const Mesh_arrays& mesh)
        : cutter(prototype, time), taken(mesh.number_of_faces), tried(mesh.number_of_vertices)
      {}
      Segmentation_timings time;
      Part_cutter cutter;
      Stamped_set taken, tried;
    };
    Segmentation_timings& total = cutter.timings();
    const auto start = std::chrono::steady_clock::now();
    double growth_wall = 0, smoothing_wall = 0;
    searched = parallel_for_each_index(
        existing, [&] { return std::make_unique<Searcher>(cutter, mesh); },
        [&](std::unique_ptr<Searcher>& searcher, std::size_t i) {
          search(order[i], searcher->cutter, searcher->taken, searcher->tried);
        },
        [&](const std::unique_ptr<Searcher>& searcher) {
          total.region_growing.cpu += searcher->time.region_growing.cpu;
          total.boundary_smoothing.cpu += searcher->time.boundary_smoothing.cpu;
          growth_wall += searcher->time.region_growing.wall;
          smoothing_wall += searcher->time.boundary_smoothing.wall;
        });
    // The threads' times overlap: the elapsed time is shared out between the two phases.
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if(searched && growth_wall + smoothing_wall > 0)
    {
      total.region_growing.wall += elapsed * growth_wall / (growth_wall + smoothing_wall);
      total.boundary_smoothing.wall += elapsed * smoothing_wall / (growth_wall + smoothing_wall);
    }
  }
  if(!searched)
  {
    Stamped_set taken(mesh.number_of_faces), tried(mesh.number_of_vertices);
    for(std::size_t s = 0; s < existing; ++s)
      search(s, cutter, taken, tried);
  }
  for(std::size_t s = 0; s < existing; ++s)
  {
    for(std::vector<Index>& part : found[s])
      segments.split_off(s, std::move(part));
    if(!found[s].empty())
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

} // namespace internal
} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_INTERNAL_SEGMENTATION_STEPS_H
