// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_INTERNAL_RINGS_H
#define CGAL_MESH_SALIENCY_INTERNAL_RINGS_H

#include <CGAL/license/Mesh_saliency.h>

#include <CGAL/Mesh_saliency/internal/mesh_arrays.h>
#include <CGAL/Iterator_range.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Mesh_saliency {
namespace internal {

// Epoch-stamped membership flags: clearing is O(1), so a neighbourhood query costs
// the size of the neighbourhood, not the size of the mesh.
class Stamped_set
{
public:
  explicit Stamped_set(std::size_t n = 0) : stamps_(n, 0) {}

  void clear()
  {
    if(++epoch_ == 0) // wrapped around: old stamps could collide with new epochs
    {
      std::fill(stamps_.begin(), stamps_.end(), 0u);
      epoch_ = 1;
    }
  }
  bool contains(std::size_t i) const { return stamps_[i] == epoch_; }
  // The same as insert(), with the store made whether or not i was in the set: no branch.
  bool insert_unconditionally(std::size_t i)
  {
    const bool inserted = stamps_[i] != epoch_;
    stamps_[i] = epoch_;
    return inserted;
  }
  // Returns true if i was not in the set.
  bool insert(std::size_t i)
  {
    if(stamps_[i] == epoch_)
      return false;
    stamps_[i] = epoch_;
    return true;
  }

private:
  std::vector<std::uint32_t> stamps_;
  std::uint32_t epoch_ = 1;
};

// A map from [0, n) to values, emptied in O(1) like Stamped_set: for per-face data of a
// region much smaller than the mesh, without a hash table.
template <class T>
class Stamped_map
{
public:
  explicit Stamped_map(std::size_t n = 0) : keys_(n), values_(n) {}

  void clear() { keys_.clear(); }
  bool contains(std::size_t i) const { return keys_.contains(i); }
  // The value of i, which must be in the map.
  const T& at(std::size_t i) const { return values_[i]; }
  // Sets the value of i; returns true if i was not in the map.
  bool insert(std::size_t i, const T& value)
  {
    const bool inserted = keys_.insert(i);
    values_[i] = value;
    return inserted;
  }

private:
  Stamped_set keys_;
  std::vector<T> values_;
};

// The k-ring neighbourhood of a vertex, with the semantics of a breadth-first search
// on the vertex graph stopped at depth k:
// crown C_i = the vertices at edge-hop distance exactly i (C_0 = {v}),
// ring R_k = the faces incident to a vertex at distance < k.
// If the connected component is exhausted before depth k, the crowns stop at the
// deepest level reached and the ring holds every face of the component.
class K_ring
{
public:
  explicit K_ring(const Mesh_arrays& mesh)
    : mesh_(&mesh), visited_vertices_(mesh.number_of_vertices), ring_faces_(mesh.number_of_faces)
  {}

  void collect(std::size_t v, unsigned k)
  {
    visited_vertices_.clear();
    ring_faces_.clear();
    crown_begin_.clear();
    touches_border_ = false;

    // Each neighbour is written at the end of the list and counted only if it is new, without a
    // branch on whether it is: which neighbours are new follows no pattern the processor could
    // predict, and its mispredictions were a fifth of the vertex saliency's time (perf, the
    // development models).
    std::size_t vertex_count = 1, face_count = 0;
    reserve(vertices_, 1);
    vertices_[0] = Index(v);
    visited_vertices_.insert(v);
    crown_begin_.push_back(0);
    outer_faces_begin_ = 0;
    for(unsigned depth = 0; depth < k; ++depth)
    {
      outer_faces_begin_ = face_count;
      const std::size_t level_begin = crown_begin_.back(), level_end = vertex_count;
      for(std::size_t i = level_begin; i < level_end; ++i)
      {
        const Index u = vertices_[i];
        const std::size_t neighbors_begin = mesh_->vertex_neighbors.begin(u), neighbors_end = mesh_->vertex_neighbors.end(u);
        const std::size_t faces_begin = mesh_->vertex_faces.begin(u), faces_end = mesh_->vertex_faces.end(u);
        // a manifold vertex has as many faces as neighbours unless it lies on a border
        if(neighbors_end - neighbors_begin != faces_end - faces_begin)
          touches_border_ = true;
        Index* vertices = reserve(vertices_, vertex_count + (neighbors_end - neighbors_begin));
        for(std::size_t j = neighbors_begin; j < neighbors_end; ++j)
        {
          const Index w = mesh_->vertex_neighbors.items[j];
          vertices[vertex_count] = w;
          vertex_count += visited_vertices_.insert_unconditionally(w);
        }
        Index* faces = reserve(faces_, face_count + (faces_end - faces_begin));
        for(std::size_t j = faces_begin; j < faces_end; ++j)
        {
          const Index f = mesh_->vertex_faces.items[j];
          faces[face_count] = f;
          face_count += ring_faces_.insert_unconditionally(f);
        }
      }
      if(vertex_count == level_end) // nothing new: the component is exhausted
        break;
      crown_begin_.push_back(level_end);
    }
    vertices_.resize(vertex_count);
    faces_.resize(face_count);
  }

  // Number of crowns C_0 .. C_K collected; K = number_of_crowns() - 1 <= k.
  std::size_t number_of_crowns() const { return crown_begin_.size(); }
  const Index* crown_begin(std::size_t i) const { return vertices_.data() + crown_begin_[i]; }
  const Index* crown_end(std::size_t i) const
  {
    return vertices_.data() + (i + 1 < crown_begin_.size() ? crown_begin_[i + 1] : vertices_.size());
  }
  const Array<Index>& faces() const { return faces_; }
  // The faces collected from the last crown searched, in the order of faces(): the only faces of
  // the ring that can share an edge with a face outside it, since each edge of a face collected
  // earlier has both ends at distance < k, so that every face on it is in the ring too.
  CGAL::Iterator_range<Array<Index>::const_iterator> outer_faces() const
  {
    return CGAL::make_range(faces_.begin() + std::ptrdiff_t(outer_faces_begin_), faces_.end());
  }
  bool contains_face(std::size_t f) const { return ring_faces_.contains(f); }
  // Whether a vertex at distance < k lies on a border of the mesh (the ring is cut open).
  bool touches_border() const { return touches_border_; }
  const Mesh_arrays& mesh() const { return *mesh_; }

private:
  // Room for `size` items in `list` (whose items past its size are not initialised); its data.
  static Index* reserve(Array<Index>& list, std::size_t size)
  {
    if(list.size() < size)
      list.resize((std::max)(size, 2 * list.size()));
    return list.data();
  }

  const Mesh_arrays* mesh_; // a pointer, so that a K_ring can be move-assigned
  Stamped_set visited_vertices_;
  Stamped_set ring_faces_;
  Array<Index> vertices_;                // in BFS order, crown after crown
  std::vector<std::size_t> crown_begin_; // start of each crown in vertices_
  Array<Index> faces_;
  std::size_t outer_faces_begin_ = 0;
  bool touches_border_ = false;
};

} // namespace internal
} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_INTERNAL_RINGS_H
