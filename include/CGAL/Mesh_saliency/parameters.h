// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_PARAMETERS_H
#define CGAL_MESH_SALIENCY_PARAMETERS_H

#include <CGAL/license/Mesh_saliency.h>

#include <CGAL/Named_function_parameters.h>

namespace CGAL {
namespace Mesh_saliency {

/*!
  \ingroup PkgMeshSaliencyRef

  The variants of the segmentation pipeline (named parameter `segmentation_variant`).
*/
enum class Segmentation_variant
{
  /// The paper's pipeline as printed (with the slips of its algorithms corrected): grow, cut, repeat;
  /// the remainder is the last segment.
  PAPER,
  /// The paper's pipeline, then, following the minima rule, adjacent segments whose shared
  /// boundary does not run along concave creases (`concavity_threshold`, `crease_fraction`) are
  /// merged, weakest first; with a target count, twice as many parts are grown and the weakest
  /// boundaries merged down to the target.
  MINIMA_RULE
};

/// \cond SKIP_IN_MANUAL
// 1 in CGAL's own tree, where the package's named parameters are registered in
// CGAL/STL_Extension/internal/parameters_interface.h like CGAL's own (.ci/upstream_tree.sh
// registers them and sets this to 1): the tags are then CGAL's, and the parameters chain with
// '.', `CGAL::parameters::number_of_rings(4).protrusion_weight(0.6)`. 0 outside CGAL's tree:
// the package declares its own tags.
#ifndef CGAL_MESH_SALIENCY_REGISTERED_NAMED_PARAMETERS
#define CGAL_MESH_SALIENCY_REGISTERED_NAMED_PARAMETERS 0
#endif

namespace internal_np {
#if CGAL_MESH_SALIENCY_REGISTERED_NAMED_PARAMETERS
#define CGAL_MESH_SALIENCY_TAG(NAME) using CGAL::internal_np::NAME##_t; using CGAL::internal_np::NAME;
#else
#define CGAL_MESH_SALIENCY_TAG(NAME) enum NAME##_t { NAME };
#endif
CGAL_MESH_SALIENCY_TAG(number_of_rings)
CGAL_MESH_SALIENCY_TAG(protrusion_weight)
CGAL_MESH_SALIENCY_TAG(boundary_weight)
CGAL_MESH_SALIENCY_TAG(part_size_weight)
CGAL_MESH_SALIENCY_TAG(convex_protrusion_only)
CGAL_MESH_SALIENCY_TAG(vertex_protrusion_map)
CGAL_MESH_SALIENCY_TAG(vertex_boundary_strength_map)
CGAL_MESH_SALIENCY_TAG(vertex_relative_size_map)
CGAL_MESH_SALIENCY_TAG(saliency_threshold)
CGAL_MESH_SALIENCY_TAG(minimum_part_size)
CGAL_MESH_SALIENCY_TAG(maximum_number_of_segments)
CGAL_MESH_SALIENCY_TAG(number_of_segments)
CGAL_MESH_SALIENCY_TAG(effective_area_weight)
CGAL_MESH_SALIENCY_TAG(fuzzy_region_depth)
CGAL_MESH_SALIENCY_TAG(maximum_iteration_depth)
CGAL_MESH_SALIENCY_TAG(segmentation_variant)
CGAL_MESH_SALIENCY_TAG(concavity_threshold)
CGAL_MESH_SALIENCY_TAG(crease_fraction)
#undef CGAL_MESH_SALIENCY_TAG
} // namespace internal_np
/// \endcond

/*!
  \ingroup PkgMeshSaliencyRef

  Named parameters of this package. CGAL's own named parameters
  (`CGAL::parameters::vertex_point_map()`, `geom_traits()`, ...) are accepted
  as well. Outside CGAL's tree, CGAL's `.`-chaining syntax only knows CGAL's tags, so each
  function here takes the parameters to extend as an optional second argument:

  \code
  namespace msp = CGAL::Mesh_saliency::parameters;
  auto np = msp::number_of_rings(4, msp::protrusion_weight(0.6))
              .vertex_point_map(get(CGAL::vertex_point, mesh));
  \endcode

  In CGAL's tree, where the package's tags are registered with CGAL's own, the same functions
  work, and the parameters also chain with `.`:
  `CGAL::parameters::number_of_rings(4).protrusion_weight(0.6)`.
*/
namespace parameters {

/// \cond SKIP_IN_MANUAL
#define CGAL_MESH_SALIENCY_NAMED_PARAMETER(NAME)                                     \
  template <typename T, typename Base = CGAL::parameters::Default_named_parameters> \
  CGAL::Named_function_parameters<T, internal_np::NAME##_t, Base>                  \
  NAME(const T& value, const Base& base = Base())                                  \
  {                                                                                \
    return CGAL::Named_function_parameters<T, internal_np::NAME##_t, Base>(value, base); \
  }
/// \endcond

/// Number of rings \f$k\f$ of the neighbourhood \f$R_k(v)\f$ (an integer, at least 1).
CGAL_MESH_SALIENCY_NAMED_PARAMETER(number_of_rings)
/// Weight \f$\alpha\f$ of the protrusion degree (non-negative).
CGAL_MESH_SALIENCY_NAMED_PARAMETER(protrusion_weight)
/// Weight of the boundary strength (non-negative; \f$\beta\f$ in Eq. 20 of the paper, \f$\gamma\f$ in Eq. 15).
CGAL_MESH_SALIENCY_NAMED_PARAMETER(boundary_weight)
/// Weight of the relative part size (non-negative; \f$\gamma\f$ in Eq. 20 of the paper, \f$\beta\f$ in Eq. 15).
CGAL_MESH_SALIENCY_NAMED_PARAMETER(part_size_weight)
/// `true`: a vertex whose neighbourhood is concave (a pit) gets protrusion 0.
CGAL_MESH_SALIENCY_NAMED_PARAMETER(convex_protrusion_only)
/// Optional output: normalised protrusion degree per vertex.
CGAL_MESH_SALIENCY_NAMED_PARAMETER(vertex_protrusion_map)
/// Optional output: normalised boundary strength per vertex.
CGAL_MESH_SALIENCY_NAMED_PARAMETER(vertex_boundary_strength_map)
/// Optional output: normalised relative size per vertex.
CGAL_MESH_SALIENCY_NAMED_PARAMETER(vertex_relative_size_map)
/// Saliency threshold \f$S_T\f$ of a feature point, in [0, 1).
CGAL_MESH_SALIENCY_NAMED_PARAMETER(saliency_threshold)
/// Minimum relative part size \f$PR_{min}\f$, in [0, 1).
CGAL_MESH_SALIENCY_NAMED_PARAMETER(minimum_part_size)
/// Maximum number of segments (at least 1).
CGAL_MESH_SALIENCY_NAMED_PARAMETER(maximum_number_of_segments)
/// Target number of segments (at least 1); 0 lets the method decide.
CGAL_MESH_SALIENCY_NAMED_PARAMETER(number_of_segments)
/// Weight \f$\delta\f$ of the surface area in the effective area (Eq. 23), in [0, 1].
CGAL_MESH_SALIENCY_NAMED_PARAMETER(effective_area_weight)
/// Number of face rings on each side of a part boundary in the fuzzy region.
CGAL_MESH_SALIENCY_NAMED_PARAMETER(fuzzy_region_depth)
/// Maximum number of grow-and-cut iterations.
CGAL_MESH_SALIENCY_NAMED_PARAMETER(maximum_iteration_depth)

/// The variant of the segmentation pipeline, a `CGAL::Mesh_saliency::Segmentation_variant`.
CGAL_MESH_SALIENCY_NAMED_PARAMETER(segmentation_variant)
/// `Segmentation_variant::MINIMA_RULE`: an edge of a crease is more than this many times as concave as the mesh's mean.
CGAL_MESH_SALIENCY_NAMED_PARAMETER(concavity_threshold)
/// `Segmentation_variant::MINIMA_RULE`: the fraction of a boundary on creases below which two segments merge, in [0, 1].
CGAL_MESH_SALIENCY_NAMED_PARAMETER(crease_fraction)

#undef CGAL_MESH_SALIENCY_NAMED_PARAMETER

} // namespace parameters
} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_PARAMETERS_H
