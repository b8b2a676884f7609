// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_INTERNAL_SEGMENT_TABLE_H
#define CGAL_MESH_SALIENCY_INTERNAL_SEGMENT_TABLE_H

#include <CGAL/license/Mesh_saliency.h>

#include <CGAL/Mesh_saliency/internal/dual_graph.h>
#include <CGAL/Mesh_saliency/internal/mesh_arrays.h>
#include <CGAL/number_type_config.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_saliency {
namespace internal {

// Per-face segment ids, and the segments' faces, with merging of a segment into a neighbour.
class Segment_table
{
public:
  Segment_table(const Mesh_arrays& mesh, std::vector<Index>& segment_of)
    : mean_concavity_(internal::mean_concavity(mesh)), mesh_(mesh), segment_of_(segment_of)
  {}

  std::size_t add(std::vector<Index> faces)
  {
    for(Index f : faces) segment_of_[f] = Index(faces_.size());
    area_.push_back(0);
    for(Index f : faces) area_.back() += mesh_.face_areas[f];
    faces_.push_back(std::move(faces));
    return faces_.size() - 1;
  }
  std::size_t size() const { return faces_.size(); }
  double mean_concavity() const { return mean_concavity_; }
  double area(std::size_t s) const { return area_[s]; }
  const std::vector<Index>& faces(std::size_t s) const { return faces_[s]; }

  // Moves `faces`, all of them in segment s, to a new segment; returns its id. The faces
  // stay listed in s (so that a split costs the new segment's size, not s's) until prune(s).
  std::size_t split_off(std::size_t s, std::vector<Index> faces)
  {
    const std::size_t t = add(std::move(faces));
    area_[s] -= area_[t];
    return t;
  }
  void prune(std::size_t s)
  {
    std::vector<Index>& listed = faces_[s];
    listed.erase(std::remove_if(listed.begin(), listed.end(), [&](Index f) { return segment_of_[f] != Index(s); }),
                 listed.end());
  }

  // Splits every segment into its edge-connected pieces; the largest piece keeps the id.
  void split_disconnected(const Dual_graph& graph, Face_workspace& workspace)
  {
    workspace.mark.clear();
    const std::size_t existing = faces_.size();
    for(std::size_t s = 0; s < existing; ++s)
      split_disconnected(s, graph, workspace, false);
  }

  // Splits segment s into its edge-connected pieces, the largest keeping the id; returns the
  // ids of the others. (Walks the segment's own faces: face_components() would walk the
  // whole mesh.)
  std::vector<std::size_t> split_disconnected(std::size_t s, const Dual_graph& graph, Face_workspace& workspace,
                                              bool clear_marks = true)
  {
    if(clear_marks)
      workspace.mark.clear();
    std::vector<std::vector<Index>> pieces;
    for(Index f : faces_[s])
    {
      if(workspace.mark.contains(f))
        continue;
      pieces.emplace_back();
      visit_faces(
          graph, workspace, std::vector<Index>{f}, [](Index) { return true; },
          [&](Index g) { return segment_of_[g] == Index(s); },
          [&](Index g, Index) {
            workspace.mark.insert(g);
            pieces.back().push_back(g);
          });
    }
    std::vector<std::size_t> added;
    if(pieces.size() < 2)
      return added;
    std::stable_sort(pieces.begin(), pieces.end(), [](const auto& a, const auto& b) { return a.size() > b.size(); });
    for(std::size_t i = 1; i < pieces.size(); ++i)
      added.push_back(split_off(s, std::move(pieces[i])));
    prune(s);
    return added;
  }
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

  // From now on, every merge (gone, kept) is appended to `log`, in table ids.
  void log_merges(std::vector<std::pair<Index, Index>>* log) { merge_log_ = log; }

  // Table id -> the number of the segment among the alive ones, in creation order (no_index
  // for merged segments); `count` receives how many are alive.
  std::vector<Index> alive_numbering(std::size_t& count) const
  {
    std::vector<Index> number(faces_.size(), no_index);
    count = 0;
    for(std::size_t s = 0; s < faces_.size(); ++s)
      if(!faces_[s].empty()) number[s] = Index(count++);
    return number;
  }

