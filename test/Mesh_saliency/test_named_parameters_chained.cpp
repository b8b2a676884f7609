// The package's named parameters in CGAL's own tree (.ci/upstream_tree.sh): registered in
// CGAL/STL_Extension/internal/parameters_interface.h, they chain with '.' like CGAL's, from
// CGAL::parameters as well as from CGAL::Mesh_saliency::parameters, and mean the same as the
// repository's form (each parameter taking the ones it extends as a second argument).
// Built only when include/CGAL/Mesh_saliency/parameters.h is in that form.
#define BOOST_TEST_MODULE named_parameters_chained
// The repository's build links Boost.Test's compiled library (BOOST_TEST_DYN_LINK); CGAL's
// testsuite (test/Mesh_saliency/CMakeLists.txt of the CGAL branch, .ci/upstream_layout.sh)
// needs no compiled library: the framework is then compiled into this file, from Boost.Test's
// header-only form (the other files of the program include <boost/test/unit_test.hpp>).
#ifdef BOOST_TEST_DYN_LINK
#  include <boost/test/unit_test.hpp>
#else
#  include <boost/test/included/unit_test.hpp>
#endif

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/mesh_saliency.h>
#include <CGAL/saliency_segmentation.h>
#include <CGAL/Mesh_saliency/shapes.h>

#include <type_traits>
#include <vector>

static_assert(CGAL_MESH_SALIENCY_REGISTERED_NAMED_PARAMETERS == 1,
              "this test is for the package's form in CGAL's tree");
static_assert(std::is_same_v<CGAL::Mesh_saliency::internal_np::number_of_rings_t,
                             CGAL::internal_np::number_of_rings_t>,
              "the package reads CGAL's registered tags");

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using vertex_descriptor = boost::graph_traits<Mesh>::vertex_descriptor;
using face_descriptor = boost::graph_traits<Mesh>::face_descriptor;
namespace ms = CGAL::Mesh_saliency;
namespace msp = CGAL::Mesh_saliency::parameters;

namespace {

Mesh default_mesh()
{
  Mesh mesh;
  ms::copy_to_mesh(ms::make_default_shape(), mesh);
  return mesh;
}

template <class NamedParameters>
std::vector<double> saliency(const Mesh& mesh, const NamedParameters& np)
{
  auto map = get(CGAL::dynamic_vertex_property_t<double>(), mesh);
  ms::vertex_saliency_values(mesh, map, np);
  std::vector<double> values;
  for(vertex_descriptor v : vertices(mesh))
    values.push_back(get(map, v));
  return values;
}

template <class NamedParameters>
std::size_t segments(const Mesh& mesh, const NamedParameters& np)
{
  auto ids = get(CGAL::dynamic_face_property_t<std::size_t>(), mesh);
  return ms::segmentation_via_saliency_values(mesh, ids, np);
}

} // namespace

BOOST_AUTO_TEST_CASE(chained_parameters_mean_what_the_nested_ones_mean)
{
  const Mesh mesh = default_mesh();
  const std::vector<double> nested = saliency(
      mesh, msp::number_of_rings(2, msp::protrusion_weight(0.8, msp::boundary_weight(0.1, msp::part_size_weight(0.1)))));
  const std::vector<double> chained_cgal = saliency(
      mesh, CGAL::parameters::number_of_rings(2).protrusion_weight(0.8).boundary_weight(0.1).part_size_weight(0.1));
  const std::vector<double> chained_package = saliency(
      mesh, msp::number_of_rings(2).protrusion_weight(0.8).boundary_weight(0.1).part_size_weight(0.1));
  const std::vector<double> defaults = saliency(mesh, CGAL::parameters::default_values());
  BOOST_CHECK(chained_cgal == nested);
  BOOST_CHECK(chained_package == nested);
  BOOST_CHECK(chained_cgal != defaults); // the parameters are read, not ignored
}

BOOST_AUTO_TEST_CASE(chained_parameters_mix_with_cgal_ones)
{
  const Mesh mesh = default_mesh();
  const auto np = CGAL::parameters::vertex_point_map(get(CGAL::vertex_point, mesh))
                      .number_of_rings(4)
                      .geom_traits(Kernel())
                      .convex_protrusion_only(false);
  BOOST_CHECK(saliency(mesh, np) == saliency(mesh, msp::number_of_rings(4, msp::convex_protrusion_only(false))));
  // A target count is honoured through the chained form too.
  BOOST_CHECK_EQUAL(segments(mesh, CGAL::parameters::number_of_segments(2).saliency_threshold(0.1)),
                    segments(mesh, msp::number_of_segments(2, msp::saliency_threshold(0.1))));
  BOOST_CHECK_LE(segments(mesh, CGAL::parameters::number_of_segments(2)), 2u);
}
