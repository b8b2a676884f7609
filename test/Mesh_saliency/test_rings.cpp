#include <boost/test/unit_test.hpp>

#include "test_meshes.h"

#include <CGAL/Mesh_saliency/internal/rings.h>

#include <boost/graph/breadth_first_search.hpp>
#include <boost/graph/visitors.hpp>

#include <map>
#include <set>

// One suite per file, named after the file: CTest runs it alone (--run_test=test_rings).
BOOST_AUTO_TEST_SUITE(test_rings)

using namespace test_meshes;
namespace msi = CGAL::Mesh_saliency::internal;

// Reference: Boost.Graph's breadth_first_search over the whole mesh from v.
template <class Mesh>
void check_rings_against_bfs(const Mesh& mesh, unsigned k, std::size_t stride)
{
  const msi::Mesh_arrays arrays = msi::make_mesh_arrays(mesh, CGAL::parameters::default_values(), "test");
  msi::K_ring ring(arrays);
  const auto vim = get(boost::vertex_index, mesh);
  using vertex_descriptor = typename boost::graph_traits<Mesh>::vertex_descriptor;
  std::vector<vertex_descriptor> by_index(num_vertices(mesh));
  for(auto v : vertices(mesh)) by_index[get(vim, v)] = v;

  for(std::size_t vi = 0; vi < by_index.size(); vi += stride)
  {
    std::vector<std::size_t> distance(num_vertices(mesh), std::size_t(-1));
    auto dmap = boost::make_iterator_property_map(distance.begin(), vim);
    put(dmap, by_index[vi], 0);
    boost::breadth_first_search(mesh, by_index[vi],
                                boost::visitor(boost::make_bfs_visitor(
                                    boost::record_distances(dmap, boost::on_tree_edge())))
                                    .vertex_index_map(vim));
    std::size_t deepest = 0;
    for(std::size_t d : distance)
      if(d != std::size_t(-1)) deepest = std::max(deepest, d);

    ring.collect(vi, k);
    const std::size_t K = std::min<std::size_t>(k, deepest);
    BOOST_REQUIRE_EQUAL(ring.number_of_crowns(), K + 1);
    for(std::size_t i = 0; i <= K; ++i)
    {
      std::set<std::size_t> expected, got(ring.crown_begin(i), ring.crown_end(i));
      for(std::size_t u = 0; u < distance.size(); ++u)
        if(distance[u] == i) expected.insert(u);
      BOOST_REQUIRE(got == expected);
    }
    std::set<std::size_t> expected_faces, got_faces(ring.faces().begin(), ring.faces().end());
    BOOST_REQUIRE_EQUAL(got_faces.size(), ring.faces().size()); // no duplicates
    for(std::size_t f = 0; f < arrays.number_of_faces; ++f)
      for(std::size_t u : arrays.face_vertices[f])
        if(distance[u] < k) { expected_faces.insert(f); break; }
    BOOST_REQUIRE(got_faces == expected_faces);
    for(std::size_t f = 0; f < arrays.number_of_faces; ++f)
      BOOST_REQUIRE_EQUAL(ring.contains_face(f), expected_faces.count(f) == 1);
    // outer_faces(): the tail of faces() that holds every face with an edge-neighbour
    // outside the ring (the boundary strength reads only those)
    const auto outer = ring.outer_faces();
    BOOST_REQUIRE(outer.end() == ring.faces().end());
    BOOST_REQUIRE(outer.begin() >= ring.faces().begin() && outer.begin() <= outer.end());
    for(auto it = ring.faces().begin(); it != outer.begin(); ++it)
      for(msi::Index g : arrays.face_neighbors[*it])
        BOOST_REQUIRE(g == msi::no_index || ring.contains_face(g));
    if(K == k) // a ring that does not cover its component has a face with a neighbour outside
    {
      bool some_outside = false;
      for(msi::Index f : outer)
        for(msi::Index g : arrays.face_neighbors[f])
          some_outside = some_outside || (g != msi::no_index && !ring.contains_face(g));
      BOOST_REQUIRE(some_outside || expected_faces.size() == arrays.number_of_faces);
    }
  }
}

BOOST_AUTO_TEST_CASE(rings_match_breadth_first_search_on_closed_mesh)
{
  const auto mesh = to_mesh<Surface_mesh>(CGAL::Mesh_saliency::make_default_shape());
  for(unsigned k : {1u, 2u, 3u, 5u})
    check_rings_against_bfs(mesh, k, 97);
}

BOOST_AUTO_TEST_CASE(rings_match_breadth_first_search_on_open_mesh_and_polyhedron)
{
  const auto shape = grid(12, 9, 1.0, [](double x, double y) { return 0.1 * x * y; });
  check_rings_against_bfs(to_mesh<Surface_mesh>(shape), 3, 1);
  auto poly = to_mesh<Polyhedron_with_ids>(shape);
  init_ids(poly);
  check_rings_against_bfs(poly, 4, 1);
}

BOOST_AUTO_TEST_CASE(rings_stop_when_the_component_is_exhausted)
{
  // a tetrahedron: every vertex sees the others at distance 1
  CGAL::Mesh_saliency::Generated_shape tet;
  tet.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  tet.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  const auto mesh = to_mesh<Surface_mesh>(tet);
  check_rings_against_bfs(mesh, 3, 1);
  const msi::Mesh_arrays arrays = msi::make_mesh_arrays(mesh, CGAL::parameters::default_values(), "test");
  msi::K_ring ring(arrays);
  ring.collect(0, 3);
  BOOST_TEST(ring.number_of_crowns() == 2u);
  BOOST_TEST(ring.faces().size() == 4u);
}

BOOST_AUTO_TEST_CASE(stamped_set_is_cleared_in_constant_time)
{
  msi::Stamped_set set(5);
  BOOST_TEST(set.insert(3));
  BOOST_TEST(!set.insert(3));
  BOOST_TEST(set.contains(3));
  set.clear();
  BOOST_TEST(!set.contains(3));
  BOOST_TEST(set.insert(3));
  BOOST_TEST(!set.insert_unconditionally(3));
  BOOST_TEST(set.insert_unconditionally(4));
  BOOST_TEST(set.contains(4));
  BOOST_TEST(!set.contains(2));
}

BOOST_AUTO_TEST_CASE(stamped_map_keeps_values_until_cleared)
{
  msi::Stamped_map<msi::Index> map(6);
  BOOST_TEST(!map.contains(4));
  BOOST_TEST(map.insert(4, 17u));
  BOOST_TEST(map.insert(0, 2u));
  BOOST_TEST(!map.insert(4, 9u)); // already there: the value is replaced
  BOOST_TEST(map.contains(4));
  BOOST_TEST(map.at(4) == 9u);
  BOOST_TEST(map.at(0) == 2u);
  BOOST_TEST(!map.contains(5));
  map.clear();
  BOOST_TEST(!map.contains(4));
  BOOST_TEST(!map.contains(0));
  BOOST_TEST(map.insert(4, 1u));
  BOOST_TEST(map.at(4) == 1u);
}

BOOST_AUTO_TEST_SUITE_END()
