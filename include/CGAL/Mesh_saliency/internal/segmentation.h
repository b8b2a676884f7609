// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_INTERNAL_SEGMENTATION_H
#define CGAL_MESH_SALIENCY_INTERNAL_SEGMENTATION_H

#include <CGAL/license/Mesh_saliency.h>

// The segmentation's settings and entry points; their definitions are in segmentation_impl.h,
// its steps in segmentation_steps.h.

#include <CGAL/Mesh_saliency/internal/compiled_core.h>
#include <CGAL/Mesh_saliency/internal/mesh_arrays.h>
#include <CGAL/Mesh_saliency/internal/segment_hierarchy.h>
#include <CGAL/Mesh_saliency/internal/smoothing.h>
#include <CGAL/Mesh_saliency/internal/vertex_saliency.h>
#include <CGAL/Mesh_saliency/parameters.h>

#include <chrono>
#include <cmath>
#include <cstddef>
#include <ctime>
#include <time.h> // clock_gettime (POSIX)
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
  unsigned maximum_band_depth = 64;      // deeper fuzzy regions are cut coarse to fine (Part_cutter)
  std::size_t maximum_iteration_depth = 64;
  bool parallel = false;                 // the features, the noise step's passes and the sub-parts on TBB's threads (the same ids)
  Segmentation_variant variant = Segmentation_variant::MINIMA_RULE;
  double concavity_threshold = 3.0; // MINIMA_RULE: a crease edge is this many times more concave than the mesh's mean
  double crease_fraction = 0.4;      // MINIMA_RULE: boundaries with less of their length on creases merge
  double short_boundary_score = 2.0;  // MINIMA_RULE: below the automatic level, a short boundary counts as this times crease_fraction
  double settled_crease_ratio = 0.75; // MINIMA_RULE: boundaries below this times crease_fraction merge before the hierarchy's leaves
  double remainder_crease_ratio = 0.0; // MINIMA_RULE: a main-loop part is kept only with this times crease_fraction of creases against the remainder, or a short boundary; 0: any part (see Remainder_boundary_test)
  double protrusion_ratio = 7.0;     // MINIMA_RULE: ... unless the smaller side is this many times the disk its boundary spans
  double sub_part_fraction = 1.0 / 3.0; // MINIMA_RULE: sub-parts are cut from a segment up to this fraction of it; 0: none
  double sub_part_growth_size = 0.5;    // MINIMA_RULE: a sub-part takes every face it reaches up to this times PR_min
  double sub_part_inner_depth = 0.25;   // MINIMA_RULE: the cut may move a sub-part's boundary inwards by this fraction of its depth
  Noise_settings noise;               // noisy meshes (scans) are segmented on a smoothed copy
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
    if(!(short_boundary_score >= 0) || !std::isfinite(short_boundary_score))
      fail("short_boundary_score must be finite and non-negative");
    if(!(settled_crease_ratio >= 0 && settled_crease_ratio <= 1))
      fail("settled_crease_ratio must lie in [0, 1]");
    if(!(remainder_crease_ratio >= 0) || !std::isfinite(remainder_crease_ratio))
      fail("remainder_crease_ratio must be finite and non-negative");
    if(!(protrusion_ratio >= 0)) // +infinity: no boundary is kept for its protrusion
      fail("protrusion_ratio must be non-negative");
    if(!(sub_part_fraction >= 0 && sub_part_fraction < 1))
      fail("sub_part_fraction must lie in [0, 1)");
    if(!(sub_part_growth_size >= 0) || !std::isfinite(sub_part_growth_size))
      fail("sub_part_growth_size must be finite and non-negative");
    if(!(sub_part_inner_depth > 0 && sub_part_inner_depth <= 1))
      fail("sub_part_inner_depth must lie in (0, 1]");
    noise.check(function_name);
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

// The saliency-optimised segmentation (paper §5): salient features, fast opposite feature
// selection, saliency-optimised region growing and minimum-cut boundary smoothing,
// iterated on the unsegmented remainder, then the merge hierarchy of the segments
// (segmentation_impl.h says how). Writes `hierarchy`; adds each phase's time to `*timings`.
CGAL_MESH_SALIENCY_CORE_INLINE
void build_segment_hierarchy(const Mesh_arrays& mesh, const std::vector<double>& saliency,
                             const Segmentation_settings& settings, Segment_hierarchy_data& hierarchy,
                             Segmentation_timings* timings = nullptr);

// The segmentation: the hierarchy's level with the target number of segments, or its
// automatic level. Writes segment_of[f] in [0, n) for every face and returns n.
CGAL_MESH_SALIENCY_CORE_INLINE
std::size_t segment_mesh(const Mesh_arrays& mesh, const std::vector<double>& saliency,
                         const Segmentation_settings& settings, std::vector<Index>& segment_of,
                         Segmentation_timings* timings = nullptr);

} // namespace internal
} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_INTERNAL_SEGMENTATION_H
