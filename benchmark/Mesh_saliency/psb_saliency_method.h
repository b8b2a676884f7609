// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_BENCHMARK_PSB_SALIENCY_METHOD_H
#define CGAL_MESH_SALIENCY_BENCHMARK_PSB_SALIENCY_METHOD_H

#include "psb_timing.h"

#include <CGAL/saliency_segmentation.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace psb {

// Settings of the saliency method that differ from the package's defaults, from the
// driver's `--set name=value,...` option (for measuring parameters; see benchmark/README.md).
inline std::map<std::string, double>& saliency_overrides()
{
  static std::map<std::string, double> overrides;
  return overrides;
}

inline void apply_saliency_overrides(CGAL::Mesh_saliency::internal::Segmentation_settings& s)
{
  using CGAL::Mesh_saliency::Segmentation_variant;
  for(const auto& [name, value] : saliency_overrides())
  {
    if(name == "saliency_threshold") s.saliency_threshold = value;
    else if(name == "minimum_part_size") s.minimum_part_size = value;
    else if(name == "maximum_number_of_segments") s.maximum_number_of_segments = std::size_t(value);
    else if(name == "effective_area_weight") s.effective_area_weight = value;
    else if(name == "fuzzy_region_depth") s.fuzzy_region_depth = unsigned(value);
    else if(name == "fuzzy_region_width") s.fuzzy_region_width = value;
    else if(name == "sliver_fraction") s.sliver_fraction = value;
    else if(name == "maximum_band_depth") s.maximum_band_depth = unsigned(value);
    else if(name == "maximum_iteration_depth") s.maximum_iteration_depth = std::size_t(value);
    else if(name == "concavity_threshold") s.concavity_threshold = value;
    else if(name == "crease_fraction") s.crease_fraction = value;
    else if(name == "short_boundary_score") s.short_boundary_score = value;
    else if(name == "settled_crease_ratio") s.settled_crease_ratio = value;
    else if(name == "protrusion_ratio") s.protrusion_ratio = value;
    else if(name == "remainder_crease_ratio") s.remainder_crease_ratio = value;
    else if(name == "noise_remainder_crease_ratio") s.noise.remainder_crease_ratio = value;
    else if(name == "noise_detection") s.noise.detection = value;
    else if(name == "noise_curvature_correlation") s.noise.curvature_correlation = value;
    else if(name == "noise_correlation") s.noise.noise_correlation = value;
    else if(name == "noise_scale_dependent") s.noise.scale_dependent = value != 0;
    else if(name == "noise_sampling_ratio") s.noise.sampling_ratio = value;
    else if(name == "noise_roughness") s.noise.roughness = value;
    else if(name == "noise_smoothing_factor") s.noise.smoothing_factor = value;
    else if(name == "noise_smoothing_iterations") s.noise.maximum_iterations = unsigned(value);
    else if(name == "noise_crease_magnitude") s.noise.crease_magnitude = value;
    else if(name == "noise_shortness_relief") s.noise.shortness_relief = value;
    else if(name == "noise_relief_carried_ratio") s.noise.relief_carried_ratio = value;
    else if(name == "sub_part_fraction") s.sub_part_fraction = value;
    else if(name == "sub_part_growth_size") s.sub_part_growth_size = value;
    else if(name == "sub_part_inner_depth") s.sub_part_inner_depth = value;
    else if(name == "paper_variant") s.variant = value != 0 ? Segmentation_variant::PAPER : Segmentation_variant::MINIMA_RULE;
    else if(name == "number_of_rings") s.saliency.number_of_rings = int(value);
    else if(name == "protrusion_weight") s.saliency.protrusion_weight = value;
    else if(name == "boundary_weight") s.saliency.boundary_weight = value;
    else if(name == "part_size_weight") s.saliency.part_size_weight = value;
    else if(name == "convex_protrusion_only") s.saliency.convex_protrusion_only = value != 0;
    else if(name == "parallel") s.parallel = value != 0; // the segmentation's parallel steps (the saliency stays sequential)
    else throw std::invalid_argument("unknown saliency setting '" + name + "'");
  }
  s.check("psb_benchmark --set");
}

