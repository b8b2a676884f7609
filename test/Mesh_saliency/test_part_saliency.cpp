#include <boost/test/unit_test.hpp>
#include <boost/mpl/list.hpp>

#include "test_meshes.h"

#include <CGAL/Mesh_saliency/Part_saliency.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/measure.h>

#include <random>
#include <set>

// One suite per file, named after the file: CTest runs it alone (--run_test=test_part_saliency).
BOOST_AUTO_TEST_SUITE(test_part_saliency)

using namespace test_meshes;
namespace ms = CGAL::Mesh_saliency;
namespace msp = CGAL::Mesh_saliency::parameters;
namespace PMP = CGAL::Polygon_mesh_processing;

// PD, RS (surface area only: effective_area_weight 1) and BS of a face set, from scratch.
template <class Mesh, class FaceSet>
std::array<double, 3> factors_from_scratch(const Mesh& mesh, const FaceSet& part)
{
  double area = 0;
  Kernel::Vector_3 vector_area(0, 0, 0);
  for(auto f : part)
  {
    const double a = PMP::face_area(f, mesh);
    area += a;
    vector_area = vector_area + a * PMP::compute_face_normal(f, mesh);
  }
  double sum = 0;
  int count = 0;
  for(auto f : part)
    for(auto h : halfedges_around_face(halfedge(f, mesh), mesh))
    {
      const auto g = face(opposite(h, mesh), mesh);
      if(g == boost::graph_traits<Mesh>::null_face() || part.count(g))
        continue;
      sum += 0.5 * (1 - PMP::compute_face_normal(f, mesh) * PMP::compute_face_normal(g, mesh));
      ++count;
    }
  const double pd = area > 0 ? 1 - std::sqrt(vector_area.squared_length()) / area : 0;
  return {pd, area / PMP::area(mesh), count ? sum / count : 0.0};
}

using Mesh_types = boost::mpl::list<Surface_mesh, Polyhedron>;

