// A program of an outside project: vertex saliency and segmentation on a Surface_mesh and on a
// plain Polyhedron_3 (no ids, dynamic property maps), through the installed package. Checks
// that both mesh types give the same segmentation of the same mesh, that the parallel
// saliency equals the sequential one, and that TBB is used exactly when the package config
// said so.
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/mesh_saliency.h>
#include <CGAL/saliency_segmentation.h>
#include <CGAL/Mesh_saliency/shapes.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <vector>

// A kernel other than the Epick of the package's own tests and examples: the package is generic
// over the kernel, and Simple_cartesian's header parses in about half of Epick's time (this test
// compiles without a precompiled header, and was most of the test suite's time).
using Kernel = CGAL::Simple_cartesian<double>;
using Surface_mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Polyhedron = CGAL::Polyhedron_3<Kernel>;
namespace ms = CGAL::Mesh_saliency;

int failures = 0;
void check(bool ok, const char* what)
{
  if(!ok)
  {
    std::cerr << "FAILED: " << what << "\n";
    ++failures;
  }
}

// Saliency (sequential and parallel) and segmentation; the segment id of every face, in face order.
template <class Mesh>
std::vector<std::size_t> run(const Mesh& mesh, const char* name)
{
  auto saliency = get(CGAL::dynamic_vertex_property_t<double>(), mesh);
  auto parallel = get(CGAL::dynamic_vertex_property_t<double>(), mesh);
  auto segment_ids = get(CGAL::dynamic_face_property_t<std::size_t>(), mesh);

  const auto [lo, hi] = ms::vertex_saliency_values(mesh, saliency);
  ms::vertex_saliency_values<CGAL::Parallel_if_available_tag>(mesh, parallel);
  check(0.0 <= lo && lo < hi && hi <= 1.0, "the saliency lies in [0, 1] and is not constant");
  bool same = true, within = true;
  for(auto v : vertices(mesh))
  {
    same = same && get(saliency, v) == get(parallel, v);
    within = within && lo <= get(saliency, v) && get(saliency, v) <= hi;
  }
  check(within, "the values lie between the minimum and maximum returned");
  check(same, "the parallel saliency equals the sequential one");

  const std::size_t n = ms::segmentation_from_saliency_values(mesh, saliency, segment_ids);
  std::vector<std::size_t> ids;
  for(auto f : faces(mesh))
    ids.push_back(get(segment_ids, f));
  bool in_range = true;
  for(std::size_t id : ids)
    in_range = in_range && id < n;
  check(n >= 2 && in_range, "a body with a head, arms and legs has several segments, ids in [0, n)");
  std::cout << name << ": " << num_vertices(mesh) << " vertices, " << n << " segments\n";
  return ids;
}

int main()
{
  const ms::Generated_shape shape = ms::make_default_shape();
  Surface_mesh sm;
  ms::copy_to_mesh(shape, sm);
  Polyhedron poly;
  ms::copy_to_mesh(shape, poly); // the same vertices and faces, in the same order

  const std::vector<std::size_t> a = run(sm, "Surface_mesh");
  const std::vector<std::size_t> b = run(poly, "Polyhedron_3");
  check(a == b, "Surface_mesh and Polyhedron_3 give the same segmentation");

#if defined(CGAL_LINKED_WITH_TBB)
  const bool tbb = true;
#else
  const bool tbb = false;
#endif
#ifdef EXPECT_TBB // set by the install test; a copy of this program builds without it
  check(tbb == bool(EXPECT_TBB), "TBB is linked exactly when Mesh_saliencyConfig.cmake found it");
#endif
  std::cout << "TBB: " << (tbb ? "yes" : "no") << "\n";
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
