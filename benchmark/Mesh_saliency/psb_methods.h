// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_BENCHMARK_PSB_METHODS_H
#define CGAL_MESH_SALIENCY_BENCHMARK_PSB_METHODS_H

// The segmentation methods the driver knows, one table entry each. Adding a
// method is one entry in `segmentation_methods()`; `run` then also accepts
// "<name>-k" (the target count from nseg_by_model.txt) when it takes a target.

#include "psb_timing.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/mesh_segmentation.h>

#include <boost/property_map/property_map.hpp>

#include "psb_saliency_method.h"

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace psb {

typedef CGAL::Epick Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;

// Segments `mesh`: fills `segment_ids` (one id per face, in face index order,
// i.e. the OFF file's order) and returns the number of segments.
// `target_segments` is 0 when the method should choose by itself. Phases are
// recorded into `timings` (the driver adds "total").
typedef std::function<std::size_t(const Mesh& mesh, std::vector<std::size_t>& segment_ids,
                                  std::size_t target_segments, Phase_timings& timings)>
  Segment_function;

struct Segmentation_method
{
  std::string name;
  std::string description;
  bool takes_target; // whether `target_segments` means something to it
  Segment_function segment; // empty: listed but not available in this build
};

inline std::size_t segment_with_sdf(const Mesh& mesh, std::vector<std::size_t>& segment_ids,
                                    std::size_t target_segments, Phase_timings& timings)
{
  std::vector<double> sdf(num_faces(mesh));
  segment_ids.assign(num_faces(mesh), 0);
  const auto face_index = get(CGAL::face_index, mesh);
  const auto sdf_map = boost::make_iterator_property_map(sdf.begin(), face_index);
  const auto ids_map = boost::make_iterator_property_map(segment_ids.begin(), face_index);
  // The two calls segmentation_via_sdf_values makes, with its defaults, timed apart.
  timings.measure("sdf_values", [&] { CGAL::sdf_values(mesh, sdf_map); });
  return timings.measure("graph_cut", [&] {
    return target_segments == 0 ? CGAL::segmentation_from_sdf_values(mesh, sdf_map, ids_map)
                                : CGAL::segmentation_from_sdf_values(mesh, sdf_map, ids_map, target_segments);
  });
}

inline std::size_t segment_none(const Mesh& mesh, std::vector<std::size_t>& segment_ids, std::size_t,
                                Phase_timings& timings)
{
  timings.measure("none", [&] { segment_ids.assign(num_faces(mesh), 0); });
  return 1;
}

inline const std::vector<Segmentation_method>& segmentation_methods()
{
  static const std::vector<Segmentation_method> table = {
    {"saliency", "saliency-optimised segmentation (this package), its defaults", true,
     segment_with_saliency<Mesh>},
    {"sdf", "CGAL::segmentation_via_sdf_values, its defaults (5 clusters, lambda 0.26)", true,
     segment_with_sdf},
    {"none", "every face in one segment", false, segment_none},
  };
  return table;
}

inline const Segmentation_method* find_method(const std::string& name)
{
  for(const Segmentation_method& m : segmentation_methods())
    if(m.name == name)
      return &m;
  return nullptr;
}

} // namespace psb

#endif // CGAL_MESH_SALIENCY_BENCHMARK_PSB_METHODS_H
