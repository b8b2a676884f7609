// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_INTERNAL_BOUNDARY_GRAPH_CUT_H
#define CGAL_MESH_SALIENCY_INTERNAL_BOUNDARY_GRAPH_CUT_H

#include <CGAL/license/Mesh_saliency.h>

#include <CGAL/Mesh_saliency/internal/dual_graph.h>
#include <CGAL/Mesh_saliency/internal/flow_network.h>
#include <CGAL/Mesh_saliency/internal/mesh_arrays.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Mesh_saliency {
namespace internal {

struct Graph_cut_settings
{
  unsigned fuzzy_region_depth = 4;
  // Katz and Tal's angular distance eta (1 - cos): eta = 1 on concave edges, smaller on convex
  // ones, so that cuts follow concave creases (the minima rule).
  double convex_eta = 0.1;
  // Inside the part, the faces at least this fraction as deep as the deepest ring reached
  // (the fuzzy depth, or the part's own depth if it is thinner) are all source terminals;
  // 1: that ring alone.
  double inner_terminal_fraction = 1.0;
  // 0: one flow node per fuzzy face. Otherwise the fuzzy faces are gathered into connected
  // clusters of at most this many rings around their first face, on one side of the
  // boundary, and each cluster is one node: a coarse cut, whose boundary runs between
  // clusters (see Part_cutter).
  unsigned cluster_radius = 0;
  // A cluster does not grow across an edge whose distance d(e) is more than this times the
  // region's mean: the creases stay between clusters, where the coarse cut can follow them.
  // (Measured on 38 development models Loop-subdivided twice, with a fine band of 2 r: 1 - RI
  // 0.115 / 0.104 with 3, 0.123 / 0.109 with 1, and the cuts as fast.)
  double cluster_crease_factor = 3.0;
};

// Scratch space of the boundary cuts, kept for all the cuts of a segmentation (see
// Flow_network).
struct Boundary_cut_workspace
{
  enum Role : char { NONE = 0, FUZZY, SOURCE, SINK };
  struct Fuzzy_arc { Index u, v; Role to; Edge_geometry e; }; // faces u and v, or u and a terminal
  std::vector<Index> inner_boundary, outer_boundary, fuzzy, kept, piece;
  std::vector<std::pair<Index, Index>> reached;
  std::vector<std::pair<Index, Role>> roles;
  std::vector<Fuzzy_arc> arcs;
  std::vector<char> source_side;
  Flow_network network;
};

// Boundary smoothing (paper §5.3.1, after Katz and Tal 2003). The fuzzy region is the set
// of available faces within `fuzzy_region_depth` face rings of the part boundary, on both
// sides. The faces just beyond it are the terminals: source inside the part (from
// `inner_terminal_fraction` of that depth on), sink outside.
// A minimum cut of the fuzzy region's dual graph (Boost.Graph's Boykov-Kolmogorov max-flow),
// with capacity length(e) / (1 + d(e) / mean d) and d(e) = eta (1 - cos dihedral), decides the
// new boundary: short, and along concave edges. Returns the part after the cut, reduced to
// its connected component that holds the source terminals; the part is returned unchanged
// when it or the outside is too thin to have terminals.
template <class Available>
std::vector<Index> smooth_part_boundary(const Mesh_arrays& mesh, const Dual_graph& graph, Face_workspace& workspace,
                                        Boundary_cut_workspace& cut, const std::vector<Index>& part,
                                        std::vector<char>& in_part, const Available& available,
                                        const Graph_cut_settings& settings)
{
  using Role = Boundary_cut_workspace::Role;
  const Index depth_limit = Index(std::max(1u, settings.fuzzy_region_depth));
  std::vector<Index>& inner_boundary = cut.inner_boundary;
  std::vector<Index>& outer_boundary = cut.outer_boundary;
  inner_boundary.clear();
  outer_boundary.clear();
  workspace.mark.clear();
  for(Index f : part)
    for(Index g : mesh.face_neighbors[f])
      if(g != no_index && !in_part[g] && available(g))
      {
        if(workspace.mark.insert(f)) inner_boundary.push_back(f);
        if(workspace.mark.insert(g)) outer_boundary.push_back(g);
      }
  if(inner_boundary.empty())
    return part;

  // fuzzy faces and terminals, by breadth-first depth from the boundary on each side
  std::vector<std::pair<Index, Role>>& roles = cut.roles;
  roles.clear();
  auto collect = [&](const std::vector<Index>& start, bool inside) {
    std::vector<std::pair<Index, Index>>& reached = cut.reached;
    reached.clear();
    Index deepest = 0;
    visit_faces(
        graph, workspace, start, [](Index) { return true; },
        [&](Index g) { return available(g) && bool(in_part[g]) == inside; },
        [&](Index f, Index d) {
          reached.emplace_back(f, d);
          deepest = std::max(deepest, d);
        },
        depth_limit);
    // A side thinner than the fuzzy depth: its deepest ring becomes the terminal.
    Index terminal_depth = std::min(depth_limit, deepest);
    if(inside && settings.inner_terminal_fraction < 1)
      terminal_depth = std::min(terminal_depth, std::max(Index(1), Index(settings.inner_terminal_fraction * deepest)));
    std::size_t terminals = 0;
    for(const auto& [f, d] : reached)
    {
      const bool terminal = inside ? d >= terminal_depth : d == terminal_depth;
      terminals += terminal;
      roles.emplace_back(f, terminal ? (inside ? Role::SOURCE : Role::SINK) : Role::FUZZY);
    }
    return terminal_depth > 0 && terminals > 0;
  };
  if(!collect(inner_boundary, true) || outer_boundary.empty() || !collect(outer_boundary, false))
    return part;

  Stamped_map<char>& role_of = workspace.role;
  Stamped_map<Index>& node_of = workspace.node; // fuzzy face -> node in the flow graph
  std::vector<Index>& fuzzy = cut.fuzzy;
  fuzzy.clear();
  role_of.clear();
  node_of.clear();
  for(const auto& [f, role] : roles)
  {
    role_of.insert(f, role);
    if(role == Role::FUZZY && node_of.insert(f, Index(fuzzy.size())))
      fuzzy.push_back(f);
  }
  // every edge of the fuzzy region once, fuzzy face to fuzzy face or to a terminal
  const auto distance = [&](const Edge_geometry& e) { return (e.concave ? 1.0 : settings.convex_eta) * e.one_minus_cos; };
  std::vector<Boundary_cut_workspace::Fuzzy_arc>& arcs = cut.arcs;
  arcs.clear();
  double distance_sum = 0;
  for(Index f : fuzzy)
    for(int side = 0; side < 3; ++side)
    {
      const Index g = mesh.face_neighbors[f][side];
      if(g == no_index) continue;
      if(!role_of.contains(g)) continue;
      const Role role = Role(role_of.at(g));
      if(role == Role::FUZZY && g < f) continue; // each fuzzy-fuzzy edge once
      arcs.push_back({f, g, role, edge_geometry(mesh, f, side)});
      distance_sum += distance(arcs.back().e);
    }
  const double mean_distance = arcs.empty() ? 0.0 : distance_sum / double(arcs.size());

  std::size_t number_of_nodes = fuzzy.size();
  if(settings.cluster_radius > 0)
  {
    // node_of becomes each fuzzy face's cluster: grown breadth-first from the first face not
    // in one yet, over faces on the same side of the boundary, never across a crease
    number_of_nodes = 0;
    workspace.mark.clear();
    std::vector<std::pair<Index, Index>>& queue = cut.reached;
    for(Index f : fuzzy)
    {
      if(!workspace.mark.insert(f))
        continue;
      const bool inside = in_part[f];
      const Index cluster = Index(number_of_nodes++);
      node_of.insert(f, cluster);
      queue.assign(1, {f, 0});
      for(std::size_t head = 0; head < queue.size(); ++head)
      {
        const auto [h, depth] = queue[head];
        if(depth >= Index(settings.cluster_radius))
          continue;
        for(int side = 0; side < 3; ++side)
        {
          const Index g = mesh.face_neighbors[h][side];
          if(g == no_index || workspace.mark.contains(g) || !role_of.contains(g) || role_of.at(g) != Role::FUZZY ||
             bool(in_part[g]) != inside || distance(edge_geometry(mesh, h, side)) > settings.cluster_crease_factor * mean_distance)
            continue;
          workspace.mark.insert(g);
          node_of.insert(g, cluster);
          queue.emplace_back(g, depth + 1);
        }
      }
    }
  }

  const Index source_node = Index(number_of_nodes), sink_node = Index(number_of_nodes + 1);
  Flow_network& network = cut.network;
  network.clear(number_of_nodes + 2);
  for(const auto& a : arcs)
  {
    const Index u = node_of.at(a.u);
    const Index v = a.to == Role::FUZZY ? node_of.at(a.v) : (a.to == Role::SOURCE ? source_node : sink_node);
    if(settings.cluster_radius > 0 && u == v) continue; // inside one cluster
    const double c = a.e.length / (1.0 + (mean_distance > 0 ? distance(a.e) / mean_distance : 0.0));
    const Index from = (v == source_node) ? v : u, to = (v == source_node) ? u : v;
    const bool terminal = a.to != Role::FUZZY;
    network.add_arc_pair(from, to, c, terminal ? 0.0 : c);
  }
  if(settings.cluster_radius > 0)
    network.merge_parallel_arcs();
  std::vector<char>& in_source_side = cut.source_side;
  minimum_cut(network, source_node, sink_node, in_source_side);
  // new part: the faces beyond the fuzzy region inside, plus the fuzzy faces on the source side
  for(Index f : fuzzy)
    in_part[f] = in_source_side[node_of.at(f)];
  // keep the largest connected piece that holds source terminals; the rest goes back outside
  std::vector<Index>& kept = cut.kept;
  std::vector<Index>& piece = cut.piece;
  kept.clear();
  workspace.mark.clear();
  for(const auto& [f, role] : roles)
  {
    if(role != Role::SOURCE || workspace.mark.contains(f))
      continue;
    piece.clear();
    visit_faces(
        graph, workspace, std::vector<Index>{f}, [](Index) { return true; },
        [&](Index g) { return bool(in_part[g]); },
        [&](Index g, Index) {
          workspace.mark.insert(g);
          piece.push_back(g);
        });
    if(piece.size() > kept.size())
      kept.swap(piece);
  }
  for(Index f : part) in_part[f] = 0;
  for(Index f : fuzzy) in_part[f] = 0;
  for(Index f : kept) in_part[f] = 1;
  return kept;
}

// The same with scratch space of its own.
template <class Available>
std::vector<Index> smooth_part_boundary(const Mesh_arrays& mesh, const Dual_graph& graph, Face_workspace& workspace,
                                        const std::vector<Index>& part, std::vector<char>& in_part,
                                        const Available& available, const Graph_cut_settings& settings)
{
  Boundary_cut_workspace cut;
  return smooth_part_boundary(mesh, graph, workspace, cut, part, in_part, available, settings);
}

} // namespace internal
} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_INTERNAL_BOUNDARY_GRAPH_CUT_H
