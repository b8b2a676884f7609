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

#include <algorithm>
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

  // Makes the arc pairs between the same two nodes one pair, whose capacity in each direction
  // is their sum, and drops the pairs from a node to itself: the same network for a minimum
  // cut, with fewer arcs to scan. (The coarse cut's clusters share many mesh edges each.)
  // Linear in the number of arcs and nodes: the pairs are grouped by their smaller node, and in
  // each group the merged pair of every other node is found by a stamp.
  void merge_parallel_arcs()
  {
    const std::size_t pairs = added_from_.size() / 2;
    const auto owner_of = [&](std::size_t p) { return (std::min)(added_from_[2 * p], added_to_[2 * p]); };
    sort_by_node(pairs, owner_of);
    pair_order_.resize(pairs);
    for(std::size_t p = 0; p < pairs; ++p) pair_order_[position_[p]] = Index(p);
    merged_from_.clear();
    merged_to_.clear();
    merged_capacity_.clear();
    pair_owner_.assign(number_of_nodes_, no_index);
    pair_slot_.resize(number_of_nodes_);
    for(Index p : pair_order_) // by owner, each owner's pairs in the order they were added
    {
      const Node owner = owner_of(p), u = added_from_[2 * p], v = added_to_[2 * p];
      if(u == v) continue;
      const bool from_owner = (u == owner);
      const Node other = from_owner ? v : u;
      const double outward = added_capacity_[from_owner ? 2 * p : 2 * p + 1];
      const double inward = added_capacity_[from_owner ? 2 * p + 1 : 2 * p];
      if(pair_owner_[other] == owner)
      {
        merged_capacity_[2 * pair_slot_[other]] += outward;
        merged_capacity_[2 * pair_slot_[other] + 1] += inward;
        continue;
      }
      pair_owner_[other] = owner;
      pair_slot_[other] = Index(merged_from_.size() / 2);
      merged_from_.insert(merged_from_.end(), {owner, other});
      merged_to_.insert(merged_to_.end(), {other, owner});
      merged_capacity_.insert(merged_capacity_.end(), {outward, inward});
    }
    added_from_.swap(merged_from_);
    added_to_.swap(merged_to_);
    added_capacity_.swap(merged_capacity_);
  }

  std::size_t number_of_nodes() const { return number_of_nodes_; }
  std::size_t number_of_arcs() const { return added_from_.size(); }

  // graph access for Boost.Graph
  Node arc_source(Arc a) const { return arc_source_[a]; }
  Node arc_target(Arc a) const { return arc_target_[a]; }
  double arc_capacity(Arc a) const { return arc_capacity_[a]; }
  Arc first_arc(Node v) const { return first_arc_[v]; }
  Arc end_arc(Node v) const { return first_arc_[v + 1]; }

  friend void minimum_cut(Flow_network& network, Index source, Index sink, std::vector<char>& source_side);

private:
  // A stable counting sort of `count` items by their node(i): first_arc_ becomes the offsets of
  // each node's items, position_[i] the place of item i.
  template <class NodeOf>
  void sort_by_node(std::size_t count, const NodeOf& node)
  {
    const std::size_t n = number_of_nodes_;
    first_arc_.assign(n + 1, 0);
    for(std::size_t i = 0; i < count; ++i) ++first_arc_[node(i) + 1];
    for(std::size_t v = 0; v < n; ++v) first_arc_[v + 1] += first_arc_[v];
    next_slot_.assign(first_arc_.begin(), first_arc_.end() - 1);
    position_.resize(count);
    for(std::size_t i = 0; i < count; ++i) position_[i] = next_slot_[node(i)]++;
  }

  // The added arcs sorted by their source node, each with its reverse.
  void build_adjacency()
  {
    const std::size_t m = added_from_.size();
    sort_by_node(m, [&](std::size_t i) { return added_from_[i]; });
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
  std::vector<Node> merged_from_, merged_to_, pair_owner_, pair_slot_, pair_order_; // scratch of merge_parallel_arcs()
  std::vector<double> merged_capacity_;
  std::vector<Arc> first_arc_, next_slot_, position_, arc_source_, arc_target_, reverse_, predecessor_;
  std::vector<Index> reached_; // the breadth-first queue of minimum_cut()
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
// node v is on the source side, the nodes that the residual network of the maximum flow
// reaches from the source: the minimum cut with the fewest source nodes, the same set for
// every maximum flow. (Not the colours of the algorithm's source tree: on a network with
// parallel arcs, Boost's trees can end without some of the nodes the residual network
// reaches: a cut above the minimum, on 49 of the 400 small random networks of a test.)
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
  source_side.assign(n, 0);
  std::vector<Index>& reached = network.reached_;
  reached.assign(1, source);
  source_side[source] = 1;
  for(std::size_t head = 0; head < reached.size(); ++head)
  {
    const Index u = reached[head];
    for(Index a = network.first_arc(u); a < network.end_arc(u); ++a)
    {
      const Index v = network.arc_target_[a];
      if(network.residual_[a] > 0 && !source_side[v])
      {
        source_side[v] = 1;
        reached.push_back(v);
      }
    }
  }
}

} // namespace internal
} // namespace Mesh_saliency
} // namespace CGAL

#endif // CGAL_MESH_SALIENCY_INTERNAL_FLOW_NETWORK_H
