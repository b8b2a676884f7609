// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_INTERNAL_DUAL_GRAPH_H
#define CGAL_MESH_SALIENCY_INTERNAL_DUAL_GRAPH_H

#include <CGAL/license/Mesh_saliency.h>

#include <CGAL/Mesh_saliency/internal/mesh_arrays.h>
#include <CGAL/Mesh_saliency/internal/rings.h>

#include <boost/graph/breadth_first_search.hpp>
#include <boost/graph/filtered_graph.hpp>
#include <boost/graph/graph_traits.hpp>
#include <boost/graph/properties.hpp>
#include <boost/iterator/counting_iterator.hpp>
#include <boost/iterator/filter_iterator.hpp>

#include <iterator>
#include <memory>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_saliency {
namespace internal {

// The face adjacency (dual) graph of the mesh as a Boost.Graph (VertexListGraph,
// IncidenceGraph): one vertex per face, one directed edge each way per interior mesh edge. A
// view of Mesh_arrays::face_neighbors, not a copy (building a compressed_sparse_row_graph cost
// 0.14 s and 40 bytes per face at 1.3M faces): edge 3 f + j is the face across side j of face
// f, and a face's out-edges come in the order of its sides, as the CSR graph gave them.
class Dual_graph
{
public:
  using vertex_descriptor = Index;
  using edge_descriptor = Index;
  using directed_category = boost::directed_tag;
  using edge_parallel_category = boost::allow_parallel_edge_tag;
  struct traversal_category : boost::vertex_list_graph_tag, boost::incidence_graph_tag
  {};
  // the sides of a face that have a neighbour (not a border, not the face itself)
  struct Has_neighbour
  {
    const Mesh_arrays* mesh = nullptr;
    bool operator()(Index e) const
    {
      const Index g = mesh->face_neighbors[e / 3][e % 3];
      return g != no_index && g != e / 3;
    }
  };
  using out_edge_iterator = boost::filter_iterator<Has_neighbour, boost::counting_iterator<Index>>;
  using vertex_iterator = boost::counting_iterator<Index>;
  using vertices_size_type = std::size_t;
  using edges_size_type = std::size_t;
  using degree_size_type = std::size_t;
  static vertex_descriptor null_vertex() { return no_index; }

  explicit Dual_graph(const Mesh_arrays& mesh) : mesh_(&mesh) {}
  const Mesh_arrays& mesh() const { return *mesh_; }

private:
  const Mesh_arrays* mesh_;
};

inline Dual_graph make_dual_graph(const Mesh_arrays& mesh) { return Dual_graph(mesh); }

inline std::pair<Dual_graph::vertex_iterator, Dual_graph::vertex_iterator> vertices(const Dual_graph& g)
{
  return {Dual_graph::vertex_iterator(0), Dual_graph::vertex_iterator(Index(g.mesh().number_of_faces))};
}
inline std::size_t num_vertices(const Dual_graph& g) { return g.mesh().number_of_faces; }
inline std::pair<Dual_graph::out_edge_iterator, Dual_graph::out_edge_iterator> out_edges(Index f, const Dual_graph& g)
{
  const Dual_graph::Has_neighbour has_neighbour{&g.mesh()};
  const boost::counting_iterator<Index> first(3 * f), last(3 * f + 3);
  return {Dual_graph::out_edge_iterator(has_neighbour, first, last), Dual_graph::out_edge_iterator(has_neighbour, last, last)};
}
inline std::size_t out_degree(Index f, const Dual_graph& g)
{
  const auto [first, last] = out_edges(f, g);
  return std::size_t(std::distance(first, last));
}
inline Index source(Index e, const Dual_graph&) { return e / 3; }
inline Index target(Index e, const Dual_graph& g) { return g.mesh().face_neighbors[e / 3][e % 3]; }

// A colour map for repeated breadth-first visits of small parts of a large graph: it
// remembers which entries it changed and resets only those, so that a visit costs what it
// visits rather than the size of the graph.
class Resettable_color_map
{
public:
  using key_type = Index;
  using value_type = boost::default_color_type;
  using reference = value_type;
  using category = boost::read_write_property_map_tag;

  explicit Resettable_color_map(std::size_t n)
    : colors_(std::make_shared<std::vector<value_type>>(n, boost::white_color)),
      touched_(std::make_shared<std::vector<Index>>())
  {}

