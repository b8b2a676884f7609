// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_INTERNAL_EVALUATION_LABELS_H
#define CGAL_MESH_SALIENCY_INTERNAL_EVALUATION_LABELS_H

#include <CGAL/license/Mesh_saliency.h>

// Segment ids are arbitrary integers (sparse, possibly negative); the metrics
// want dense labels 0..k-1 so that per-segment sums are plain arrays.

#include <CGAL/Mesh_saliency/internal/evaluation_mesh.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Mesh_saliency {
namespace internal {

struct Dense_labels
{
  std::vector<std::uint32_t> label; // indexed by face index, in 0..number_of_segments-1
  std::size_t number_of_segments = 0;
};

// Relabels by increasing id so the result does not depend on the face order.
template <class Id>
Dense_labels make_dense_labels(const std::vector<Id>& ids)
{
  static_assert(std::is_integral<Id>::value, "segment ids must be integers");
  std::vector<Id> sorted(ids);
  std::sort(sorted.begin(), sorted.end());
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  if(sorted.size() > std::size_t(UINT32_MAX))
    throw std::invalid_argument("Mesh_saliency evaluation: too many segments");
  Dense_labels result;
  result.number_of_segments = sorted.size();
  result.label.reserve(ids.size());
  for(const Id& id : ids)
    result.label.push_back(static_cast<std::uint32_t>(
      std::lower_bound(sorted.begin(), sorted.end(), id) - sorted.begin()));
  return result;
}

// Reads a face -> id property map into a vector indexed by face index.
template <class TriangleMesh, class FaceSegmentMap, class FaceIndexMap>
std::vector<typename boost::property_traits<FaceSegmentMap>::value_type>
ids_by_face_index(const TriangleMesh& tm, FaceSegmentMap segment_ids, FaceIndexMap fim)
{
  typedef typename boost::property_traits<FaceSegmentMap>::value_type Id;
  static_assert(std::is_integral<Id>::value,
                "the value type of a face segment map must be an integral type");
  const std::vector<std::size_t> index = checked_face_indices(tm, fim);
  std::vector<Id> result(index.size());
  std::size_t k = 0;
  for(auto f : faces(tm))
    result[index[k++]] = get(segment_ids, f);
  return result;
}

template <class Id>
void check_number_of_ids(const std::vector<Id>& ids, std::size_t number_of_faces,
                         const char* which)
{
  if(ids.size() != number_of_faces)
    throw std::invalid_argument(std::string("Mesh_saliency evaluation: ") + which + " has " +
                                std::to_string(ids.size()) + " ids for " +
                                std::to_string(number_of_faces) + " faces");
}

} // namespace internal
} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_INTERNAL_EVALUATION_LABELS_H
