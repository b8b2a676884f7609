// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#ifndef CGAL_MESH_SALIENCY_INTERNAL_FLOW_NETWORK_H
#define CGAL_MESH_SALIENCY_INTERNAL_FLOW_NETWORK_H

#include <CGAL/license/Mesh_saliency.h>

#include <CGAL/Mesh_saliency/internal/mesh_arrays.h>

#include <boost/graph/boykov_kolmogorov_max_flow.hpp>
#include <boost/graph/graph_traits.hpp>
#include <boost/iterator/counting_iterator.hpp>
#include <boost/property_map/property_map.hpp>

#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_saliency {
namespace internal {

// A flow network in flat arrays, as a Boost.Graph (VertexListGraph, EdgeListGraph,
// IncidenceGraph) for boykov_kolmogorov_max_flow(). One network is kept for all the cuts of
// a segmentation and refilled for each: its arrays keep their capacity, so that a cut costs
// its own size and no fresh memory (on the Princeton models, fresh arrays per cut were most
// of the boundary smoothing's time: the kernel's page faults). Arcs are added in pairs, each
// the other's reverse; the out-arcs of a node keep the order they were added in, which is
// the order Boost's compressed_sparse_row_graph (edges_are_unsorted_multi_pass) gives them,
// so that the max flow takes the same steps as on that graph.
class Flow_network
{
public:
  using Node = Index;
  using Arc = Index;
  // Boost.Graph's graph_traits
  using vertex_descriptor = Index;
  using edge_descriptor = Index;
  using directed_category = boost::directed_tag;
  using edge_parallel_category = boost::allow_parallel_edge_tag;
  struct traversal_category : boost::vertex_list_graph_tag, boost::edge_list_graph_tag, boost::incidence_graph_tag
  {};
  using vertex_iterator = boost::counting_iterator<Index>;
  using edge_iterator = boost::counting_iterator<Index>;
  using out_edge_iterator = boost::counting_iterator<Index>;
  using vertices_size_type = std::size_t;
  using edges_size_type = std::size_t;
  using degree_size_type = std::size_t;
  static vertex_descriptor null_vertex() { return no_index; }

  void clear(std::size_t number_of_nodes)
  {
    number_of_nodes_ = number_of_nodes;
    added_from_.clear();
    added_to_.clear();
    added_capacity_.clear();
  }

  void add_arc_pair(Node u, Node v, double capacity_uv, double capacity_vu)
  {
    added_from_.push_back(u);
    added_to_.push_back(v);
    added_capacity_.push_back(capacity_uv);
    added_from_.push_back(v);
    added_to_.push_back(u);
    added_capacity_.push_back(capacity_vu);
  }

  std::size_t number_of_nodes() const { return number_of_nodes_; }
  std::size_t number_of_arcs() const { return added_from_.size(); }

  // graph access for Boost.Graph
  Node arc_source(Arc a) const { return arc_source_[a]; }
  Node arc_target(Arc a) const { return arc_target_[a]; }
  Arc first_arc(Node v) const { return first_arc_[v]; }
  Arc end_arc(Node v) const { return first_arc_[v + 1]; }

  friend void minimum_cut(Flow_network& network, Index source, Index sink, std::vector<char>& source_side);

private:
  // A stable counting sort of the added arcs by their source node.
  void build_adjacency()
  {
    const std::size_t n = number_of_nodes_, m = added_from_.size();
    first_arc_.assign(n + 1, 0);
    for(Node u : added_from_) ++first_arc_[u + 1];
    for(std::size_t v = 0; v < n; ++v) first_arc_[v + 1] += first_arc_[v];
    next_slot_.assign(first_arc_.begin(), first_arc_.end() - 1);
    position_.resize(m);
    for(std::size_t i = 0; i < m; ++i) position_[i] = next_slot_[added_from_[i]]++;
    arc_source_.resize(m);
    arc_target_.resize(m);
    arc_capacity_.resize(m);
    reverse_.resize(m);
    for(std::size_t i = 0; i < m; ++i)
    {
      const Arc a = position_[i];
      arc_source_[a] = added_from_[i];
      arc_target_[a] = added_to_[i];
      arc_capacity_[a] = added_capacity_[i];
      reverse_[a] = position_[i ^ 1];
    }
  }

  std::size_t number_of_nodes_ = 0;
  std::vector<Node> added_from_, added_to_;
  std::vector<double> added_capacity_;
  std::vector<Arc> first_arc_, next_slot_, position_, arc_source_, arc_target_, reverse_, predecessor_;
  std::vector<double> arc_capacity_, residual_;
  std::vector<boost::default_color_type> color_;
  std::vector<long> distance_;
};

using Flow_counting_iterator = boost::counting_iterator<Index>;

inline std::pair<Flow_counting_iterator, Flow_counting_iterator> vertices(const Flow_network& g)
{
  return {Flow_counting_iterator(0), Flow_counting_iterator(Index(g.number_of_nodes()))};
}
inline std::size_t num_vertices(const Flow_network& g) { return g.number_of_nodes(); }
inline std::pair<Flow_counting_iterator, Flow_counting_iterator> edges(const Flow_network& g)
{
  return {Flow_counting_iterator(0), Flow_counting_iterator(Index(g.number_of_arcs()))};
}
inline std::size_t num_edges(const Flow_network& g) { return g.number_of_arcs(); }
inline std::pair<Flow_counting_iterator, Flow_counting_iterator> out_edges(Index v, const Flow_network& g)
{
  return {Flow_counting_iterator(g.first_arc(v)), Flow_counting_iterator(g.end_arc(v))};
}
inline std::size_t out_degree(Index v, const Flow_network& g) { return g.end_arc(v) - g.first_arc(v); }
inline Index source(Index a, const Flow_network& g) { return g.arc_source(a); }
inline Index target(Index a, const Flow_network& g) { return g.arc_target(a); }

// Minimum s-t cut by Boost.Graph's Boykov-Kolmogorov max flow: sets source_side[v] to whether
// node v is on the source side (the nodes the residual network reaches from the source).
inline void minimum_cut(Flow_network& network, Index source, Index sink, std::vector<char>& source_side)
{
  network.build_adjacency();
  const std::size_t n = network.number_of_nodes_, m = network.arc_target_.size();
  network.residual_.resize(m);
  // Boykov-Kolmogorov reads the terminals' distances without writing them: every map starts
  // from the values of fresh vectors, as on a graph of its own.
  network.color_.assign(n, boost::white_color);
  network.predecessor_.assign(n, 0);
  network.distance_.assign(n, 0);
  const boost::typed_identity_property_map<Index> identity;
  boost::boykov_kolmogorov_max_flow(network, boost::make_iterator_property_map(network.arc_capacity_.begin(), identity),
                                    boost::make_iterator_property_map(network.residual_.begin(), identity),
                                    boost::make_iterator_property_map(network.reverse_.begin(), identity),
                                    boost::make_iterator_property_map(network.predecessor_.begin(), identity),
                                    boost::make_iterator_property_map(network.color_.begin(), identity),
                                    boost::make_iterator_property_map(network.distance_.begin(), identity), identity,
                                    source, sink);
  // Boykov-Kolmogorov colours the source tree black
  source_side.resize(n);
  for(std::size_t v = 0; v < n; ++v)
    source_side[v] = (network.color_[v] == boost::black_color);
}

} // namespace internal
} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_INTERNAL_FLOW_NETWORK_H
