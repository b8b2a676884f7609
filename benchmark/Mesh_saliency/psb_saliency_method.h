// Copyright (c) 2026 The Mesh_saliency authors.
// This file is part of the Mesh_saliency package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_BENCHMARK_PSB_SALIENCY_METHOD_H
#define CGAL_MESH_SALIENCY_BENCHMARK_PSB_SALIENCY_METHOD_H

#include "psb_timing.h"

#include <CGAL/saliency_segmentation.h>

#include <vector>

namespace psb {

// The package's segmentation with its defaults, its phases timed apart: "saliency" (the
// mesh copy and the vertex saliency), then the four segmentation phases.
template <class Mesh>
std::size_t segment_with_saliency(const Mesh& mesh, std::vector<std::size_t>& segment_ids,
                                  std::size_t target_segments, Phase_timings& timings)
{
  namespace ms = CGAL::Mesh_saliency;
  namespace msi = CGAL::Mesh_saliency::internal;
  const char* name = "psb_benchmark saliency";
  const auto np = ms::parameters::number_of_segments(target_segments);
  const msi::Segmentation_settings settings = msi::segmentation_settings(np, name);
  msi::Mesh_arrays arrays;
  std::vector<double> saliency;
  timings.measure("saliency", [&] {
    arrays = msi::make_mesh_arrays(mesh, np, name);
    msi::Vertex_factors factors;
    saliency = msi::compute_vertex_saliency(arrays, settings.saliency, factors);
  });
  msi::Segmentation_timings phases;
  std::vector<msi::Index> segment_of;
  const std::size_t count = msi::segment_mesh(arrays, saliency, settings, segment_of, &phases);
  timings.add("features", phases.features.wall, phases.features.cpu);
  timings.add("region_growing", phases.region_growing.wall, phases.region_growing.cpu);
  timings.add("boundary_smoothing", phases.boundary_smoothing.wall, phases.boundary_smoothing.cpu);
  timings.add("finishing", phases.finishing.wall, phases.finishing.cpu);
  // Mesh_arrays index faces by the face index map, which for a Surface_mesh read from an
  // OFF file is the file's face order, the order of .seg files.
  segment_ids.assign(segment_of.begin(), segment_of.end());
  return count;
}

} // namespace psb

#endif // CGAL_MESH_SALIENCY_BENCHMARK_PSB_SALIENCY_METHOD_H
