#include <boost/test/unit_test.hpp>
#include <boost/mpl/list.hpp>

#include "test_meshes.h"

#include <CGAL/mesh_saliency.h>
#include <CGAL/Mesh_saliency/internal/vertex_saliency.h>
#include <CGAL/boost/graph/Euler_operations.h>

#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <map>

// One suite per file, named after the file: CTest runs it alone (--run_test=test_vertex_saliency).
BOOST_AUTO_TEST_SUITE(test_vertex_saliency)

using namespace test_meshes;
namespace ms = CGAL::Mesh_saliency;
namespace msp = CGAL::Mesh_saliency::parameters;
namespace msi = CGAL::Mesh_saliency::internal;

struct Result
{
  std::vector<double> saliency, protrusion, boundary, size;
};

// Runs vertex_saliency_values with all optional outputs; values indexed by vertex creation order.
template <class ConcurrencyTag = CGAL::Sequential_tag, class Mesh, class NP = CGAL::parameters::Default_named_parameters>
Result saliency_of(const Mesh& mesh, const NP& np = NP())
{
  using vertex_descriptor = typename boost::graph_traits<Mesh>::vertex_descriptor;
  std::map<vertex_descriptor, double> s, pd, bs, rs;
  auto sm = boost::make_assoc_property_map(s);
  const auto all = msp::vertex_protrusion_map(boost::make_assoc_property_map(pd),
                   msp::vertex_boundary_strength_map(boost::make_assoc_property_map(bs),
                   msp::vertex_relative_size_map(boost::make_assoc_property_map(rs), np)));
  ms::vertex_saliency_values<ConcurrencyTag>(mesh, sm, all);
  Result r;
  for(auto v : vertices(mesh))
  {
    r.saliency.push_back(s.at(v));
    r.protrusion.push_back(pd.at(v));
    r.boundary.push_back(bs.at(v));
    r.size.push_back(rs.at(v));
  }
  return r;
}

double mean(const std::vector<double>& x) { double s = 0; for(double v : x) s += v; return s / x.size(); }
double stddev(const std::vector<double>& x)
{
  const double m = mean(x);
  double s = 0;
  for(double v : x) s += (v - m) * (v - m);
  return std::sqrt(s / x.size());
}

BOOST_AUTO_TEST_CASE(values_are_normalised_and_finite)
{
  const auto mesh = to_mesh<Surface_mesh>(ms::make_default_shape());
  const Result r = saliency_of(mesh);
  for(const auto* values : {&r.protrusion, &r.boundary, &r.size})
    BOOST_TEST(*std::min_element(values->begin(), values->end()) == 0.0);
  for(const auto* values : {&r.saliency, &r.protrusion, &r.boundary, &r.size})
    for(double s : *values)
      BOOST_REQUIRE(std::isfinite(s) && s >= 0 && s <= 1);
  // the most salient vertex is on a limb, not on the body
  const std::size_t top = std::max_element(r.saliency.begin(), r.saliency.end()) - r.saliency.begin();
  const Shape shape = ms::make_default_shape();
  for(std::size_t t = 0; t < shape.triangles.size(); ++t)
    for(std::size_t v : shape.triangles[t])
      if(v == top)
        BOOST_REQUIRE_NE(shape.part_of_triangle[t], 0u);
}

BOOST_AUTO_TEST_CASE(flat_region_has_no_protrusion_and_a_cone_tip_the_most)
{
  // a flat 40 x 40 grid with a cone of height 6 and base radius 4 in its centre
  const auto shape = grid(40, 40, 1.0, [](double x, double y) {
    const double r = std::hypot(x - 20, y - 20);
    return std::max(0.0, 6.0 * (1 - r / 4));
  });
  const auto mesh = to_mesh<Surface_mesh>(shape);
  for(bool convex_only : {true, false})
  {
    const Result r = saliency_of(mesh, msp::convex_protrusion_only(convex_only));
    const std::size_t apex = 20 * 41 + 20;
    BOOST_TEST(r.protrusion[apex] == 1.0);
    for(std::size_t i = 0; i < shape.points.size(); ++i)
    {
      const auto& p = shape.points[i];
      const double d_cone = std::hypot(p[0] - 20, p[1] - 20), d_border = std::min({p[0], p[1], 40 - p[0], 40 - p[1]});
      if(d_cone > 9 && d_border > 4) // the 3-ring sees neither the cone nor the border
        BOOST_REQUIRE_SMALL(r.protrusion[i], 1e-9);
    }
  }
}