// Parses "name=value,name=value" into saliency_overrides().
inline void parse_saliency_overrides(const std::string& text)
{
  std::size_t start = 0;
  while(start < text.size())
  {
    const std::size_t end = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, end - start);
    const std::size_t eq = item.find('=');
    if(eq == std::string::npos)
      throw std::invalid_argument("--set needs name=value items, not '" + item + "'");
    saliency_overrides()[item.substr(0, eq)] = std::stod(item.substr(eq + 1));
    start = end + 1;
  }
  CGAL::Mesh_saliency::internal::Segmentation_settings check;
  apply_saliency_overrides(check); // reject unknown names and invalid values before any work
}

// The settings of the saliency method: the package's defaults with `target_segments`
// (0 = automatic) and the `--set` overrides.
inline CGAL::Mesh_saliency::internal::Segmentation_settings saliency_method_settings(std::size_t target_segments)
{
  namespace msi = CGAL::Mesh_saliency::internal;
  msi::Segmentation_settings settings = msi::segmentation_settings(
      CGAL::Mesh_saliency::parameters::number_of_segments(target_segments), "psb_benchmark saliency");
  apply_saliency_overrides(settings);
  return settings;
}

// The segmentation phases of the saliency method, on the mesh copy and its vertex saliency:
// adds "features", "region_growing", "boundary_smoothing" and "finishing" to `timings`
// (segment_mesh's set-up outside these four is not timed) and writes the ids by face index.
inline std::size_t segment_saliency_values(const CGAL::Mesh_saliency::internal::Mesh_arrays& arrays,
                                           const std::vector<double>& saliency,
                                           const CGAL::Mesh_saliency::internal::Segmentation_settings& settings,
                                           std::vector<std::size_t>& segment_ids, Phase_timings& timings)
{
  namespace msi = CGAL::Mesh_saliency::internal;
  msi::Segmentation_timings phases;
  std::vector<msi::Index> segment_of;
  const std::size_t count = msi::segment_mesh(arrays, saliency, settings, segment_of, &phases);
  timings.add("features", phases.features.wall, phases.features.cpu);
  timings.add("region_growing", phases.region_growing.wall, phases.region_growing.cpu);
  timings.add("boundary_smoothing", phases.boundary_smoothing.wall, phases.boundary_smoothing.cpu);
  timings.add("finishing", phases.finishing.wall, phases.finishing.cpu);
  segment_ids.assign(segment_of.begin(), segment_of.end());
  return count;
}

// The package's segmentation with its defaults, its phases timed apart: "saliency" (the
// mesh copy and the vertex saliency), then the four segmentation phases.
template <class Mesh>
std::size_t segment_with_saliency(const Mesh& mesh, std::vector<std::size_t>& segment_ids,
                                  std::size_t target_segments, Phase_timings& timings)
{
  namespace msi = CGAL::Mesh_saliency::internal;
  const msi::Segmentation_settings settings = saliency_method_settings(target_segments);
  msi::Mesh_arrays arrays;
  std::vector<double> saliency;
  timings.measure("saliency", [&] {
    arrays = msi::make_mesh_arrays(mesh, CGAL::parameters::default_values(), "psb_benchmark saliency");
  });
  timings.measure("saliency", [&] {
    msi::Vertex_factors factors;
    saliency = msi::compute_vertex_saliency(arrays, settings.saliency, factors);
  });
  // Mesh_arrays index faces by the face index map, which for a Surface_mesh read from an
  // OFF file is the file's face order, the order of .seg files.
  return segment_saliency_values(arrays, saliency, settings, segment_ids, timings);
}

} // namespace psb

#endif // CGAL_MESH_SALIENCY_BENCHMARK_PSB_SALIENCY_METHOD_H
