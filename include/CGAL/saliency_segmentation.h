// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_SALIENCY_SEGMENTATION_H
#define CGAL_SALIENCY_SEGMENTATION_H

#include <CGAL/license/Mesh_saliency.h>

#include <CGAL/mesh_saliency.h>
#include <CGAL/Mesh_saliency/internal/mesh_arrays.h>
#include <CGAL/Mesh_saliency/internal/segmentation.h>
#include <CGAL/Mesh_saliency/parameters.h>
#include <CGAL/Mesh_saliency/Segmentation_hierarchy.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>

#include <cmath>
#include <vector>

namespace CGAL {
namespace Mesh_saliency {

/// \cond SKIP_IN_MANUAL
namespace internal {

// The settings of a public function's named parameters; `parallel` from its ConcurrencyTag.
template <class ConcurrencyTag = CGAL::Sequential_tag, class NamedParameters>
Segmentation_settings segmentation_settings(const NamedParameters& np, const char* function_name)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  Segmentation_settings s;
  s.parallel = runs_in_parallel<ConcurrencyTag>();
  s.saliency = saliency_settings(np, function_name);
  s.saliency_threshold = choose_parameter(get_parameter(np, internal_np::saliency_threshold), s.saliency_threshold);
  s.minimum_part_size = choose_parameter(get_parameter(np, internal_np::minimum_part_size), s.minimum_part_size);
  const long long maximum_segments = choose_parameter(get_parameter(np, internal_np::maximum_number_of_segments),
                                                      (long long)(s.maximum_number_of_segments));
  const long long target = choose_parameter(get_parameter(np, internal_np::number_of_segments), 0ll);
  const long long depth = choose_parameter(get_parameter(np, internal_np::fuzzy_region_depth),
                                           (long long)(s.fuzzy_region_depth));
  const long long iterations = choose_parameter(get_parameter(np, internal_np::maximum_iteration_depth),
                                                (long long)(s.maximum_iteration_depth));
  auto fail = [&](const char* what) { throw std::invalid_argument(std::string(function_name) + ": " + what); };
  if(maximum_segments < 1) fail("maximum_number_of_segments must be at least 1");
  if(target < 0) fail("number_of_segments must be 0 (automatic) or positive");
  if(depth < 0 || depth > 1024) fail("fuzzy_region_depth must be 0 (automatic) or lie in [1, 1024]");
  if(iterations < 1) fail("maximum_iteration_depth must be at least 1");
  s.maximum_number_of_segments = std::size_t(maximum_segments);
  s.number_of_segments = std::size_t(target);
  s.fuzzy_region_depth = unsigned(depth);
  s.maximum_iteration_depth = std::size_t(iterations);
  s.effective_area_weight =
      choose_parameter(get_parameter(np, internal_np::effective_area_weight), s.effective_area_weight);
  s.variant = choose_parameter(get_parameter(np, internal_np::segmentation_variant), s.variant);
  s.concavity_threshold =
      choose_parameter(get_parameter(np, internal_np::concavity_threshold), s.concavity_threshold);
  s.crease_fraction = choose_parameter(get_parameter(np, internal_np::crease_fraction), s.crease_fraction);
  s.check(function_name);
  return s;
}

// The saliency values by vertex index, checked finite.
template <class TriangleMesh, class VertexSaliencyMap, class NamedParameters>
std::vector<double> saliency_by_index(const TriangleMesh& tm, const internal::Mesh_arrays& mesh,
                                      VertexSaliencyMap saliency, const NamedParameters& np, const char* name)
{
  std::vector<double> values(mesh.number_of_vertices);
  const auto vim = get_initialized_vertex_index_map(tm, np);
  for(auto v : vertices(tm))
  {
    const double s = get(saliency, v);
    if(!std::isfinite(s))
      throw std::invalid_argument(std::string(name) + ": a saliency value is not a finite number");
    values[get(vim, v)] = s;
  }
  return values;
}

template <class TriangleMesh, class FaceSegmentMap, class NamedParameters>
std::size_t segment_with_saliency(const TriangleMesh& tm, const internal::Mesh_arrays& mesh,
                                  const std::vector<double>& saliency, FaceSegmentMap segment_ids,
                                  const Segmentation_settings& settings, const NamedParameters& np,
                                  Segmentation_timings* timings)
{
  std::vector<Index> segment_of;
  const std::size_t count = segment_mesh(mesh, saliency, settings, segment_of, timings);
  const auto fim = get_initialized_face_index_map(tm, np);
  for(auto f : faces(tm))
    put(segment_ids, f, std::size_t(segment_of[get(fim, f)]));
  return count;
}

} // namespace internal
/// \endcond

/*!
  \ingroup PkgMeshSaliencyRef

  segments a triangle mesh into parts from given vertex saliency values (paper §5), as
  `CGAL::segmentation_from_sdf_values()` does from SDF values:

  1. salient features: vertices whose saliency exceeds \f$S_T\f$ and is the maximum over their 3-ring;
  2. fast opposite feature selection: of the features in the unsegmented remainder, the pair
     \f$(a, b)\f$ maximising \f$|ab| + |bO| + |Oa|\f$, \f$O\f$ the remainder's area centroid (Eq. 21);
     the more salient of the two is the seed;
  3. saliency-optimised region growing from the seed (Alg. 2): breadth-first over face adjacency, a
     face joins the part if that raises the part saliency \f$PS\f$ (see `Part_saliency`), or while the
     part is smaller than \f$PR_{min}\f$; growth stops when a pass adds nothing;
  4. boundary smoothing: a minimum cut (Boykov-Kolmogorov max-flow) of the fuzzy region within
     `fuzzy_region_depth` face rings of the part's boundary, with capacities low on concave and on short
     edges (Katz and Tal 2003).

  The four stages repeat on the remainder until the segment budget or the iteration depth is used
  up or no feature is left; a part that would leave less than \f$PR_{min}\f$ of the surface is the
  body and is refused. Each connected component of what remains is then a segment. With the
  default variant `Segmentation_variant::MINIMA_RULE`, sub-parts are then cut from every segment:
  from each feature inside it, a region grows within the segment (everything it reaches up to
  \f$PR_{min}/2\f$, then by part saliency) and is cut, and becomes a segment if it is at most a
  third of the segment (this finds the protrusions smaller than \f$PR_{min}\f$ that a part's
  growth ran past, such as a table's legs). Then adjacent segments whose shared boundary does not
  run along concave creases (less than `crease_fraction` of its length on crease edges) are then
  merged, lowest crease fraction first (the minima rule: parts meet at concave creases), unless the
  boundary is short for the smaller segment (its area at least 7 times \f$\ell^2/4\pi\f$, \f$\ell\f$
  the boundary's length: a protruding limb). While there are still more segments than the budget
  or the target, any boundary is merged, the least strength times the square root of the
  smaller segment's relative area first; a boundary's strength is its crease fraction, or for a
  short boundary at least twice `crease_fraction` (in proportion to its protrusion), so that a
  limb set apart by a short boundary outlasts small creased pieces. These merges, continued down
  to one segment, are the merge hierarchy (`segmentation_hierarchy_from_saliency_values()`):
  without a target the result is its level where no weak boundary is left, with a target count
  its level with that many segments. Boundaries with less than three quarters of
  `crease_fraction` on creases (and not short) merge before the hierarchy's leaves: they are no
  part boundary at any level, so a level finer than the automatic one never brings them back.
  With a target, as many parts are grown as without one (at least twice the target), and if the
  pipeline finds fewer segments than the target, small pieces are cut from the largest
  segments at their most salient vertices until there are as many. Segments smaller than 0.5%
  of the mesh area (slivers of the cuts) are merged first, and the smallest ones last while there
  are more than the budget, each into the neighbour with
  which it shares the longest boundary.

  The defaults were chosen by measurement on the Princeton benchmark's development split (first on
  95 models, then re-checked out of fold on 190: each rule and value chosen on four folds and judged
  on the fifth), see `benchmark/README.md`; they are not tuned to any model or category.

  \tparam ConcurrencyTag `CGAL::Sequential_tag` (the default), `CGAL::Parallel_tag` (needs TBB) or
          `CGAL::Parallel_if_available_tag`: with a parallel tag the mesh copy, the salient
          features and the noise step's smoothing run on TBB's threads; the growth and the cuts
          run on one (each starts from what the previous cuts left). The ids are the same
          whichever is chosen.
  \tparam TriangleMesh a model of `FaceListGraph` and `VertexListGraph` whose faces are triangles
  \tparam VertexSaliencyMap a model of `ReadablePropertyMap` with
          `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key and `double` as value
  \tparam FaceSegmentMap a model of `WritablePropertyMap` with
          `boost::graph_traits<TriangleMesh>::%face_descriptor` as key and `std::size_t` as value
  \tparam NamedParameters a sequence of named parameters

  \param tm the mesh, with the same latitude as for `vertex_saliency_values()`; no segment spans two
         connected components
  \param saliency the vertex saliency, as computed by `vertex_saliency_values()` (values in [0, 1];
         any finite values are accepted)
  \param segment_ids receives the segment id of every face, in [0, n); ids number the parts in the
         order they were grown, then the pieces of the remainder in the order of their first face,
         then the sub-parts in the order they were cut.
         Every segment is edge-connected.
  \param np an optional sequence of named parameters among the ones listed below, and those of
            `vertex_saliency_values()` (used for the part saliency's weights)

  \cgalNamedParamsBegin
    \cgalParamNBegin{saliency_threshold}
      \cgalParamDescription{\f$S_T\f$: minimum saliency of a feature point}
      \cgalParamType{`double` in [0, 1)}
      \cgalParamDefault{0.1}
    \cgalParamNEnd
    \cgalParamNBegin{minimum_part_size}
      \cgalParamDescription{\f$PR_{min}\f$: relative effective area a part reaches before saliency decides its growth}
      \cgalParamType{`double` in [0, 1)}
      \cgalParamDefault{0.07}
    \cgalParamNEnd
    \cgalParamNBegin{maximum_number_of_segments}
      \cgalParamDescription{the segment budget when no target is given}
      \cgalParamType{integer, at least 1}
      \cgalParamDefault{16}
    \cgalParamNEnd
    \cgalParamNBegin{number_of_segments}
      \cgalParamDescription{a target number of segments (the benchmark's "by model" protocol): the level of
                            the merge hierarchy with this many segments, pieces cut from the largest
                            segments where the pipeline finds fewer; fewer only when every segment is a
                            single face; 0 lets the method decide}
      \cgalParamType{integer, at least 0}
      \cgalParamDefault{0}
    \cgalParamNEnd
    \cgalParamNBegin{effective_area_weight}
      \cgalParamDescription{\f$\delta\f$ of Eq. 23, the weight of the surface area in the effective area}
      \cgalParamType{`double` in [0, 1]}
      \cgalParamDefault{0.5}
    \cgalParamNEnd
    \cgalParamNBegin{fuzzy_region_depth}
      \cgalParamDescription{number of face rings on each side of a part boundary that the minimum cut may move it;
                            0 sizes it to the mesh: the rings spanning 0.2 times the square root of the surface
                            area, in mean edge lengths (13 on a mesh of 10,000 even triangles), at least 8, so that the result does
                            not depend on the sampling density. A depth beyond 64 rings is cut in passes, each on a
                            band of 64 rings on either side of the previous cut, until the boundary stays put or the
                            passes cover the depth}
      \cgalParamType{integer in [0, 1024]}
      \cgalParamDefault{0}
    \cgalParamNEnd
    \cgalParamNBegin{segmentation_variant}
      \cgalParamDescription{`Segmentation_variant::PAPER` for the paper's pipeline alone, `Segmentation_variant::MINIMA_RULE`
                            for the paper's pipeline followed by the merging of segments without a concave boundary}
      \cgalParamType{`CGAL::Mesh_saliency::Segmentation_variant`}
      \cgalParamDefault{`Segmentation_variant::MINIMA_RULE`}
    \cgalParamNEnd
    \cgalParamNBegin{concavity_threshold}
      \cgalParamDescription{with `MINIMA_RULE`: an edge is on a crease if its concavity \f$(1-\cos\theta)/2\f$ (0 on convex
                            edges) is more than this many times the length-weighted mean over all edges of the mesh}
      \cgalParamType{`double`, non-negative}
      \cgalParamDefault{3}
    \cgalParamNEnd
    \cgalParamNBegin{crease_fraction}
      \cgalParamDescription{with `MINIMA_RULE` and no target count: two adjacent segments stay apart if at least this
                            fraction of their shared boundary's length lies on crease edges, or if the boundary is
                            short for the smaller segment (see above)}
      \cgalParamType{`double` in [0, 1]}
      \cgalParamDefault{0.4}
    \cgalParamNEnd
    \cgalParamNBegin{maximum_iteration_depth}
      \cgalParamDescription{maximum number of grow-and-cut iterations}
      \cgalParamType{integer, at least 1}
      \cgalParamDefault{64}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \returns the number of segments n: 0 for a mesh without faces, otherwise at least the number of
           connected components; at most the budget unless the mesh has more components than that.
  \throws std::invalid_argument on a non-triangle face, a non-finite coordinate or saliency value,
          an invalid parameter (NaN included), or an index map as refused by `vertex_saliency_values()`;
          the message names the function and the problem, and nothing is written then.

  Complexity: \f$O(n \log n)\f$-like in practice for \f$n\f$ faces: each stage is linear in the faces it
  touches, the feature pairing quadratic in the (few) features.
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class TriangleMesh, class VertexSaliencyMap,
          class FaceSegmentMap, class NamedParameters = CGAL::parameters::Default_named_parameters>
std::size_t segmentation_from_saliency_values(const TriangleMesh& tm, VertexSaliencyMap saliency,
                                              FaceSegmentMap segment_ids,
                                              const NamedParameters& np = CGAL::parameters::default_values())
{
  const char* name = "CGAL::Mesh_saliency::segmentation_from_saliency_values";
  const internal::Segmentation_settings settings = internal::segmentation_settings<ConcurrencyTag>(np, name);
  const internal::Mesh_arrays mesh = internal::make_mesh_arrays(tm, np, name, settings.parallel);
  const std::vector<double> values = internal::saliency_by_index(tm, mesh, saliency, np, name);
  return internal::segment_with_saliency(tm, mesh, values, segment_ids, settings, np, nullptr);
}

/*!
  \ingroup PkgMeshSaliencyRef

  computes the vertex saliency (`vertex_saliency_values()`) and segments the mesh with it
  (`segmentation_from_saliency_values()`), as `CGAL::segmentation_via_sdf_values()` does with SDF values.
  Takes the named parameters of both.

  \tparam ConcurrencyTag `CGAL::Sequential_tag` (the default), `CGAL::Parallel_tag` (needs TBB) or
          `CGAL::Parallel_if_available_tag`: with a parallel tag the mesh copy, the vertex
          saliency, the salient features, the noise step's smoothing and the search for sub-parts
          (one segment per task) run on TBB's threads; the main loop's growth and cuts run on one
          (each starts from what the previous cuts left). The ids are the same whichever is chosen.
  \tparam TriangleMesh a model of `FaceListGraph` and `VertexListGraph` whose faces are triangles
  \tparam FaceSegmentMap a model of `WritablePropertyMap` with
          `boost::graph_traits<TriangleMesh>::%face_descriptor` as key and `std::size_t` as value
  \tparam NamedParameters a sequence of named parameters

  \param tm the mesh
  \param segment_ids receives the segment id of every face, in [0, n)
  \param np an optional sequence of named parameters: those of `vertex_saliency_values()` and
            those of `segmentation_from_saliency_values()`

  \returns the number of segments; see `segmentation_from_saliency_values()` for the ids written.
  \throws std::invalid_argument in the cases of `vertex_saliency_values()` and of
          `segmentation_from_saliency_values()`; nothing is written then.

  Complexity: that of `vertex_saliency_values()` plus that of `segmentation_from_saliency_values()`.
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class TriangleMesh, class FaceSegmentMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
std::size_t segmentation_via_saliency_values(const TriangleMesh& tm, FaceSegmentMap segment_ids,
                                             const NamedParameters& np = CGAL::parameters::default_values())
{
  const char* name = "CGAL::Mesh_saliency::segmentation_via_saliency_values";
  const internal::Segmentation_settings settings = internal::segmentation_settings<ConcurrencyTag>(np, name);
  const internal::Mesh_arrays mesh = internal::make_mesh_arrays(tm, np, name, settings.parallel);
  internal::Vertex_factors factors;
  const std::vector<double> saliency = internal::compute_vertex_saliency(mesh, settings.saliency, factors, settings.parallel);
  return internal::segment_with_saliency(tm, mesh, saliency, segment_ids, settings, np, nullptr);
}

/*!
  \ingroup PkgMeshSaliencyRef

  computes the merge hierarchy of the segmentation of `segmentation_from_saliency_values()`: its
  finest segments and the merges that take them down to one segment per connected component
  (see `Segmentation_hierarchy`). Any number of segments is then read from it without
  recomputing: `hierarchy.segments(tm, segment_ids, c)`. The level read with the automatic count,
  or with the target count given here, is the segmentation that
  `segmentation_from_saliency_values()` writes with the same parameters.

  \tparam ConcurrencyTag `CGAL::Sequential_tag` (the default), `CGAL::Parallel_tag` (needs TBB) or
          `CGAL::Parallel_if_available_tag`: with a parallel tag the mesh copy, the salient
          features and the noise step's smoothing run on TBB's threads; the growth and the cuts
          run on one (each starts from what the previous cuts left). The ids are the same
          whichever is chosen.
  \tparam TriangleMesh a model of `FaceListGraph` and `VertexListGraph` whose faces are triangles
  \tparam VertexSaliencyMap a model of `ReadablePropertyMap` with
          `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key and `double` as value
  \tparam NamedParameters a sequence of named parameters

  \param tm the mesh
  \param saliency the vertex saliency, as computed by `vertex_saliency_values()`
  \param np the named parameters of `segmentation_from_saliency_values()`; `number_of_segments`
            is the largest count the caller wants to read: the finest level has at least that many
            segments (when the mesh has that many faces), and with more than half of
            `maximum_number_of_segments` the main loop grows more parts than without

  \returns the hierarchy; an empty one (no segment) for a mesh without faces
  \throws std::invalid_argument in the cases of `segmentation_from_saliency_values()`
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class TriangleMesh, class VertexSaliencyMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Segmentation_hierarchy segmentation_hierarchy_from_saliency_values(
    const TriangleMesh& tm, VertexSaliencyMap saliency, const NamedParameters& np = CGAL::parameters::default_values())
{
  const char* name = "CGAL::Mesh_saliency::segmentation_hierarchy_from_saliency_values";
  const internal::Segmentation_settings settings = internal::segmentation_settings<ConcurrencyTag>(np, name);
  const internal::Mesh_arrays mesh = internal::make_mesh_arrays(tm, np, name, settings.parallel);
  internal::Segment_hierarchy_data data;
  internal::build_segment_hierarchy(mesh, internal::saliency_by_index(tm, mesh, saliency, np, name), settings, data);
  return Segmentation_hierarchy(std::move(data));
}

/*!
  \ingroup PkgMeshSaliencyRef

  computes the vertex saliency (`vertex_saliency_values()`) and the merge hierarchy of the
  segmentation with it (`segmentation_hierarchy_from_saliency_values()`). Takes the named
  parameters of both.

  \code
  CGAL::Mesh_saliency::Segmentation_hierarchy hierarchy =
      CGAL::Mesh_saliency::segmentation_hierarchy_via_saliency_values(mesh);
  for(std::size_t c = hierarchy.coarsest_number_of_segments(); c <= hierarchy.finest_number_of_segments(); ++c)
    hierarchy.segments(mesh, segment_ids, c); // c segments, nested levels
  \endcode

  \tparam ConcurrencyTag as for `segmentation_via_saliency_values()`

  \returns the hierarchy
  \throws std::invalid_argument in the cases of `vertex_saliency_values()` and of
          `segmentation_from_saliency_values()`
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class TriangleMesh,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Segmentation_hierarchy segmentation_hierarchy_via_saliency_values(
    const TriangleMesh& tm, const NamedParameters& np = CGAL::parameters::default_values())
{
  const char* name = "CGAL::Mesh_saliency::segmentation_hierarchy_via_saliency_values";
  const internal::Segmentation_settings settings = internal::segmentation_settings<ConcurrencyTag>(np, name);
  const internal::Mesh_arrays mesh = internal::make_mesh_arrays(tm, np, name, settings.parallel);
  internal::Vertex_factors factors;
  internal::Segment_hierarchy_data data;
  internal::build_segment_hierarchy(mesh, internal::compute_vertex_saliency(mesh, settings.saliency, factors, settings.parallel),
                                    settings, data);
  return Segmentation_hierarchy(std::move(data));
}

} // namespace Mesh_saliency
} // namespace CGAL

#ifndef CGAL_MESH_SALIENCY_COMPILED_CORE // else compiled apart (internal/compiled_core.h)
#  include <CGAL/Mesh_saliency/internal/segmentation_impl.h>
#endif

#endif // CGAL_SALIENCY_SEGMENTATION_H
