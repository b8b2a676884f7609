// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_INTERNAL_SEGMENT_HIERARCHY_H
#define CGAL_MESH_SALIENCY_INTERNAL_SEGMENT_HIERARCHY_H

#include <CGAL/license/Mesh_saliency.h>

#include <CGAL/Mesh_saliency/internal/mesh_arrays.h>

#include <algorithm>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_saliency {
namespace internal {

// The merge sequence of a segmentation: the finest segments (leaves) and the merges that
// take them, one at a time, down to one segment per connected component. The level with c
// segments is the leaves after the first (leaves - c) merges.
struct Segment_hierarchy_data
{
  std::vector<Index> leaf_of;                  // per face index, in [0, leaves)
  std::size_t leaves = 0;
  std::vector<std::pair<Index, Index>> merges; // (gone, kept) leaf ids, both alive at that merge
  std::size_t automatic = 0;                   // the level the method chooses without a target

  std::size_t coarsest() const { return leaves - merges.size(); }
  std::size_t clamp(std::size_t count) const { return leaves == 0 ? 0 : std::clamp(count, coarsest(), leaves); }

  // Writes segment_of[f] in [0, c) for the level with c = clamp(count) segments, numbered in
  // the order of their surviving leaf ids (the order in which the parts were made); returns c.
  std::size_t level(std::size_t count, std::vector<Index>& segment_of) const
  {
    const std::size_t c = clamp(count);
    std::vector<Index> root(leaves);
    for(std::size_t l = 0; l < leaves; ++l) root[l] = Index(l);
    for(std::size_t m = 0; m < leaves - c; ++m)
      root[merges[m].first] = merges[m].second;
    // a merge's kept leaf is alive then, so following the links ends at a leaf that survives
    auto find = [&](Index l) {
      Index r = l;
      while(root[r] != r) r = root[r];
      while(root[l] != r) { const Index next = root[l]; root[l] = r; l = next; }
      return r;
    };
    std::vector<Index> number(leaves, no_index);
    Index next = 0;
    for(std::size_t l = 0; l < leaves; ++l)
      if(find(Index(l)) == Index(l)) number[l] = next++;
    segment_of.resize(leaf_of.size());
    for(std::size_t f = 0; f < leaf_of.size(); ++f)
      segment_of[f] = number[find(leaf_of[f])];
    return c;
  }
};

} // namespace internal
} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_INTERNAL_SEGMENT_HIERARCHY_H