BOOST_AUTO_TEST_CASE(capsule_tips_have_the_highest_protrusion)
{
  // radius 1, length 8, sampled so that the 3-ring of a pole covers its cap: the poles
  // (first and last vertex) are the tips
  const auto shape = capsule(1.0, 8.0, 12, 3, 16);
  const Result r = saliency_of(to_mesh<Surface_mesh>(shape));
  const std::size_t top = shape.points.size() - 1;
  const double highest = *std::max_element(r.protrusion.begin(), r.protrusion.end());
  BOOST_TEST(r.protrusion[0] == highest, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(r.protrusion[top] == highest, boost::test_tools::tolerance(1e-12));
  // the middle of the cylinder is the least protruding part: the range 0.24 of the raw values
  // (0.26 on the cylinder, 0.5 at the poles) is below the normalisation floor 0.5
  BOOST_TEST(highest == 0.48, boost::test_tools::tolerance(0.02));
  for(std::size_t i = 0; i < shape.points.size(); ++i)
    if(std::fabs(shape.points[i][2] - 4.0) < 1.0)
      BOOST_REQUIRE_SMALL(r.protrusion[i], 1e-9);
}

BOOST_AUTO_TEST_CASE(sphere_saliency_is_nearly_uniform)
{
  const Result sphere = saliency_of(to_mesh<Surface_mesh>(ms::make_icosphere(4)));
  const Result limbs = saliency_of(to_mesh<Surface_mesh>(ms::make_default_shape()));
  BOOST_TEST_MESSAGE("sphere saliency std " << stddev(sphere.saliency) << ", limbed shape " << stddev(limbs.saliency));
  BOOST_TEST(stddev(sphere.saliency) < 0.1);
  BOOST_TEST(stddev(sphere.saliency) < 0.5 * stddev(limbs.saliency));
}

BOOST_AUTO_TEST_CASE(ring_boundary_strength_is_higher_across_a_sharp_crease)
{
  auto ring_bs = [](const Shape& shape, std::size_t v) {
    const auto mesh = to_mesh<Surface_mesh>(shape);
    const msi::Mesh_arrays arrays = msi::make_mesh_arrays(mesh, CGAL::parameters::default_values(), "test");
    msi::K_ring ring(arrays);
    ring.collect(v, 3);
    return msi::boundary_strength(arrays, ring.faces(), [&](std::size_t f) { return ring.contains_face(f); });
  };
  // vertex (3, 6): its 3-ring reaches the fold line x = 6
  const auto sharp = grid(12, 12, 1.0, [](double x, double) { return x > 6 ? 2.0 * (x - 6) : 0.0; });
  const auto smooth = grid(12, 12, 1.0, [](double x, double) {
    const double t = std::clamp((x - 4) / 4, 0.0, 1.0);
    return 4 * t * t + (x > 8 ? 2.0 * (x - 8) : 0.0);
  });
  const std::size_t v = 6 * 13 + 3;
  BOOST_TEST(ring_bs(sharp, v) > 2 * ring_bs(smooth, v));
}

BOOST_AUTO_TEST_CASE(invariant_under_translation_scaling_and_reordering)
{
  const Shape base = ms::make_default_shape();
  const Result reference = saliency_of(to_mesh<Surface_mesh>(base));

  Shape moved = base;
  for(auto& p : moved.points)
    for(int i = 0; i < 3; ++i) p[i] = 250.0 * p[i] + (i + 1) * 1000.0;
  const Result r_moved = saliency_of(to_mesh<Surface_mesh>(moved));

  std::vector<std::size_t> old_to_new;
  const Shape reordered = shuffled(base, 42, old_to_new);
  const Result r_reordered = saliency_of(to_mesh<Surface_mesh>(reordered));

  for(std::size_t i = 0; i < base.points.size(); ++i)
  {
    BOOST_REQUIRE_SMALL(r_moved.saliency[i] - reference.saliency[i], 1e-9);
    BOOST_REQUIRE_SMALL(r_reordered.saliency[old_to_new[i]] - reference.saliency[i], 1e-9);
  }
}

BOOST_AUTO_TEST_CASE(surface_mesh_and_polyhedra_agree)
{
  const Shape shape = ms::make_default_shape();
  const Result sm = saliency_of(to_mesh<Surface_mesh>(shape));
  const Result poly = saliency_of(to_mesh<Polyhedron>(shape));
  auto with_ids = to_mesh<Polyhedron_with_ids>(shape);
  init_ids(with_ids);
  const Result poly_ids = saliency_of(with_ids);
  BOOST_REQUIRE_EQUAL(sm.saliency.size(), poly.saliency.size());
  for(std::size_t i = 0; i < sm.saliency.size(); ++i)
  {
    BOOST_REQUIRE_SMALL(sm.saliency[i] - poly.saliency[i], 1e-12);
    BOOST_REQUIRE_SMALL(sm.saliency[i] - poly_ids.saliency[i], 1e-12);
    BOOST_REQUIRE_SMALL(sm.protrusion[i] - poly_ids.protrusion[i], 1e-12);
  }
}

BOOST_AUTO_TEST_CASE(open_meshes_and_isolated_vertices)
{
  Surface_mesh mesh = to_mesh<Surface_mesh>(grid(10, 10, 1.0, [](double x, double y) { return std::sin(x) * y / 5; }));
  const auto isolated = mesh.add_vertex(Kernel::Point_3(50, 50, 50));
  auto s = mesh.add_property_map<Surface_mesh::Vertex_index, double>("v:s", -1.0).first;
  const auto range = ms::vertex_saliency_values(mesh, s);
  BOOST_TEST(s[isolated] == 0.0);
  for(auto v : vertices(mesh))
    BOOST_REQUIRE(std::isfinite(s[v]) && s[v] >= 0 && s[v] <= 1);
  BOOST_TEST(range.second > range.first);
}

BOOST_AUTO_TEST_CASE(bad_input_is_reported)
{
  Surface_mesh empty;
  auto s = empty.add_property_map<Surface_mesh::Vertex_index, double>("v:s", -1.0).first;
  const auto range = ms::vertex_saliency_values(empty, s);
  BOOST_TEST(range.first == 0.0);
  BOOST_TEST(range.second == 0.0);

  Surface_mesh quad;
  const auto a = quad.add_vertex({0, 0, 0}), b = quad.add_vertex({1, 0, 0}), c = quad.add_vertex({1, 1, 0}),
             d = quad.add_vertex({0, 1, 0});
  quad.add_face(a, b, c, d);
  auto q = quad.add_property_map<Surface_mesh::Vertex_index, double>("v:s", -1.0).first;
  BOOST_CHECK_EXCEPTION(ms::vertex_saliency_values(quad, q), std::invalid_argument, [](const std::invalid_argument& e) {
    return std::string(e.what()).find("not a triangle") != std::string::npos;
  });
  BOOST_TEST(q[a] == -1.0); // nothing written

  Surface_mesh mesh = to_mesh<Surface_mesh>(ms::make_icosphere(2));
  auto m = mesh.add_property_map<Surface_mesh::Vertex_index, double>("v:s", -1.0).first;
  BOOST_CHECK_THROW(ms::vertex_saliency_values(mesh, m, msp::number_of_rings(0)), std::invalid_argument);
  BOOST_CHECK_THROW(ms::vertex_saliency_values(mesh, m, msp::number_of_rings(-2)), std::invalid_argument);
  BOOST_CHECK_THROW(ms::vertex_saliency_values(mesh, m, msp::protrusion_weight(-0.5)), std::invalid_argument);
  BOOST_CHECK_THROW(ms::vertex_saliency_values(mesh, m, msp::protrusion_weight(0.0, msp::boundary_weight(0.0,
                                                    msp::part_size_weight(0.0)))), std::invalid_argument);
  BOOST_CHECK_THROW(ms::vertex_saliency_values(mesh, m, msp::boundary_weight(std::nan(""))), std::invalid_argument);
  mesh.point(*vertices(mesh).begin()) = Kernel::Point_3(std::nan(""), 0, 0);
  BOOST_CHECK_THROW(ms::vertex_saliency_values(mesh, m), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(parallel_values_equal_sequential_ones)
{
  // large enough (10,242 vertices) for the parallel path to split the work
  const auto mesh = to_mesh<Surface_mesh>(ms::make_default_shape());
  auto sequential = get(CGAL::dynamic_vertex_property_t<double>(), mesh);
  auto parallel = get(CGAL::dynamic_vertex_property_t<double>(), mesh);
  auto fallback = get(CGAL::dynamic_vertex_property_t<double>(), mesh);
  const auto r1 = ms::vertex_saliency_values<CGAL::Sequential_tag>(mesh, sequential);
  const auto r2 = ms::vertex_saliency_values<CGAL::Parallel_if_available_tag>(mesh, parallel);
#ifdef CGAL_LINKED_WITH_TBB
  ms::vertex_saliency_values<CGAL::Parallel_tag>(mesh, fallback);
#else
  ms::vertex_saliency_values<CGAL::Parallel_if_available_tag>(mesh, fallback);
#endif
  BOOST_TEST(r1.first == r2.first);
  BOOST_TEST(r1.second == r2.second);
  for(auto v : vertices(mesh))
  {
    BOOST_REQUIRE_EQUAL(get(sequential, v), get(parallel, v));
    BOOST_REQUIRE_EQUAL(get(sequential, v), get(fallback, v));
  }
}

// The mesh copy splits its loops over TBB's threads: every array must be the one of the
// sequential copy, on both mesh types (Polyhedron_3 through its dynamic index maps).
template <class Mesh>
void check_parallel_copy_equals_sequential_one()
{
  const auto mesh = to_mesh<Mesh>(ms::make_default_shape());
  const auto np = CGAL::parameters::default_values();
  const msi::Mesh_arrays sequential = msi::make_mesh_arrays(mesh, np, "test", false);
  const msi::Mesh_arrays parallel = msi::make_mesh_arrays(mesh, np, "test", true);
  BOOST_REQUIRE_GT(sequential.number_of_vertices, msi::minimum_parallel_size);
  BOOST_TEST(parallel.number_of_vertices == sequential.number_of_vertices);
  BOOST_TEST(parallel.number_of_faces == sequential.number_of_faces);
  BOOST_TEST(parallel.total_area == sequential.total_area);
  BOOST_TEST((parallel.points == sequential.points));
  BOOST_TEST((parallel.face_vertices == sequential.face_vertices));
  BOOST_TEST((parallel.face_neighbors == sequential.face_neighbors));
  BOOST_TEST((parallel.face_normals == sequential.face_normals));
  BOOST_TEST((parallel.face_areas == sequential.face_areas));
  BOOST_TEST((parallel.vertex_normals == sequential.vertex_normals));
  BOOST_TEST((parallel.vertex_neighbors.offsets == sequential.vertex_neighbors.offsets));
  BOOST_TEST((parallel.vertex_neighbors.items == sequential.vertex_neighbors.items));
  BOOST_TEST((parallel.vertex_faces.offsets == sequential.vertex_faces.offsets));
  BOOST_TEST((parallel.vertex_faces.items == sequential.vertex_faces.items));
}

BOOST_AUTO_TEST_CASE(parallel_mesh_copy_equals_sequential_one)
{
  check_parallel_copy_equals_sequential_one<Surface_mesh>();
  check_parallel_copy_equals_sequential_one<Polyhedron>();
}

// The factors too, on both mesh types, with 1 and 3 rings (the rings' workspaces are per thread).
template <class Mesh>
void check_parallel_factors_equal_sequential_ones()
{
  const auto mesh = to_mesh<Mesh>(ms::make_default_shape());
  for(int rings : {1, 3})
  {
    const Result sequential = saliency_of<CGAL::Sequential_tag>(mesh, msp::number_of_rings(rings));
    const Result parallel = saliency_of<CGAL::Parallel_if_available_tag>(mesh, msp::number_of_rings(rings));
    BOOST_TEST((parallel.saliency == sequential.saliency));
    BOOST_TEST((parallel.protrusion == sequential.protrusion));
    BOOST_TEST((parallel.boundary == sequential.boundary));
    BOOST_TEST((parallel.size == sequential.size));
  }
}

BOOST_AUTO_TEST_CASE(parallel_factors_equal_sequential_ones)
{
  check_parallel_factors_equal_sequential_ones<Surface_mesh>();
  check_parallel_factors_equal_sequential_ones<Polyhedron>();
}

// The parallel check of the coordinates names the first bad vertex, as the sequential one does.
BOOST_AUTO_TEST_CASE(parallel_mesh_copy_names_the_first_non_finite_vertex)
{
  Surface_mesh mesh = to_mesh<Surface_mesh>(ms::make_default_shape());
  mesh.point(Surface_mesh::Vertex_index(9000)) = Kernel::Point_3(0, std::nan(""), 0);
  mesh.point(Surface_mesh::Vertex_index(5000)) = Kernel::Point_3(0, 0, HUGE_VAL);
  for(bool parallel : {false, true})
  {
    try
    {
      msi::make_mesh_arrays(mesh, CGAL::parameters::default_values(), "test", parallel);
      BOOST_ERROR("no exception for a non-finite coordinate");
    }
    catch(const std::invalid_argument& e)
    {
      BOOST_TEST(std::string(e.what()).find("vertex 5000 has a coordinate that is not a finite number") !=
                 std::string::npos);
    }
  }
}

BOOST_AUTO_TEST_CASE(parallel_mesh_copy_reports_bad_input_like_the_sequential_one)
{
  // a quad among 10,000 triangles is found by the parallel face loop
  Surface_mesh mesh = to_mesh<Surface_mesh>(ms::make_default_shape());
  const auto h = halfedge(*faces(mesh).begin(), mesh);
  CGAL::Euler::join_face(h, mesh);
  mesh.collect_garbage();
  for(bool parallel : {false, true})
  {
    try
    {
      msi::make_mesh_arrays(mesh, CGAL::parameters::default_values(), "test", parallel);
      BOOST_ERROR("no exception for a quad");
    }
    catch(const std::invalid_argument& e)
    {
      BOOST_TEST(std::string(e.what()).find("not a triangle") != std::string::npos);
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()