BOOST_AUTO_TEST_CASE_TEMPLATE(incremental_factors_match_recomputation, Mesh, Mesh_types)
{
  const Mesh mesh = to_mesh<Mesh>(ms::make_default_shape());
  using face_descriptor = typename boost::graph_traits<Mesh>::face_descriptor;
  std::vector<face_descriptor> all(faces(mesh).begin(), faces(mesh).end());

  ms::Part_saliency<Mesh> part(mesh, msp::effective_area_weight(1.0, msp::protrusion_weight(1.0)));
  std::set<face_descriptor> reference;
  std::mt19937 rng(7);
  // Grow and shrink a random region through face adjacency, so that the set has real
  // boundaries, then compare with the recomputation at checkpoints.
  std::vector<face_descriptor> frontier{all[0]};
  for(int step = 0; step < 4000; ++step)
  {
    const bool remove = !reference.empty() && rng() % 4 == 0;
    if(remove)
    {
      auto it = reference.begin();
      std::advance(it, rng() % reference.size());
      part.remove(*it);
      reference.erase(it);
    }
    else
    {
      face_descriptor f = frontier[rng() % frontier.size()];
      if(reference.count(f))
        f = all[rng() % all.size()];
      if(reference.count(f))
        continue;
      const double predicted = part.saliency_with(f);
      part.insert(f);
      BOOST_REQUIRE_CLOSE_FRACTION(part.saliency() + 1e-300, predicted + 1e-300, 1e-9);
      reference.insert(f);
      for(auto h : halfedges_around_face(halfedge(f, mesh), mesh))
        frontier.push_back(face(opposite(h, mesh), mesh));
    }
    if(step % 250 == 0)
    {
      const auto expected = factors_from_scratch(mesh, reference);
      BOOST_TEST_CONTEXT("step " << step << ", " << reference.size() << " faces")
      {
        BOOST_TEST(part.size() == reference.size());
        BOOST_TEST(part.protrusion_degree() == expected[0], boost::test_tools::tolerance(1e-9));
        BOOST_TEST(part.relative_size() == expected[1], boost::test_tools::tolerance(1e-9));
        BOOST_TEST(part.boundary_strength() == expected[2], boost::test_tools::tolerance(1e-9));
        // protrusion_weight 1 and the others at their defaults: the weights are divided by their sum
        BOOST_TEST(part.saliency() == (expected[0] + 0.3 * expected[2] + 0.2 * expected[1]) / 1.5,
                   boost::test_tools::tolerance(1e-9));
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(protrusion_of_known_patches)
{
  // flat patch: 0; closed surface: 1; hemisphere: close to 1/2
  const auto flat = to_mesh<Surface_mesh>(grid(6, 6, 1.0, [](double, double) { return 0.0; }));
  ms::Part_saliency<Surface_mesh> flat_part(flat);
  for(auto f : faces(flat)) flat_part.insert(f);
  BOOST_TEST(flat_part.protrusion_degree() == 0.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(flat_part.boundary_strength() == 0.0); // the border of an open mesh is no part boundary

  const auto sphere = to_mesh<Surface_mesh>(ms::make_icosphere(4));
  ms::Part_saliency<Surface_mesh> whole(sphere), upper(sphere);
  for(auto f : faces(sphere))
  {
    whole.insert(f);
    const auto h = halfedge(f, sphere);
    const double z = sphere.point(source(h, sphere)).z() + sphere.point(target(h, sphere)).z() +
                     sphere.point(target(next(h, sphere), sphere)).z();
    if(z > 0) upper.insert(f);
  }
  BOOST_TEST(whole.protrusion_degree() == 1.0, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(whole.relative_size() == 1.0, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(whole.boundary_strength() == 0.0);
  BOOST_TEST(upper.protrusion_degree() == 0.5, boost::test_tools::tolerance(0.02));
  BOOST_TEST(upper.relative_size() == 0.5, boost::test_tools::tolerance(0.03));
}

BOOST_AUTO_TEST_CASE(boundary_strength_across_sharp_crease_exceeds_smooth_bend)
{
  // Two strips bent by 90 degrees about the line x = 6: sharply, and over a width of 4.
  auto sharp = to_mesh<Surface_mesh>(grid(12, 6, 1.0, [](double x, double) { return std::max(0.0, x - 6); }));
  auto smooth = to_mesh<Surface_mesh>(grid(12, 6, 1.0, [](double x, double) {
    const double t = std::clamp((x - 4) / 4, 0.0, 1.0);
    return 4 * t * t / 2 + std::max(0.0, x - 8); // C1 blend of slope 0 into slope 1
  }));
  auto left_side_bs = [](const Surface_mesh& m) {
    ms::Part_saliency<Surface_mesh> part(m);
    for(auto f : faces(m))
    {
      const auto h = halfedge(f, m);
      const double x = (m.point(source(h, m)).x() + m.point(target(h, m)).x() +
                        m.point(target(next(h, m), m)).x()) / 3;
      if(x < 6) part.insert(f);
    }
    return part.boundary_strength();
  };
  const double bs_sharp = left_side_bs(sharp), bs_smooth = left_side_bs(smooth);
  BOOST_TEST(bs_sharp == (1 - std::cos(pi / 4)) / 2, boost::test_tools::tolerance(1e-9)); // 45 degree fold
  BOOST_TEST(bs_smooth < 0.5 * bs_sharp);
}

BOOST_AUTO_TEST_CASE(invalid_use_is_reported)
{
  const auto mesh = to_mesh<Surface_mesh>(ms::make_icosphere(1));
  ms::Part_saliency<Surface_mesh> part(mesh);
  const auto f = *faces(mesh).begin();
  BOOST_CHECK_THROW(part.remove(f), std::logic_error);
  part.insert(f);
  BOOST_CHECK_THROW(part.insert(f), std::logic_error);
  BOOST_CHECK_THROW(ms::Part_saliency<Surface_mesh>(mesh, msp::effective_area_weight(1.5)), std::invalid_argument);
  BOOST_CHECK_THROW(ms::Part_saliency<Surface_mesh>(mesh, msp::boundary_weight(-1.0)), std::invalid_argument);
}

BOOST_AUTO_TEST_SUITE_END()
