// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_INTERNAL_REGION_GROWING_H
#define CGAL_MESH_SALIENCY_INTERNAL_REGION_GROWING_H

#include <CGAL/license/Mesh_saliency.h>

#include <CGAL/Mesh_saliency/internal/dual_graph.h>
#include <CGAL/Mesh_saliency/internal/part_saliency.h>
#include <CGAL/Mesh_saliency/internal/rings.h>

#include <algorithm>
#include <limits>
#include <vector>

namespace CGAL {
namespace Mesh_saliency {
namespace internal {

struct Growth_settings
{
  double minimum_part_size = 0.01; // PR_min: below it a part takes every face it reaches
  unsigned maximum_passes = 256;   // guard: each pass after the first re-examines the boundary
  // Growth gives up once the part's surface area exceeds this: the caller refuses such a part.
  double maximum_area = std::numeric_limits<double>::infinity();
};

// Saliency-optimised region growing (paper §5.3, Alg. 2). `part` must be empty; it grows
// from the available faces around the seed vertex. Each pass is a breadth-first visit of
// the dual graph from the part: a face reached from the part joins it if that increases the
// part saliency PS (or while RS(P) < PR_min), and the search continues from the faces that
// joined. The next pass starts from the part's faces next to the faces refused, since PS
// has changed since. Growth stops at the first pass that adds nothing (Alg. 2 never resets
// its flag; here it is reset per pass), or as soon as the part's area exceeds
// `maximum_area`. Returns the part's faces, in the order they joined.
// Cost: O(|P| + passes * |boundary|), each face insertion O(1).
template <class Available>
std::vector<Index> grow_region(const Mesh_arrays& mesh, const Dual_graph& graph, Face_workspace& workspace,
                               Part_saliency_state& part, Index seed_vertex,
                               const Available& available, const Growth_settings& settings)
{
  std::vector<Index> members;
  // The part starts with the available faces around the seed vertex that are edge-connected
  // to the first of them. Around a manifold vertex that is all of them; at a non-manifold
  // vertex (fans pinched together, which the halfedge circulation of a Surface_mesh or a
  // Polyhedron_3 walks across) the other fans are left out, so that the part, and the
  // segment it becomes, stays edge-connected.
  std::vector<Index> around;
  for(std::size_t j = mesh.vertex_faces.begin(seed_vertex); j < mesh.vertex_faces.end(seed_vertex); ++j)
    if(available(mesh.vertex_faces.items[j]))
      around.push_back(mesh.vertex_faces.items[j]);
  std::vector<Index> sorted = around;
  std::sort(sorted.begin(), sorted.end());
  std::vector<char> reached(sorted.size(), 0);
  auto position = [&](Index f) { return std::size_t(std::lower_bound(sorted.begin(), sorted.end(), f) - sorted.begin()); };
  std::vector<Index> stack;
  if(!around.empty())
  {
    reached[position(around.front())] = 1;
    stack.push_back(around.front());
  }
  while(!stack.empty())
  {
    const Index f = stack.back();
    stack.pop_back();
    for(Index g : mesh.face_neighbors[f])
    {
      const std::size_t i = g == no_index ? sorted.size() : position(g);
      if(i < sorted.size() && sorted[i] == g && !reached[i])
      {
        reached[i] = 1;
        stack.push_back(g);
      }
    }
  }
  for(Index f : around)
    if(reached[position(f)] && !part.contains(f))
    {
      part.insert(f);
      members.push_back(f);
    }
  double area = 0;
  for(Index f : members) area += mesh.face_areas[f];
  std::vector<Index> sources = members, refused;
  for(unsigned pass = 0; pass < settings.maximum_passes && !sources.empty() && area <= settings.maximum_area; ++pass)
  {
    std::size_t joined = 0;
    refused.clear();
    visit_faces(
        graph, workspace, sources, [&](Index f) { return part.contains(f); },
        [&](Index g) { return available(g) && !part.contains(g); },
        [&](Index f, Index) {
          if(part.contains(f) || area > settings.maximum_area)
            return; // a source, or growth given up
          if(part.relative_size() < settings.minimum_part_size || part.saliency_with(f) > part.saliency())
          {
            part.insert(f);
            members.push_back(f);
            area += mesh.face_areas[f];
            ++joined;
          }
          else
            refused.push_back(f);
        });
    if(joined == 0)
      break;
    workspace.mark.clear();
    sources.clear();
    for(Index f : refused)
      for(Index g : mesh.face_neighbors[f])
        if(g != no_index && part.contains(g) && workspace.mark.insert(g))
          sources.push_back(g);
  }
  return members;
}

} // namespace internal
} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_INTERNAL_REGION_GROWING_H
