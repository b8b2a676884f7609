// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_SEGMENTATION_HIERARCHY_H
#define CGAL_MESH_SALIENCY_SEGMENTATION_HIERARCHY_H

#include <CGAL/license/Mesh_saliency.h>

#include <CGAL/Mesh_saliency/internal/segment_hierarchy.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>

#include <cstddef>
#include <stdexcept>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_saliency {

/*!
  \ingroup PkgMeshSaliencyRef

  The merge hierarchy of a saliency segmentation, as returned by
  `segmentation_hierarchy_via_saliency_values()` and `segmentation_hierarchy_from_saliency_values()`:
  the finest segments the pipeline makes (its leaves), and the sequence of merges, one pair of
  adjacent segments at a time, that takes them down to one segment per connected component.
  The level with \f$c\f$ segments is the leaves after the first (leaves \f$-\ c\f$) merges, so the
  levels are nested: every segment of a level is a union of segments of each finer level.
  Reading a level costs \f$O(n)\f$ for \f$n\f$ faces, without recomputing anything: an interactive tool
  can let its user choose the number of segments.

  `segmentation_via_saliency_values()` returns the automatic level (`automatic_number_of_segments()`)
  without a target count, and the level of the target with one.

  A hierarchy refers to the faces of the mesh it was computed on, by their index in the face index
  map; it stays valid as long as the mesh's faces and that map do not change.
*/
class Segmentation_hierarchy
{
public:
  /// An empty hierarchy: no face, no segment.
  Segmentation_hierarchy() = default;

  /// The number of faces of the mesh.
  std::size_t number_of_faces() const { return data_.leaf_of.size(); }
  /// The number of segments of the finest level (the leaves); 0 for a mesh without faces.
  std::size_t finest_number_of_segments() const { return data_.leaves; }
  /// The number of segments of the coarsest level: one per connected component of the mesh.
  std::size_t coarsest_number_of_segments() const { return data_.coarsest(); }
  /// The number of segments the method chooses without a target count, in
  /// [`coarsest_number_of_segments()`, `finest_number_of_segments()`].
  std::size_t automatic_number_of_segments() const { return data_.automatic; }

  /// The merges, in order: the pair (gone, kept) of leaf ids, in [0, `finest_number_of_segments()`); the
  /// segment holding leaf `gone` joins the one holding leaf `kept`, the larger of the two, whose
  /// id it takes. Their number is `finest_number_of_segments()` \f$-\f$ `coarsest_number_of_segments()`.
  std::vector<std::pair<std::size_t, std::size_t>> merges() const
  {
    return std::vector<std::pair<std::size_t, std::size_t>>(data_.merges.begin(), data_.merges.end());
  }

  /*!
    writes the segment id of every face at the level with `count` segments, clamped to
    [`coarsest_number_of_segments()`, `finest_number_of_segments()`]; ids lie in [0, c) for the c
    returned, numbered in the order in which the segments' parts were made. Every segment is
    edge-connected.

    \tparam TriangleMesh the type of the mesh the hierarchy was computed on
    \tparam FaceSegmentMap a model of `WritablePropertyMap` with
            `boost::graph_traits<TriangleMesh>::%face_descriptor` as key and `std::size_t` as value
    \tparam NamedParameters a sequence of named parameters

    \param tm the mesh the hierarchy was computed on, unchanged since
    \param segment_ids receives the segment id of every face
    \param count the number of segments asked for
    \param np an optional sequence of named parameters among: `face_index_map`, the one given when
              the hierarchy was computed (default: as then)

    \returns the number of segments written, c
    \throws std::invalid_argument if `tm` does not have as many faces as the hierarchy
  */
  template <class TriangleMesh, class FaceSegmentMap, class NamedParameters = CGAL::parameters::Default_named_parameters>
  std::size_t segments(const TriangleMesh& tm, FaceSegmentMap segment_ids, std::size_t count,
                       const NamedParameters& np = CGAL::parameters::default_values()) const
  {
    if(std::size_t(num_faces(tm)) != number_of_faces())
      throw std::invalid_argument("CGAL::Mesh_saliency::Segmentation_hierarchy::segments: the mesh has " +
                                  std::to_string(num_faces(tm)) + " faces, the hierarchy " +
                                  std::to_string(number_of_faces()));
    std::vector<internal::Index> level;
    const std::size_t c = data_.level(count, level);
    const auto fim = CGAL::get_initialized_face_index_map(tm, np);
    for(auto f : faces(tm))
      put(segment_ids, f, std::size_t(level[get(fim, f)]));
    return c;
  }

  /// returns the segment ids of the level with `count` segments (clamped as in `segments()`), indexed by
  /// face index: entry i is the id of the face whose index is i.
  std::vector<std::size_t> segments(std::size_t count) const
  {
    std::vector<internal::Index> level;
    data_.level(count, level);
    return std::vector<std::size_t>(level.begin(), level.end());
  }

  /// \cond SKIP_IN_MANUAL
  explicit Segmentation_hierarchy(internal::Segment_hierarchy_data data) : data_(std::move(data)) {}
  /// \endcond

private:
  internal::Segment_hierarchy_data data_;
};

} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_SEGMENTATION_HIERARCHY_H