  void merge_into(std::size_t s, std::size_t t)
  {
    if(merge_log_ != nullptr)
      merge_log_->emplace_back(Index(s), Index(t));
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

  // How short a boundary of length `length` is for its smaller side, of area `smaller_area`, in
  // [0, 1]: the side's protrusion (its area over that of the disk the boundary spans, l^2 / 4 pi)
  // over `protrusion_ratio`, at most 1; 1 is a short boundary (see merge_weak_boundaries). A
  // ratio of 0 makes every boundary short, an infinite one none.
  static double shortness(double smaller_area, double length, double protrusion_ratio)
  {
    const double short_area = protrusion_ratio * length * length / (4.0 * CGAL_PI);
    if(std::isnan(short_area)) // an infinite ratio and no length
      return 0.0;
    return short_area > 0 ? (std::min)(1.0, smaller_area / short_area) : 1.0;
  }

  // Each segment's perimeter for the shortness relief (see set_crease_magnitude()): the lengths of
  // its boundaries (the keys of `boundaries`, pairs of segment ids, map to values with a
  // `length`), less those with a neighbour smaller than `carried_ratio` times its area: the parts
  // it carries. 0: the whole perimeter.
  template <class BoundaryMap>
  static void relief_perimeters(const BoundaryMap& boundaries, const std::vector<double>& area, double carried_ratio,
                                std::vector<double>& perimeter)
  {
    perimeter.assign(area.size(), 0.0);
    for(const auto& [key, b] : boundaries)
    {
      if(!(area[key.second] < carried_ratio * area[key.first]))
        perimeter[key.first] += b.length;
      if(!(area[key.first] < carried_ratio * area[key.second]))
        perimeter[key.second] += b.length;
    }
  }

  // In [0, 1]: how deep a boundary's creases are on a noisy mesh, its mean concavity (`magnitude`,
  // the length-weighted sum of its edges' concavities, over `length`) over `crease_magnitude`
  // times the mesh's mean, at most 1 (see set_crease_magnitude()); 1 where there is nothing to
  // measure against (a clean mesh's 0 magnitude, a flat mesh, no length).
  static double crease_depth(double magnitude, double length, double crease_magnitude, double mean_concavity)
  {
    if(!(crease_magnitude > 0 && mean_concavity > 0 && length > 0))
      return 1.0;
    return (std::min)(1.0, magnitude / (length * crease_magnitude * mean_concavity));
  }

  // Minima rule: two segments whose shared boundary does not run along a concave crease are
  // not two parts. The concavity of an edge is (1 - cos dihedral) / 2 where the surface folds
  // inwards, 0 where it is convex; a crease edge is more than `crease_factor` times as
  // concave as the length-weighted mean over all edges of the mesh (relative, so that it does
  // not depend on the sampling density). A boundary's score is the fraction of its length on
  // crease edges: a mean would let a few very concave edges (where the boundary crosses the
  // foot of a third part) keep a flat boundary.
  // Each merge takes the weakest boundary of two rounds. First the weak boundaries, whose
  // score is below `threshold`, lowest score first (the smaller side first on a tie). When
  // there is none, any boundary, the least salient first: least score times the square root
  // of the smaller side's relative area (Hoffman and Singh's salience grows with the
  // boundary's strength and the part's size), so that a small count is reached by merging
  // small pieces rather than whole parts. Merging goes on down to one segment per connected
  // component (the merge log is the hierarchy); returns the automatic count: the number of
  // segments the first time no weak boundary is left with at most `automatic_budget` segments.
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
  // Below the automatic level, a boundary kept for being short is as much a part boundary as one
  // kept for its creases: its strength is at least `short_boundary_score` times the crease
  // threshold, in proportion to its protrusion up to `protrusion_ratio`. (Measured on the
  // development split's 190 models, 1 - RI with the human counts: 0.1106 with the crease score
  // alone, 0.1081 with 2, in sample and out of fold; in sample 0.1098 with 1, 0.1092-0.1104 with
  // 3-10; the automatic level changes on 3 models. At sub_part_inner_depth 0.25, 0.1092
  // and 0.1061.)
  // With `weak_only`, the merging stops when no weak boundary is left (and returns the number
  // of segments then).
  std::size_t merge_weak_boundaries(double threshold, std::size_t automatic_budget, double crease_factor,
                                    double protrusion_ratio, bool weak_only = false, double short_boundary_score = 0.0)
  {
    struct Boundary { double length = 0, concavity = 0, magnitude = 0; };
    std::map<std::pair<Index, Index>, Boundary> boundaries;
    struct Boundary_edge { Boundary* boundary; double length, concavity; };
    std::vector<Boundary_edge> boundary_edges;
    for(std::size_t f = 0; f < mesh_.number_of_faces; ++f)
      for(int side = 0; side < 3; ++side)
      {
        const Index g = mesh_.face_neighbors[f][side];
        if(g == no_index || g < f)
          continue;
        const Index s = segment_of_[f], t = segment_of_[g];
        if(s == t || s == no_index || t == no_index)
          continue;
        const Edge_geometry e = edge_geometry(mesh_, Index(f), side);
        const double concavity = e.concavity();
        Boundary& b = boundaries[std::minmax(s, t)];
        b.length += e.length;
        b.magnitude += e.length * concavity;
        boundary_edges.push_back({&b, e.length, concavity});
      }
    // a boundary's score: the fraction of its length on crease edges, whose concavity is at
    // least `crease_factor` times the mesh's mean
    for(const Boundary_edge& e : boundary_edges)
      if(e.concavity > crease_factor * mean_concavity_)
        e.boundary->concavity += e.length;
    const double total_area = std::accumulate(area_.begin(), area_.end(), 0.0);
    std::size_t automatic = 0;
    std::vector<double> perimeter; // of each segment: its boundaries with all its neighbours
    const bool spare_short = crease_magnitude_ > 0 && shortness_relief_ > 0;
    while(!boundaries.empty())
    {
      const std::size_t alive = number_alive();
      if(spare_short)
      {
        relief_perimeters(boundaries, area_, carried_ratio_, perimeter);
      }
      auto weakest = boundaries.end();
      for(int round = 0; round < (weak_only ? 1 : 2) && weakest == boundaries.end(); ++round)
      {
        if(round == 1 && automatic == 0 && alive <= automatic_budget)
          automatic = alive;
        std::pair<double, double> weakest_key{std::numeric_limits<double>::infinity(), 0.0};
        for(auto it = boundaries.begin(); it != boundaries.end(); ++it)
        {
          double score = it->second.length > 0 ? it->second.concavity / it->second.length : 0.0;
          const Index smaller_side =
              area_[it->first.first] <= area_[it->first.second] ? it->first.first : it->first.second;
          const double smaller_area = area_[smaller_side];
          const double length = it->second.length;
          const double short_part = shortness(smaller_area, length, protrusion_ratio);
          double depth = crease_depth(it->second.magnitude, length, crease_magnitude_, mean_concavity_);
          if(spare_short && depth < 1)
            depth += (1.0 - depth) * std::pow(shortness(smaller_area, perimeter[smaller_side], protrusion_ratio),
                                              shortness_relief_);
          score *= depth;
          if(round == 0 && score >= threshold)
            continue;
          if(round == 0 && short_part >= 1)
            continue;
          const double smaller = total_area > 0 ? smaller_area / total_area : 0.0; // all faces degenerate: 0
          const double strength = (std::max)(score, short_boundary_score * threshold * short_part);
          const std::pair<double, double> key{round == 0 ? score : strength * std::sqrt(smaller), smaller};
          if(key < weakest_key) { weakest_key = key; weakest = it; }
        }
      }
      if(weakest == boundaries.end())
        break;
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
        u.magnitude += b.magnitude;
      }
      boundaries.swap(updated);
    }
    return automatic > 0 ? automatic : number_alive();
  }

