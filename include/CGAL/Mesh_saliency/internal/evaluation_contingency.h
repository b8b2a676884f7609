// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_INTERNAL_EVALUATION_CONTINGENCY_H
#define CGAL_MESH_SALIENCY_INTERNAL_EVALUATION_CONTINGENCY_H

#include <CGAL/license/Mesh_saliency.h>

// Hamming distance, Rand index and consistency errors only depend on the
// overlaps of the segments of S1 with those of S2 (face count and area of each
// non-empty intersection), so they are computed from a sparse contingency
// table in O(n log n) instead of over the O(n^2) pairs of faces. A dense
// k1 x k2 table would be O(n^2) memory for over-segmentations.

#include <CGAL/Mesh_saliency/internal/evaluation_labels.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_saliency {
namespace internal {

struct Contingency_cell
{
  std::uint32_t row, column; // label in S1, label in S2
  std::uint64_t count;
  double area;
};

struct Contingency_table
{
  std::vector<Contingency_cell> cells; // non-empty intersections only
  // Marginals, summed from the cells so that a segment covered by a single
  // cell gets exactly that cell's area (identical inputs then score exactly 0).
  std::vector<std::uint64_t> row_counts, column_counts;
  std::vector<double> row_areas, column_areas;
  std::size_t number_of_faces = 0;
};

inline Contingency_table make_contingency_table(const Dense_labels& s1, const Dense_labels& s2,
                                                const std::vector<double>& face_areas)
{
  const std::size_t n = s1.label.size();
  std::vector<std::pair<std::uint64_t, std::size_t>> keys; // (cell key, face)
  keys.reserve(n);
  for(std::size_t f = 0; f < n; ++f)
    keys.emplace_back(std::uint64_t(s1.label[f]) * s2.number_of_segments + s2.label[f], f);
  std::sort(keys.begin(), keys.end());

  Contingency_table t;
  t.number_of_faces = n;
  for(std::size_t i = 0; i < keys.size();)
  {
    Contingency_cell c;
    c.row = static_cast<std::uint32_t>(keys[i].first / s2.number_of_segments);
    c.column = static_cast<std::uint32_t>(keys[i].first % s2.number_of_segments);
    c.count = 0;
    c.area = 0;
    const std::uint64_t key = keys[i].first;
    for(; i < keys.size() && keys[i].first == key; ++i)
    {
      ++c.count;
      c.area += face_areas.empty() ? 0. : face_areas[keys[i].second];
    }
    t.cells.push_back(c);
  }
  t.row_counts.assign(s1.number_of_segments, 0);
  t.column_counts.assign(s2.number_of_segments, 0);
  t.row_areas.assign(s1.number_of_segments, 0.);
  t.column_areas.assign(s2.number_of_segments, 0.);
  for(const Contingency_cell& c : t.cells)
  {
    t.row_counts[c.row] += c.count;
    t.column_counts[c.column] += c.count;
    t.row_areas[c.row] += c.area;
    t.column_areas[c.column] += c.area;
  }
  return t;
}

// Directional Hamming distances (Rm, Rf) of S1 against the reference S2:
// Rm sums, over the segments of S2, the area not covered by their best match in S1.
inline std::pair<double, double> hamming_rates(const Contingency_table& t, double total_area)
{
  std::vector<double> best_in_column(t.column_areas.size(), 0.), best_in_row(t.row_areas.size(), 0.);
  for(const Contingency_cell& c : t.cells)
  {
    best_in_column[c.column] = (std::max)(best_in_column[c.column], c.area);
    best_in_row[c.row] = (std::max)(best_in_row[c.row], c.area);
  }
  double rm = 0, rf = 0;
  for(std::size_t j = 0; j < best_in_column.size(); ++j)
    rm += t.column_areas[j] - best_in_column[j];
  for(std::size_t i = 0; i < best_in_row.size(); ++i)
    rf += t.row_areas[i] - best_in_row[i];
  return std::make_pair(rm / total_area, rf / total_area);
}

inline std::uint64_t pairs_of(std::uint64_t k) { return k < 2 ? 0 : k * (k - 1) / 2; }

// Number of unordered face pairs grouped together by exactly one of S1 and S2.
inline std::uint64_t rand_disagreements(const Contingency_table& t)
{
  std::uint64_t same1 = 0, same2 = 0, same_both = 0;
  for(std::uint64_t r : t.row_counts)
    same1 += pairs_of(r);
  for(std::uint64_t c : t.column_counts)
    same2 += pairs_of(c);
  for(const Contingency_cell& c : t.cells)
    same_both += pairs_of(c.count);
  return same1 + same2 - 2 * same_both;
}

struct Consistency_sums
{
  double gce, lce; // already divided by the number of faces
};

// E(S1,S2,f) = |R1(f) \ R2(f)| / |R1(f)| is the same for all faces of a cell,
// so the sums over faces become sums over cells weighted by their face count.
// `by_area` measures the sets by area, otherwise by face count; the sum is
// over faces (divided by n) in both cases, as in the benchmark.
inline Consistency_sums consistency_sums(const Contingency_table& t, bool by_area)
{
  double e12_sum = 0, e21_sum = 0, local = 0;
  for(const Contingency_cell& c : t.cells)
  {
    double e12, e21;
    if(by_area)
    {
      // A zero-area segment has nothing outside the other segment: error 0, not 0/0.
      const double r = t.row_areas[c.row], k = t.column_areas[c.column];
      e12 = r > 0 ? (std::max)(0., r - c.area) / r : 0.;
      e21 = k > 0 ? (std::max)(0., k - c.area) / k : 0.;
    }
    else
    {
      e12 = double(t.row_counts[c.row] - c.count) / double(t.row_counts[c.row]);
      e21 = double(t.column_counts[c.column] - c.count) / double(t.column_counts[c.column]);
    }
    const double w = double(c.count);
    e12_sum += w * e12;
    e21_sum += w * e21;
    local += w * (std::min)(e12, e21);
  }
  const double n = double(t.number_of_faces);
  return Consistency_sums{(std::min)(e12_sum, e21_sum) / n, local / n};
}

} // namespace internal
} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_INTERNAL_EVALUATION_CONTINGENCY_H