  friend value_type get(const Resettable_color_map& m, Index i) { return (*m.colors_)[i]; }
  friend void put(const Resettable_color_map& m, Index i, value_type c)
  {
    auto& slot = (*m.colors_)[i];
    if(slot == boost::white_color && c != boost::white_color)
      m.touched_->push_back(i);
    slot = c;
  }
  void reset()
  {
    for(Index i : *touched_)
      (*colors_)[i] = boost::white_color;
    touched_->clear();
  }

private:
  // shared: Boost.Graph copies property maps by value
  std::shared_ptr<std::vector<value_type>> colors_;
  std::shared_ptr<std::vector<Index>> touched_;
};

// Scratch space of the face searches, allocated once per mesh: every search then costs
// what it visits, not the size of the mesh.
struct Face_workspace
{
  explicit Face_workspace(std::size_t number_of_faces)
    : colors(number_of_faces), depth(number_of_faces, 0), mark(number_of_faces), role(number_of_faces),
      node(number_of_faces)
  {}
  Resettable_color_map colors;
  std::vector<Index> depth;
  Stamped_set mark;
  Stamped_map<char> role;  // boundary smoothing: what a face of the fuzzy region is
  Stamped_map<Index> node; // boundary smoothing: a fuzzy face's node in the flow graph
};

// Breadth-first visit (Boost.Graph's breadth_first_visit) of the dual graph from
// `sources`, calling `on_examine(f, depth)` on each face as it leaves the queue; depth is
// the number of face steps from the nearest source (0 for the sources). The search goes
// from a face f to its neighbour g only if `can_expand(f)`, `allowed(g)` and the depth of f
// is below `max_depth`: both predicates are read while the search runs, so `on_examine`
// may change what they answer.
template <class CanExpand, class Allowed>
struct Face_edge_filter
{
  const Dual_graph* graph = nullptr;
  const CanExpand* can_expand = nullptr;
  const Allowed* allowed = nullptr;
  const std::vector<Index>* depth_of = nullptr;
  Index max_depth = no_index;
  bool operator()(typename boost::graph_traits<Dual_graph>::edge_descriptor e) const
  {
    const Index f = source(e, *graph);
    return (*depth_of)[f] < max_depth && (*can_expand)(f) && (*allowed)(target(e, *graph));
  }
};

template <class OnExamine>
struct Face_visitor : boost::default_bfs_visitor
{
  std::vector<Index>* depth_of = nullptr;
  const OnExamine* on_examine = nullptr;
  template <class Edge, class Graph>
  void tree_edge(Edge e, const Graph& g) const
  {
    (*depth_of)[target(e, g)] = (*depth_of)[source(e, g)] + 1;
  }
  template <class Vertex, class Graph>
  void examine_vertex(Vertex f, const Graph&) const
  {
    (*on_examine)(f, (*depth_of)[f]);
  }
};

template <class CanExpand, class Allowed, class OnExamine>
void visit_faces(const Dual_graph& graph, Face_workspace& workspace, const std::vector<Index>& sources,
                 const CanExpand& can_expand, const Allowed& allowed, const OnExamine& on_examine,
                 Index max_depth = no_index)
{
  std::vector<Index>& depth_of = workspace.depth;
  for(Index s : sources)
    depth_of[s] = 0;
  const Face_edge_filter<CanExpand, Allowed> filter{&graph, &can_expand, &allowed, &depth_of, max_depth};
  boost::filtered_graph<Dual_graph, Face_edge_filter<CanExpand, Allowed>> restricted(graph, filter);
  boost::queue<Index> queue;
  Face_visitor<OnExamine> visitor;
  visitor.depth_of = &depth_of;
  visitor.on_examine = &on_examine;
  boost::breadth_first_visit(restricted, sources.begin(), sources.end(), queue, visitor, workspace.colors);
  workspace.colors.reset();
}

// Connected components (through interior edges) of the faces with `member(f)`, as lists of
// faces, in the order of their smallest face index; `workspace` is the search's scratch space.
template <class Member>
std::vector<std::vector<Index>> face_components(const Dual_graph& graph, const Mesh_arrays& mesh,
                                                const Member& member, Face_workspace& workspace)
{
  std::vector<std::vector<Index>> components;
  Stamped_set& done = workspace.mark;
  done.clear();
  for(std::size_t f = 0; f < mesh.number_of_faces; ++f)
  {
    if(done.contains(f) || !member(Index(f)))
      continue;
    components.emplace_back();
    auto& component = components.back();
    visit_faces(graph, workspace, std::vector<Index>{Index(f)}, [](Index) { return true; }, member,
                [&](Index g, Index) {
      done.insert(g);
      component.push_back(g);
    });
  }
  return components;
}

} // namespace internal
} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_INTERNAL_DUAL_GRAPH_H