  // From now on, merge_weak_boundaries() scales a boundary's score by its mean concavity over
  // `magnitude` times the mesh's mean, when that is below 1 (0: not at all). On a noisy mesh,
  // even smoothed, a cut that wanders along the noise's grooves finds enough edges above the
  // crease factor to pass for a crease, but their concavity stays a few times the mean, where
  // a part's crease is tens of times (measured on a noisy cup's boundaries: 2 to 8 against 29 at
  // the handle). Clean meshes keep 0: their limbs' creases are mild and the test would merge them.
  // With `shortness_relief` p > 0, a part that protrudes is spared part of the scaling: the
  // factor d becomes d + (1 - d) s^p, with s the shortness() of the smaller side for its whole
  // perimeter (its boundaries with all its neighbours), in [0, 1]. Noisy limbs meet the body at
  // mild creases (wings, legs: mean concavity 2 to 6 times the mesh's mean) no deeper than the
  // noise's long grooves around a cup's body (9 to 13): depth alone cannot tell them apart, a
  // protrusion can. The whole perimeter, not the pair's boundary: a chunk of a smooth body (the
  // coarse-to-fine cut's defect) has a short boundary with each neighbour but a long perimeter.
  // Except the boundaries with neighbours smaller than `carried_ratio` times the side's area
  // (relief_perimeters()): the parts that the side carries, a head's ears, do not make it any
  // less a protrusion (a body chunk's neighbours are the body and chunks of its size).
  // (Measured on the 190 development models, benchmark/README.md, issue 26.)
  void set_crease_magnitude(double magnitude, double shortness_relief = 0, double carried_ratio = 0)
  {
    crease_magnitude_ = magnitude;
    shortness_relief_ = shortness_relief;
    carried_ratio_ = carried_ratio;
  }

private:
  double mean_concavity_;
  double crease_magnitude_ = 0, shortness_relief_ = 0;
  double carried_ratio_ = 0;
  const Mesh_arrays& mesh_;
  std::vector<Index>& segment_of_;
  std::vector<std::vector<Index>> faces_;
  std::vector<double> area_;
  std::vector<std::pair<Index, Index>>* merge_log_ = nullptr;
};

} // namespace internal
} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_INTERNAL_SEGMENT_TABLE_H
