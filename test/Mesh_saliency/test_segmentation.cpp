#include <boost/test/unit_test.hpp>
#include <boost/mpl/list.hpp>

#include "test_meshes.h"

#include <CGAL/saliency_segmentation.h>
#include <CGAL/Mesh_saliency/evaluation.h>
#include <CGAL/Mesh_saliency/internal/boundary_graph_cut.h>
#include <CGAL/Mesh_saliency/internal/flow_network.h>
#include <CGAL/Mesh_saliency/internal/opposite_features.h>
#include <CGAL/Mesh_saliency/internal/region_growing.h>
#include <CGAL/Mesh_saliency/internal/salient_features.h>
#include <CGAL/Mesh_saliency/internal/segmentation_steps.h>

#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <boost/property_map/property_map.hpp>
#include <boost/range/iterator_range.hpp>

#include <algorithm>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <tuple>

// One suite per file, named after the file: CTest runs it alone (--run_test=test_segmentation).
BOOST_AUTO_TEST_SUITE(test_segmentation)

using namespace test_meshes;
namespace ms = CGAL::Mesh_saliency;
namespace msp = CGAL::Mesh_saliency::parameters;
namespace msi = CGAL::Mesh_saliency::internal;

// Segment ids in face creation order.
template <class Mesh, class NP = CGAL::parameters::Default_named_parameters, class Tag = CGAL::Sequential_tag>
std::vector<std::size_t> segment(const Mesh& mesh, std::size_t& count, const NP& np = NP(), Tag = Tag())
{
  using face_descriptor = typename boost::graph_traits<Mesh>::face_descriptor;
  std::map<face_descriptor, std::size_t> ids;
  count = ms::segmentation_via_saliency_values<Tag>(mesh, boost::make_assoc_property_map(ids), np);
  std::vector<std::size_t> out;
  for(auto f : faces(mesh)) out.push_back(ids.at(f));
  return out;
}

// Every face has an id below count, every id is used, and every segment is edge-connected.
template <class Mesh>
void check_valid_segmentation(const Mesh& mesh, const std::vector<std::size_t>& ids, std::size_t count)
{
  const msi::Mesh_arrays arrays = msi::make_mesh_arrays(mesh, CGAL::parameters::default_values(), "test");
  const msi::Dual_graph graph = msi::make_dual_graph(arrays);
  BOOST_REQUIRE_EQUAL(ids.size(), arrays.number_of_faces);
  std::set<std::size_t> used(ids.begin(), ids.end());
  BOOST_REQUIRE_EQUAL(used.size(), count);
  for(std::size_t id : ids) BOOST_REQUIRE_LT(id, count);
  msi::Face_workspace workspace(arrays.number_of_faces);
  for(std::size_t s = 0; s < count; ++s)
  {
    const auto pieces = msi::face_components(graph, arrays, [&](msi::Index f) { return ids[f] == s; }, workspace);
    BOOST_REQUIRE_EQUAL(pieces.size(), 1u);
  }
}

// The segment holding most of the faces of the shape's part `limb` holds more than 90 % of
// them, and other faces amounting to less than `extra` times the limb's. Returns that segment.
template <class Id>
Id check_limb_is_a_segment(const std::vector<Id>& ids, const Shape& shape, std::size_t limb, double extra)
{
  std::map<Id, std::size_t> overlap, size_of;
  std::size_t limb_size = 0;
  for(std::size_t f = 0; f < ids.size(); ++f)
  {
    ++size_of[ids[f]];
    if(shape.part_of_triangle[f] == limb) { ++overlap[ids[f]]; ++limb_size; }
  }
  BOOST_TEST_REQUIRE(limb_size > 0u);
  const auto best = std::max_element(overlap.begin(), overlap.end(),
                                     [](const auto& x, const auto& y) { return x.second < y.second; });
  BOOST_TEST_CONTEXT("limb " << limb)
  {
    BOOST_TEST(double(best->second) / limb_size > 0.9);
    BOOST_TEST(double(size_of[best->first] - best->second) / limb_size < extra);
  }
  return best->first;
}

const std::vector<ms::Limb> four_limbs = {{{1, 1, 1}, 0.3, 1.2}, {{1, -1, -1}, 0.3, 1.0},
                                          {{-1, 1, -1}, 0.3, 1.1}, {{-1, -1, 1}, 0.3, 0.9}};

void check_limbs_are_segmented(ms::Segmentation_variant variant, unsigned subdivisions = 5)
{
  const Shape shape = ms::make_limbed_sphere(subdivisions, four_limbs);
  const auto mesh = to_mesh<Surface_mesh>(shape);
  std::size_t count = 0;
  const auto ids = segment(mesh, count, msp::segmentation_variant(variant));
  check_valid_segmentation(mesh, ids, count);
  BOOST_TEST(count == 5u);
  // cuts near the concave creases: cut discrepancy against the known parts, in units of the
  // mean radius of the shape
  const auto cd = ms::cut_discrepancy(mesh, ids, shape.part_of_triangle);
  BOOST_REQUIRE(cd.has_value());
  BOOST_TEST_MESSAGE("cut discrepancy to the known parts: " << *cd);
  BOOST_TEST(*cd < 0.02);
  BOOST_TEST(ms::rand_index(mesh, ids, shape.part_of_triangle).error < 0.02);
}

BOOST_AUTO_TEST_CASE(body_with_limbs_gives_one_segment_per_limb_and_the_body)
{
  check_limbs_are_segmented(ms::Segmentation_variant::MINIMA_RULE);
}

// The automatic fuzzy region is sized to the shape, not counted in face rings: 4 times
// coarser and 4 times finer samplings of the same shape (5,120 and 81,920 faces) give the
// same parts.
BOOST_AUTO_TEST_CASE(the_result_does_not_depend_on_the_sampling_density)
{
  check_limbs_are_segmented(ms::Segmentation_variant::MINIMA_RULE, 4);
  check_limbs_are_segmented(ms::Segmentation_variant::MINIMA_RULE, 6);
}

// The shape with every vertex moved along its normal by a Gaussian of `sigma` mean edge lengths
// (a scan's noise; the faces, and so the known parts, are unchanged).
Shape with_normal_noise(const Shape& shape, double sigma, unsigned seed)
{
  const msi::Mesh_arrays arrays = msi::make_mesh_arrays(to_mesh<Surface_mesh>(shape), CGAL::parameters::default_values(), "test");
  double edge_sum = 0;
  for(const auto& t : shape.triangles)
    for(int j = 0; j < 3; ++j) edge_sum += msi::distance(arrays.points[t[j]], arrays.points[t[(j + 1) % 3]]);
  const double deviation = sigma * edge_sum / double(3 * shape.triangles.size());
  std::mt19937 random(seed);
  std::normal_distribution<double> gaussian(0.0, deviation);
  Shape noisy = shape;
  for(std::size_t v = 0; v < noisy.points.size(); ++v)
  {
    const double offset = gaussian(random);
    for(int c = 0; c < 3; ++c) noisy.points[v][c] += offset * arrays.vertex_normals[v][c];
  }
  return noisy;
}

// Noise of 0.2 edge lengths along the normals: the segmentation finds it (three Taubin pairs
// take most of the roughness away, which they do not on the clean shape), segments a smoothed
// copy and still gives the body and the four limbs. Without the noise handling the same noisy
// shape comes back in more pieces, the failure this guards against.
BOOST_AUTO_TEST_CASE(normal_noise_is_smoothed_away_and_the_parts_stay)
{
  const Shape clean = ms::make_limbed_sphere(5, four_limbs);
  const Shape noisy = with_normal_noise(clean, 0.2, 7);
  const msi::Noise_settings noise;
  msi::Mesh_arrays smoothed;
  const auto clean_arrays = msi::make_mesh_arrays(to_mesh<Surface_mesh>(clean), CGAL::parameters::default_values(), "test");
  const auto noisy_arrays = msi::make_mesh_arrays(to_mesh<Surface_mesh>(noisy), CGAL::parameters::default_values(), "test");
  BOOST_TEST(msi::smooth_noisy_mesh(clean_arrays, noise, smoothed) == 0u);
  BOOST_TEST(smoothed.number_of_faces == 0u);
  const unsigned pairs = msi::smooth_noisy_mesh(noisy_arrays, noise, smoothed);
  BOOST_TEST(pairs >= 6u);
  BOOST_TEST(pairs <= unsigned(noise.smoothing_factor * noise.maximum_iterations) + 3u);
  BOOST_TEST(smoothed.number_of_faces == noisy_arrays.number_of_faces);
  // the copy has the input's connectivity, and normals and areas of its own moved points
  BOOST_TEST(smoothed.number_of_vertices == noisy_arrays.number_of_vertices);
  BOOST_TEST((smoothed.face_vertices == noisy_arrays.face_vertices));
  BOOST_TEST((smoothed.face_neighbors == noisy_arrays.face_neighbors));
  for(const auto& [copied, input] : {std::make_pair(&smoothed.vertex_neighbors, &noisy_arrays.vertex_neighbors),
                                     std::make_pair(&smoothed.vertex_faces, &noisy_arrays.vertex_faces)})
  {
    BOOST_TEST((copied->offsets == input->offsets));
    BOOST_TEST((copied->items == input->items));
  }
  BOOST_TEST(!(smoothed.points == noisy_arrays.points));
  using msi::operator-;
  double area_sum = 0;
  for(std::size_t f = 0; f < smoothed.number_of_faces; ++f)
  {
    const auto& fv = smoothed.face_vertices[f];
    const auto& p = smoothed.points;
    const msi::Vec3 nd = msi::cross(p[fv[1]] - p[fv[0]], p[fv[2]] - p[fv[0]]);
    BOOST_TEST(smoothed.face_areas[f] == 0.5 * std::sqrt(msi::dot(nd, nd)), boost::test_tools::tolerance(1e-12));
    BOOST_TEST(msi::dot(smoothed.face_normals[f], nd) > 0);
    area_sum += smoothed.face_areas[f];
  }
  BOOST_TEST(smoothed.total_area == area_sum, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(smoothed.vertex_normals.size() == smoothed.number_of_vertices);
  BOOST_TEST(smoothed.orientation == noisy_arrays.orientation);
  msi::Mesh_arrays smoothed_in_parallel; // the parallel passes move the vertices to the same points
  BOOST_TEST(msi::smooth_noisy_mesh(noisy_arrays, noise, smoothed_in_parallel, true) == pairs);
  BOOST_TEST((smoothed_in_parallel.points == smoothed.points));
  BOOST_TEST(smoothed_in_parallel.face_areas == smoothed.face_areas, boost::test_tools::per_element());
  BOOST_TEST(smoothed_in_parallel.total_area == smoothed.total_area);

  for(const Shape* shape : {&clean, &noisy})
  {
    const auto mesh = to_mesh<Surface_mesh>(*shape);
    std::size_t count = 0;
    const auto ids = segment(mesh, count);
    check_valid_segmentation(mesh, ids, count);
    BOOST_TEST_CONTEXT((shape == &clean ? "clean" : "noisy"))
    {
      BOOST_TEST(count == 5u);
      BOOST_TEST(ms::rand_index(mesh, ids, shape->part_of_triangle).error < 0.03);
    }
  }

  msi::Segmentation_settings unhandled;
  unhandled.noise.detection = std::numeric_limits<double>::infinity();
  msi::Vertex_factors factors;
  const std::vector<double> saliency = msi::compute_vertex_saliency(noisy_arrays, unhandled.saliency, factors);
  std::vector<msi::Index> segment_of;
  BOOST_TEST(msi::segment_mesh(noisy_arrays, saliency, unhandled, segment_of) > 5u);
}

// A tube sampled by six edges around is curved at the scale of its edges: three Taubin pairs
// take its roughness down as they take noise's (they shrink it), but neighbouring vertices are
// offset alike, where noise offsets each on its own. The noise step leaves the tube alone (the
// drop test alone would smooth it), and still finds the noise of a noisy shape, also by the
// correlation alone.
BOOST_AUTO_TEST_CASE(curvature_at_the_scale_of_the_edges_is_not_noise)
{
  const msi::Noise_settings noise;
  msi::Noise_settings drop_only = noise;
  drop_only.curvature_correlation = 1;
  drop_only.noise_correlation = -1;
  msi::Mesh_arrays smoothed;
  const auto tube = msi::make_mesh_arrays(to_mesh<Surface_mesh>(capsule(0.2, 3.0, 6, 2, 8)), CGAL::parameters::default_values(), "test");
  const std::vector<char> no_border(tube.number_of_vertices, 0);
  msi::Moved_geometry probed;
  probed.points = tube.points;
  msi::taubin_smoothing(tube, probed, 3, no_border, false); // the probe's pairs are uniform
  const double before = msi::roughness(tube, tube.points, tube.vertex_normals, no_border);
  const double after = msi::roughness(tube, probed.points, probed.vertex_normals, no_border);
  const double tube_correlation = msi::offset_correlation(tube, tube.points, tube.vertex_normals, no_border);
  const auto noisy = msi::make_mesh_arrays(to_mesh<Surface_mesh>(with_normal_noise(ms::make_limbed_sphere(5, four_limbs), 0.2, 7)),
                                           CGAL::parameters::default_values(), "test");
  const double noisy_correlation =
      msi::offset_correlation(noisy, noisy.points, noisy.vertex_normals, std::vector<char>(noisy.number_of_vertices, 0));
  BOOST_TEST_MESSAGE("tube: roughness " << before << " -> " << after << ", offset correlation " << tube_correlation
                     << "; noisy shape: offset correlation " << noisy_correlation);
  BOOST_TEST(before > noise.roughness);
  BOOST_TEST(before - after > noise.detection);
  BOOST_TEST(tube_correlation > 0.9);
  BOOST_TEST(tube_correlation <= 1.0);
  BOOST_TEST(msi::smooth_noisy_mesh(tube, drop_only, smoothed) > 0u);
  BOOST_TEST(msi::smooth_noisy_mesh(tube, noise, smoothed) == 0u);
  BOOST_TEST(noisy_correlation < 0.3);
  BOOST_TEST(noisy_correlation >= -1.0);
  BOOST_TEST(msi::smooth_noisy_mesh(noisy, noise, smoothed) > 0u);
  // where no drop would be large enough, the correlation alone finds the noise, and not the tube
  msi::Noise_settings correlation_only = noise;
  correlation_only.detection = 1.0;
  BOOST_TEST(msi::smooth_noisy_mesh(noisy, correlation_only, smoothed) > 0u);
  BOOST_TEST(msi::smooth_noisy_mesh(tube, correlation_only, smoothed) == 0u);
  correlation_only.noise_correlation = -1;
  BOOST_TEST(msi::smooth_noisy_mesh(noisy, correlation_only, smoothed) == 0u);

  msi::Segmentation_settings invalid;
  for(double value : {1.5, -2.0, std::numeric_limits<double>::quiet_NaN()})
  {
    invalid.noise.curvature_correlation = value;
    BOOST_CHECK_THROW(invalid.check("test"), std::invalid_argument);
    invalid.noise = msi::Noise_settings();
    invalid.noise.noise_correlation = value;
    BOOST_CHECK_THROW(invalid.check("test"), std::invalid_argument);
    invalid.noise = msi::Noise_settings();
  }
}

// A tube of slivers (120 edges around, rows 50 times as far apart) with noise of 0.2 mean edge
// lengths along the normals. Taubin pairs with the uniform umbrella pull each vertex towards its
// far neighbours, along the surface: on a mesh of slivers, by about the noise's size, which moves
// the creases a segmentation cuts at. The scale-dependent umbrella keeps to the near neighbours:
// its vertices move a quarter as far along the surface. Both take noise off the tube, the uniform
// one more (it averages over the far rows as well).
BOOST_AUTO_TEST_CASE(the_scale_dependent_umbrella_keeps_vertices_in_place_on_slivers)
{
  const double radius = 0.1, length = 2.0;
  const auto noisy = msi::make_mesh_arrays(to_mesh<Surface_mesh>(with_normal_noise(capsule(radius, length, 120, 8, 4), 0.2, 11)),
                                           CGAL::parameters::default_values(), "test");
  const std::vector<char> no_border(noisy.number_of_vertices, 0);
  // mean distance of the tube's vertices (the caps left out) to the cylinder
  const auto error = [&](const msi::Array<msi::Vec3>& points) {
    double sum = 0;
    std::size_t count = 0;
    for(const msi::Vec3& p : points)
      if(p[2] > 0.1 * length && p[2] < 0.9 * length)
      {
        sum += std::fabs(std::hypot(p[0], p[1]) - radius);
        ++count;
      }
    return sum / double(count);
  };
  double errors[2], drifts[2];
  for(bool scale_dependent : {false, true})
  {
    msi::Moved_geometry moved;
    moved.points = noisy.points;
    msi::taubin_smoothing(noisy, moved, 10, no_border, scale_dependent);
    errors[scale_dependent] = error(moved.points);
    // mean length of the vertices' moves across their normals
    double drift = 0;
    for(std::size_t v = 0; v < noisy.number_of_vertices; ++v)
    {
      using msi::operator-;
      const msi::Vec3 move = moved.points[v] - noisy.points[v];
      const double along_normal = msi::dot(move, noisy.vertex_normals[v]);
      drift += std::sqrt((std::max)(0.0, msi::dot(move, move) - along_normal * along_normal));
    }
    drifts[scale_dependent] = drift / double(noisy.number_of_vertices);
  }
  BOOST_TEST_MESSAGE("tube of slivers, uniform / scale-dependent umbrella: move along the surface " << drifts[0] << " / "
                     << drifts[1] << ", distance to the cylinder " << errors[0] << " / " << errors[1] << " (noisy "
                     << error(noisy.points) << ")");
  BOOST_TEST(drifts[1] < 0.35 * drifts[0]);
  BOOST_TEST(errors[1] < 0.8 * error(noisy.points));
  BOOST_TEST(errors[0] < 0.7 * error(noisy.points));

  // a neighbour on the vertex's point has a finite weight: the mean stays near the vertex
  msi::Array<msi::Vec3> collapsed = noisy.points;
  const msi::Index v = noisy.vertex_neighbors.items[noisy.vertex_neighbors.begin(5)];
  collapsed[5] = collapsed[v];
  const msi::Vec3 mean = msi::scale_dependent_neighbour_mean(noisy, collapsed, 5);
  BOOST_TEST(std::isfinite(mean[0] + mean[1] + mean[2]));
  BOOST_TEST(msi::distance(mean, collapsed[5]) < 1e-3 * radius);
}

// The same tube of slivers with mild noise, 0.05 mean edge lengths: 0.13 of the sampling's
// length, since the body's long sides are 100 times the short ones and the mean edge length is
// 2.6 times the side of the equilateral triangle of the mean face area. Its roughness for the
// mean edge length is below the noise step's first test; for 1.2 times the sampling's length
// (Noise_settings::sampling_ratio) it is above, and the noise is found. The clean tube is not
// noisy at either scale.
BOOST_AUTO_TEST_CASE(noise_on_slivers_is_found_at_the_sampling_scale)
{
  const Shape tube = capsule(0.1, 2.0, 120, 8, 4);
  const auto clean = msi::make_mesh_arrays(to_mesh<Surface_mesh>(tube), CGAL::parameters::default_values(), "test");
  const auto noisy = msi::make_mesh_arrays(to_mesh<Surface_mesh>(with_normal_noise(tube, 0.05, 11)),
                                           CGAL::parameters::default_values(), "test");
  double edge_sum = 0;
  for(const auto& t : tube.triangles)
    for(int j = 0; j < 3; ++j) edge_sum += msi::distance(noisy.points[t[j]], noisy.points[t[(j + 1) % 3]]);
  const double mean_edge = edge_sum / double(3 * tube.triangles.size());
  const double sampling = msi::sampling_length(2 * noisy.total_area, noisy.number_of_faces);
  BOOST_TEST(mean_edge > 2.5 * sampling);
  // equilateral triangles: the sampling's length is their side
  BOOST_TEST(msi::sampling_length(2 * 3 * std::sqrt(3.0) / 4, 3) == 1.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(msi::sampling_length(0, 0) == 0.0);

  const std::vector<char> no_border(noisy.number_of_vertices, 0);
  const double for_edges = msi::roughness(noisy, noisy.points, noisy.vertex_normals, no_border);
  msi::Noise_settings noise, edge_scale;
  edge_scale.sampling_ratio = std::numeric_limits<double>::infinity();
  const double cap = msi::sampling_cap(noise, noisy.face_areas);
  BOOST_TEST(cap == noise.sampling_ratio * sampling, boost::test_tools::tolerance(1e-12));
  const double for_sampling = msi::roughness(noisy, noisy.points, noisy.vertex_normals, no_border, cap);
  BOOST_TEST_MESSAGE("noisy tube of slivers: roughness " << for_edges << " for the mean edge, " << for_sampling
                     << " for " << noise.sampling_ratio << " times the sampling's length");
  BOOST_TEST(for_sampling == for_edges * mean_edge / (noise.sampling_ratio * sampling), boost::test_tools::tolerance(1e-9));
  BOOST_TEST(for_edges < noise.roughness);
  BOOST_TEST(for_sampling > noise.roughness);
  // faces of no area sample nothing: the mean edge's scale
  BOOST_TEST(msi::sampling_cap(noise, msi::Array<double>(noisy.number_of_faces, 0.0)) ==
             std::numeric_limits<double>::infinity());
  BOOST_TEST(msi::sampling_cap(edge_scale, noisy.face_areas) == std::numeric_limits<double>::infinity());
  msi::Mesh_arrays smoothed;
  BOOST_TEST(msi::smooth_noisy_mesh(noisy, edge_scale, smoothed) == 0u);
  BOOST_TEST(msi::smooth_noisy_mesh(noisy, noise, smoothed) > 0u);
  BOOST_TEST(msi::smooth_noisy_mesh(clean, noise, smoothed) == 0u);
  BOOST_TEST(msi::smooth_noisy_mesh(clean, edge_scale, smoothed) == 0u);
  for(double ratio : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN()})
  {
    msi::Segmentation_settings invalid;
    invalid.noise.sampling_ratio = ratio;
    BOOST_CHECK_THROW(invalid.check("test"), std::invalid_argument);
  }
  msi::Segmentation_settings edge_only;
  edge_only.noise = edge_scale;
  BOOST_CHECK_NO_THROW(edge_only.check("test"));
}

// A fuzzy region deeper than maximum_band_depth is cut coarse to fine: with that depth at 4
// rings, on a mesh whose region is about 18 rings deep, the limbs are still cut at their creases.
BOOST_AUTO_TEST_CASE(a_deep_fuzzy_region_is_cut_coarse_to_fine)
{
  const Shape shape = ms::make_limbed_sphere(5, four_limbs);
  const auto mesh = to_mesh<Surface_mesh>(shape);
  const msi::Mesh_arrays arrays = msi::make_mesh_arrays(mesh, CGAL::parameters::default_values(), "test");
  msi::Segmentation_settings settings;
  msi::Vertex_factors factors;
  const std::vector<double> saliency = msi::compute_vertex_saliency(arrays, settings.saliency, factors);
  BOOST_REQUIRE_GT(msi::automatic_fuzzy_region_depth(arrays, settings.fuzzy_region_width), 12u);
  settings.maximum_band_depth = 4;
  std::vector<msi::Index> segment_of;
  const std::size_t count = msi::segment_mesh(arrays, saliency, settings, segment_of);
  BOOST_TEST(count == 5u);
  const std::vector<std::size_t> ids(segment_of.begin(), segment_of.end());
  check_valid_segmentation(mesh, ids, count);
  const auto cd = ms::cut_discrepancy(mesh, ids, shape.part_of_triangle);
  BOOST_REQUIRE(cd.has_value());
  BOOST_TEST(*cd < 0.02);
  settings.maximum_band_depth = 0;
  BOOST_CHECK_THROW(settings.check("test"), std::invalid_argument);
}

// The limbed sphere of pipeline_scaling, at 20,480 faces, cut coarse to fine with 16-ring
// bands (as a fine mesh is): with the remainder boundary test on a clean mesh
// (remainder_crease_ratio 0.5; by default it is only on for noisy meshes) the body is one
// segment. Without it, parts grown on the smooth body are kept as chunks whose boundaries with
// each other are each short for one of them, which the merging keeps (9 segments here, 10 at
// 1.31M faces with the defaults: the open defect of benchmark/README.md).
BOOST_AUTO_TEST_CASE(a_smooth_body_cut_coarse_to_fine_stays_one_segment)
{
  const Shape shape = ms::make_limbed_sphere(5, {{{0, 1, 0}, 0.45, 0.55}, {{1, 0.25, 0}, 0.3, 1.1},
                                                 {{-1, 0.25, 0.1}, 0.3, 1.0}, {{0.45, -1, 0}, 0.35, 1.3},
                                                 {{-0.45, -1, -0.1}, 0.35, 1.2}});
  const auto mesh = to_mesh<Surface_mesh>(shape);
  const msi::Mesh_arrays arrays = msi::make_mesh_arrays(mesh, CGAL::parameters::default_values(), "test");
  msi::Segmentation_settings settings;
  msi::Vertex_factors factors;
  const std::vector<double> saliency = msi::compute_vertex_saliency(arrays, settings.saliency, factors);
  settings.maximum_band_depth = 16;
  settings.remainder_crease_ratio = 0.5;
  BOOST_REQUIRE_GT(msi::automatic_fuzzy_region_depth(arrays, settings.fuzzy_region_width), 16u);
  std::vector<msi::Index> segment_of;
  BOOST_TEST(msi::segment_mesh(arrays, saliency, settings, segment_of) == 6u);
  const std::vector<std::size_t> ids(segment_of.begin(), segment_of.end());
  BOOST_TEST(ms::rand_index(mesh, ids, shape.part_of_triangle).error < 0.02);
  settings.remainder_crease_ratio = 0;
  BOOST_TEST(msi::segment_mesh(arrays, saliency, settings, segment_of) > 6u);
}

// A part is set apart from the remainder by its crease, or by a short boundary; a cap of the
// smooth body is not, even where it borders a limb taken before.
BOOST_AUTO_TEST_CASE(the_remainder_boundary_test_tells_a_limb_from_a_piece_of_the_body)
{
  const Shape shape = ms::make_limbed_sphere(4, {{{0, 0, 1}, 0.4, 1.0}});
  const msi::Mesh_arrays arrays =
      msi::make_mesh_arrays(to_mesh<Surface_mesh>(shape), CGAL::parameters::default_values(), "test");
  const msi::Segmentation_settings defaults;
  msi::Remainder_boundary_test test(arrays, msi::mean_concavity(arrays), defaults.concavity_threshold,
                                    0.5 * defaults.crease_fraction, 0.0,
                                    defaults.protrusion_ratio);
  std::vector<msi::Index> limb, cap_at_limb, cap_far;
  for(std::size_t f = 0; f < arrays.number_of_faces; ++f)
  {
    const double z = shape.points[shape.triangles[f][0]][2];
    if(shape.part_of_triangle[f] == 1) limb.push_back(msi::Index(f));
    else if(z > 0.6) cap_at_limb.push_back(msi::Index(f)); // a ring around the limb's base
    else if(z < -0.6) cap_far.push_back(msi::Index(f));
  }
  BOOST_REQUIRE(!limb.empty() && !cap_at_limb.empty() && !cap_far.empty());
  std::vector<msi::Index> segment_of(arrays.number_of_faces, msi::no_index);
  BOOST_TEST(test.sets_apart(limb, segment_of));
  BOOST_TEST(!test.sets_apart(cap_far, segment_of));
  // the ring's inner boundary is the limb's crease: it counts while the limb is in the
  // remainder, and no longer once the limb is a segment
  BOOST_TEST(test.sets_apart(cap_at_limb, segment_of));
  for(msi::Index f : limb) segment_of[f] = 0;
  BOOST_TEST(!test.sets_apart(cap_at_limb, segment_of));
  msi::Remainder_boundary_test off(arrays, msi::mean_concavity(arrays), defaults.concavity_threshold, 0.0, 0.0,
                                   defaults.protrusion_ratio);
  BOOST_TEST(off.sets_apart(cap_far, segment_of));
  msi::Segmentation_settings invalid;
  invalid.remainder_crease_ratio = -0.5;
  BOOST_CHECK_THROW(invalid.check("test"), std::invalid_argument);
  invalid = defaults;
  invalid.noise.remainder_crease_ratio = std::numeric_limits<double>::quiet_NaN();
  BOOST_CHECK_THROW(invalid.check("test"), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(automatic_fuzzy_region_depth_follows_the_sampling)
{
  const msi::Mesh_arrays coarse = msi::make_mesh_arrays(to_mesh<Surface_mesh>(ms::make_icosphere(4)),
                                                        CGAL::parameters::default_values(), "test");
  const msi::Mesh_arrays fine = msi::make_mesh_arrays(to_mesh<Surface_mesh>(ms::make_icosphere(6)),
                                                      CGAL::parameters::default_values(), "test");
  const unsigned coarse_depth = msi::automatic_fuzzy_region_depth(coarse, 0.2);
  const unsigned fine_depth = msi::automatic_fuzzy_region_depth(fine, 0.2);
  // 16 times the faces, edges a quarter as long: 4 times the rings, to rounding
  BOOST_TEST(std::abs(double(fine_depth) - 4.0 * coarse_depth) <= 4.0);
  // 0.2 sqrt(4 pi) / (mean edge of an icosphere of 5,120 faces, about 0.075): about 9 rings
  BOOST_TEST(coarse_depth >= 8u);
  BOOST_TEST(coarse_depth <= 11u);
  // never fewer than 8 rings
  const msi::Mesh_arrays coarsest = msi::make_mesh_arrays(to_mesh<Surface_mesh>(ms::make_icosphere(1)),
                                                          CGAL::parameters::default_values(), "test");
  BOOST_TEST(msi::automatic_fuzzy_region_depth(coarsest, 0.2) == 8u);
  BOOST_TEST(msi::automatic_fuzzy_region_depth(msi::Mesh_arrays{}, 0.2) == 8u);
}

BOOST_AUTO_TEST_CASE(the_paper_variant_finds_every_limb)
{
  // Without the minima rule's merging the body may stay in pieces, but every limb is a segment.
  const Shape shape = ms::make_limbed_sphere(5, four_limbs);
  const auto mesh = to_mesh<Surface_mesh>(shape);
  std::size_t count = 0;
  const auto ids = segment(mesh, count, msp::segmentation_variant(ms::Segmentation_variant::PAPER));
  check_valid_segmentation(mesh, ids, count);
  BOOST_TEST(count >= 5u);
  for(std::size_t limb = 1; limb <= four_limbs.size(); ++limb)
    check_limb_is_a_segment(ids, shape, limb, 0.1);
}

// The minima-rule merging alone, with the package's defaults (crease fraction 0.4, concavity
// threshold 3, protrusion ratio 7), on segments given by a label per face of `shape`: returns
// the segment of every face after the merging.
std::size_t number_of_segments(const std::vector<msi::Index>& segment_of)
{
  return std::set<msi::Index>(segment_of.begin(), segment_of.end()).size();
}

// The segments labelled `label`, merged by the minima rule: the automatic level of the merge
// sequence with a budget of 16 segments, or its level with `target` segments.
std::vector<msi::Index> merge_labelled_segments(const Shape& shape, const std::function<std::size_t(std::size_t)>& label,
                                                std::size_t target = 0,
                                                double short_boundary_score = msi::Segmentation_settings().short_boundary_score)
{
  const msi::Mesh_arrays arrays =
      msi::make_mesh_arrays(to_mesh<Surface_mesh>(shape), CGAL::parameters::default_values(), "test");
  std::vector<msi::Index> segment_of(arrays.number_of_faces, msi::no_index);
  msi::Segment_table table(arrays, segment_of);
  std::vector<std::vector<msi::Index>> segments;
  for(std::size_t f = 0; f < arrays.number_of_faces; ++f)
  {
    const std::size_t l = label(f);
    if(l >= segments.size()) segments.resize(l + 1);
    segments[l].push_back(msi::Index(f));
  }
  for(auto& segment : segments)
  {
    BOOST_TEST_REQUIRE(!segment.empty());
    table.add(segment);
  }
  const msi::Segmentation_settings defaults;
  msi::Segment_hierarchy_data hierarchy;
  hierarchy.leaf_of = segment_of;
  hierarchy.leaves = segments.size();
  std::vector<std::pair<msi::Index, msi::Index>> merges;
  table.log_merges(&merges);
  hierarchy.automatic = table.merge_weak_boundaries(defaults.crease_fraction, 16, defaults.concavity_threshold,
                                                    defaults.protrusion_ratio, false, short_boundary_score);
  hierarchy.merges = merges;
  // the log ends with every boundary merged: one segment for a connected mesh
  BOOST_TEST(hierarchy.coarsest() == 1u);
  BOOST_TEST(number_of_segments(segment_of) == 1u);
  std::vector<msi::Index> level;
  const std::size_t count = hierarchy.level(target > 0 ? target : hierarchy.automatic, level);
  BOOST_TEST(count == number_of_segments(level));
  return level;
}

BOOST_AUTO_TEST_CASE(minima_rule_merges_segments_without_concave_boundary)
{
  // segments: the upper and lower halves of a sphere (no concave edge between them), and the
  // limb of a limbed sphere against its body (a concave crease between them)
  const Shape sphere = ms::make_icosphere(4);
  const auto upper = [&](std::size_t f) { return std::size_t(sphere.points[sphere.triangles[f][0]][2] > 0); };
  BOOST_TEST(number_of_segments(merge_labelled_segments(sphere, upper)) == 1u);
  const Shape limbed = ms::make_limbed_sphere(4, {{{0, 0, 1}, 0.4, 1.0}});
  const auto part = [&](std::size_t f) { return limbed.part_of_triangle[f]; };
  BOOST_TEST(number_of_segments(merge_labelled_segments(limbed, part)) == 2u);
}

BOOST_AUTO_TEST_CASE(merging_weak_boundaries_only_stops_at_the_kept_ones)
{
  // the body of a limbed sphere cut in two halves across (no crease between them) and its limb
  // (behind a concave crease): merging only the weak boundaries joins the halves and stops
  // there, with two segments, where the full merging goes on to one
  const Shape limbed = ms::make_limbed_sphere(4, {{{0, 0, 1}, 0.4, 1.0}});
  const msi::Mesh_arrays arrays =
      msi::make_mesh_arrays(to_mesh<Surface_mesh>(limbed), CGAL::parameters::default_values(), "test");
  auto label = [&](std::size_t f) -> std::size_t {
    if(limbed.part_of_triangle[f] != 0) return 2;
    return limbed.points[limbed.triangles[f][0]][0] > 0 ? 1 : 0;
  };
  std::vector<msi::Index> segment_of(arrays.number_of_faces, msi::no_index);
  msi::Segment_table table(arrays, segment_of);
  std::vector<std::vector<msi::Index>> segments(3);
  for(std::size_t f = 0; f < arrays.number_of_faces; ++f) segments[label(f)].push_back(msi::Index(f));
  for(auto& segment : segments)
  {
    BOOST_TEST_REQUIRE(!segment.empty());
    table.add(segment);
  }
  const msi::Segmentation_settings defaults;
  BOOST_TEST(table.merge_weak_boundaries(defaults.crease_fraction * defaults.settled_crease_ratio, 16,
                                         defaults.concavity_threshold, defaults.protrusion_ratio, true) == 2u);
  BOOST_TEST(table.number_alive() == 2u);
  for(std::size_t f = 0; f < arrays.number_of_faces; ++f)
    BOOST_TEST((segment_of[f] == segment_of[segments[2].front()]) == (label(f) == 2));
  BOOST_TEST(table.merge_weak_boundaries(defaults.crease_fraction, 16, defaults.concavity_threshold,
                                         defaults.protrusion_ratio) == 2u); // the automatic count
  BOOST_TEST(table.number_alive() == 1u);
}

BOOST_AUTO_TEST_CASE(shortness_of_a_boundary)
{
  // A boundary of length 1 beside a smaller side of area a has the protrusion 4 pi a; with the
  // ratio 7 it is short (shortness 1) from a = 7 / (4 pi) on, and half as short at half that.
  // (Below the automatic level, merge_weak_boundaries() takes a boundary's strength as at least
  // short_boundary_score x crease threshold x shortness.)
  const double full = 7.0 / (4.0 * CGAL_PI);
  const auto tolerance = boost::test_tools::tolerance(1e-12);
  BOOST_TEST(msi::Segment_table::shortness(full, 1.0, 7.0) == 1.0, tolerance);
  BOOST_TEST(msi::Segment_table::shortness(10 * full, 1.0, 7.0) == 1.0);
  BOOST_TEST(msi::Segment_table::shortness(full / 2, 1.0, 7.0) == 0.5, tolerance);
  BOOST_TEST(msi::Segment_table::shortness(full, 2.0, 7.0) == 0.25, tolerance); // twice as long
  BOOST_TEST(msi::Segment_table::shortness(0.0, 1.0, 0.0) == 1.0);  // ratio 0: every boundary is short
  BOOST_TEST(msi::Segment_table::shortness(full, 0.0, 7.0) == 1.0);  // no length: short
  const double infinity = std::numeric_limits<double>::infinity();
  BOOST_TEST(msi::Segment_table::shortness(1e9, 1.0, infinity) == 0.0); // an infinite ratio: none
  BOOST_TEST(msi::Segment_table::shortness(1e9, 0.0, infinity) == 0.0);
}

// On a noisy mesh a boundary's crease fraction is scaled by its depth (set_crease_magnitude()); a
// boundary short for its smaller side is spared part of that. A limb behind a crease, with the
// protrusion ratio set so that its boundary's shortness is 0.9 and a magnitude no crease reaches:
// without the relief it merges; with p = 3 it keeps 0.9^3 of its crease fraction and stays.
BOOST_AUTO_TEST_CASE(crease_magnitude_spares_short_boundaries)
{
  const Shape limbed = ms::make_limbed_sphere(4, {{{0, 0, 1}, 0.4, 1.0}});
  const msi::Mesh_arrays arrays =
      msi::make_mesh_arrays(to_mesh<Surface_mesh>(limbed), CGAL::parameters::default_values(), "test");
  double limb_area = 0, boundary_length = 0;
  for(std::size_t f = 0; f < arrays.number_of_faces; ++f)
  {
    if(limbed.part_of_triangle[f] == 0)
      continue;
    limb_area += arrays.face_areas[f];
    for(int side = 0; side < 3; ++side)
      if(limbed.part_of_triangle[arrays.face_neighbors[f][side]] == 0)
        boundary_length += msi::edge_geometry(arrays, msi::Index(f), side).length;
  }
  const double protrusion = 4.0 * CGAL_PI * limb_area / (boundary_length * boundary_length);
  const double ratio = protrusion / 0.9;
  BOOST_TEST(msi::Segment_table::shortness(limb_area, boundary_length, ratio) == 0.9,
             boost::test_tools::tolerance(1e-12));
  const msi::Segmentation_settings defaults;
  auto automatic_count = [&](double shortness_relief) {
    std::vector<msi::Index> segment_of(arrays.number_of_faces, msi::no_index);
    msi::Segment_table table(arrays, segment_of);
    std::vector<std::vector<msi::Index>> parts(2);
    for(std::size_t f = 0; f < arrays.number_of_faces; ++f)
      parts[limbed.part_of_triangle[f] == 0 ? 0 : 1].push_back(msi::Index(f));
    for(auto& part : parts) table.add(part);
    table.set_crease_magnitude(1e9, shortness_relief);
    return table.merge_weak_boundaries(defaults.crease_fraction, 16, defaults.concavity_threshold, ratio);
  };
  BOOST_TEST(automatic_count(0.0) == 1u);
  BOOST_TEST(automatic_count(3.0) == 2u);
  BOOST_TEST(automatic_count(30.0) == 1u); // 0.9^30: hardly spared
  msi::Segmentation_settings invalid;
  invalid.noise.shortness_relief = -1;
  BOOST_CHECK_THROW(invalid.check("test"), std::invalid_argument);
}

// The relief's perimeter of a segment leaves out its boundaries with neighbours smaller than the
// carried ratio times its area (the parts it carries), and keeps the others. Head 0 (area 10)
// carries an ear 1 (area 1, boundary 2) and meets the body 2 (area 100, boundary 3).
BOOST_AUTO_TEST_CASE(relief_perimeters_leave_out_carried_parts)
{
  struct Length { double length; };
  const std::map<std::pair<msi::Index, msi::Index>, Length> boundaries = {{{0, 1}, {2.0}}, {{0, 2}, {3.0}}};
  const std::vector<double> area = {10.0, 1.0, 100.0};
  std::vector<double> perimeter;
  msi::Segment_table::relief_perimeters(boundaries, area, 0.0, perimeter);
  BOOST_TEST(perimeter == (std::vector<double>{5.0, 2.0, 3.0}), boost::test_tools::per_element());
  // the ear is 0.1 of the head, the head 0.1 of the body: both carried, the ear by the head, the
  // head by the body; the ear's own boundary counts (the head is larger)
  msi::Segment_table::relief_perimeters(boundaries, area, 0.5, perimeter);
  BOOST_TEST(perimeter == (std::vector<double>{3.0, 2.0, 0.0}), boost::test_tools::per_element());
  msi::Segment_table::relief_perimeters(boundaries, area, 0.1, perimeter); // exactly 0.1: not below
  BOOST_TEST(perimeter == (std::vector<double>{5.0, 2.0, 3.0}), boost::test_tools::per_element());
  msi::Segmentation_settings invalid;
  invalid.noise.relief_carried_ratio = -0.5;
  BOOST_CHECK_THROW(invalid.check("test"), std::invalid_argument);
  invalid.noise.relief_carried_ratio = std::numeric_limits<double>::infinity();
  BOOST_CHECK_THROW(invalid.check("test"), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(minima_rule_keeps_long_protrusions_without_crease)
{
  // a capsule of radius 0.1 cut across its smooth cylinder: no concave edge on the cut, but an
  // end piece 1.2 long (ratio 2 + 2 L / r = 26) protrudes and is kept, while an end piece 0.1
  // long (ratio 2 + 2 L / r = 4) is merged
  const Shape shape = capsule(0.1, 2.0, 32, 8, 40);
  const auto below = [&](double height) {
    return [&shape, height](std::size_t f) { return std::size_t(centroid_height(shape, f) < height); };
  };
  BOOST_TEST(number_of_segments(merge_labelled_segments(shape, below(1.2))) == 2u);
  BOOST_TEST(number_of_segments(merge_labelled_segments(shape, below(0.1))) == 1u);
}

BOOST_AUTO_TEST_CASE(merging_to_a_count_drops_the_small_part_first)
{
  // a body with a wide limb and a thin one, both behind concave creases: asked for two
  // segments, the merging joins the thin limb to the body and keeps the wide one
  const Shape shape = ms::make_limbed_sphere(4, {{{0, 0, 1}, 0.5, 0.8}, {{1, 0, 0}, 0.25, 0.8}});
  const auto segment_of = merge_labelled_segments(shape, [&](std::size_t f) { return shape.part_of_triangle[f]; }, 2);
  BOOST_TEST(number_of_segments(segment_of) == 2u);
  auto segment_of_part = [&](std::size_t part) {
    const auto it = std::find(shape.part_of_triangle.begin(), shape.part_of_triangle.end(), part);
    return segment_of[std::size_t(it - shape.part_of_triangle.begin())];
  };
  BOOST_TEST(segment_of_part(1) != segment_of_part(0));
  BOOST_TEST(segment_of_part(2) == segment_of_part(0));
}

BOOST_AUTO_TEST_CASE(merging_to_a_count_keeps_a_short_boundary_before_a_small_creased_part)
{
  // A capped cylinder of radius 0.2 and length 2 with a small flat knob on its top, behind a
  // concave crease. The segments: the cylinder's lower half, its upper half (the cut between
  // them, across the smooth cylinder, is short: the upper half's protrusion is 10, above 7) and
  // the knob. Both boundaries stand at the automatic level. Asked for two segments, the short
  // boundary counts as short_boundary_score x crease_fraction = 0.8 of a crease, against the
  // knob's full crease, weighed by the square roots of their smaller sides' areas (the upper half,
  // 1.26, against the knob, 0.47): the knob merges and the cylinder stays cut. With a score of 0
  // the cut, which runs on no crease, merges first and the knob stays apart.
  const double r = 0.2, length = 2.0, knob_radius = 0.28, knob_height = 0.06;
  std::vector<std::array<double, 2>> profile = capped_tube_profile(r, length, 8, 20);
  profile.push_back({length, knob_radius});
  profile.push_back({length + knob_height, knob_radius});
  profile.push_back({length + knob_height, 0.0});
  const Shape shape = revolution(profile, 32);
  const auto part = [&](std::size_t f) {
    const double z = centroid_height(shape, f);
    return std::size_t(z < length / 2 ? 0 : z < length - 1e-9 ? 1 : 2);
  };
  const auto first_of = [&](std::size_t p) {
    std::size_t f = 0;
    while(f < shape.triangles.size() && part(f) != p) ++f;
    BOOST_TEST_REQUIRE(f < shape.triangles.size());
    return f;
  };
  const std::size_t lower_half = first_of(0), upper_half = first_of(1), knob = first_of(2);

  BOOST_TEST(number_of_segments(merge_labelled_segments(shape, part)) == 3u); // the automatic level
  const auto by_default = merge_labelled_segments(shape, part, 2);
  BOOST_TEST(by_default[lower_half] != by_default[upper_half]);
  BOOST_TEST(by_default[knob] == by_default[upper_half]);
  const auto by_crease_alone = merge_labelled_segments(shape, part, 2, 0.0);
  BOOST_TEST(by_crease_alone[lower_half] == by_crease_alone[upper_half]);
  BOOST_TEST(by_crease_alone[knob] != by_crease_alone[upper_half]);
}

// One segment holding the whole of `shape`; returns the segment of every face after
// cut_sub_parts() with the package's defaults but the given sub-part fraction.
std::vector<msi::Index> cut_sub_parts_of_whole(const Shape& shape, double sub_part_fraction)
{
  const msi::Mesh_arrays arrays =
      msi::make_mesh_arrays(to_mesh<Surface_mesh>(shape), CGAL::parameters::default_values(), "test");
  msi::Segmentation_settings settings;
  settings.sub_part_fraction = sub_part_fraction;
  msi::Vertex_factors factors;
  const std::vector<double> saliency = msi::compute_vertex_saliency(arrays, settings.saliency, factors);
  const std::vector<msi::Index> features = msi::salient_features(arrays, saliency, settings.saliency_threshold);
  const msi::Dual_graph graph = msi::make_dual_graph(arrays);
  msi::Segmentation_timings timings;
  msi::Part_cutter cutter(arrays, graph, settings, timings);
  std::vector<msi::Index> segment_of(arrays.number_of_faces, msi::no_index);
  msi::Segment_table table(arrays, segment_of);
  std::vector<msi::Index> all(arrays.number_of_faces);
  std::iota(all.begin(), all.end(), msi::Index(0));
  table.add(all);
  msi::cut_sub_parts(arrays, saliency, features, settings, settings.sliver_fraction * arrays.total_area, cutter,
                     table, segment_of);
  // the segment table's bookkeeping agrees with the ids
  double area_sum = 0;
  for(std::size_t s = 0; s < table.size(); ++s)
  {
    table.prune(s);
    area_sum += table.area(s);
    for(msi::Index f : table.faces(s)) BOOST_REQUIRE_EQUAL(segment_of[f], msi::Index(s));
  }
  BOOST_TEST(area_sum == arrays.total_area, boost::test_tools::tolerance(1e-9));
  return segment_of;
}

BOOST_AUTO_TEST_CASE(sub_parts_are_cut_from_a_segment_at_their_creases)
{
  // a limbed sphere as one segment: each limb, the small one (2.3 % of the surface, below
  // PR_min) too, is cut from it as a segment of its own; the body stays the largest
  const Shape shape = ms::make_limbed_sphere(5, {{{0, 0, 1}, 0.5, 1.0}, {{std::sin(0.8), 0, std::cos(0.8)}, 0.15, 0.4}});
  const std::vector<msi::Index> segment_of = cut_sub_parts_of_whole(shape, 1.0 / 3.0);
  for(std::size_t limb : {1u, 2u})
    BOOST_TEST(check_limb_is_a_segment(segment_of, shape, limb, 0.2) != 0u); // not the body's segment
  // without sub-parts, and on a shape without features, the segment stays whole
  BOOST_TEST(number_of_segments(cut_sub_parts_of_whole(shape, 0.0)) == 1u);
  BOOST_TEST(number_of_segments(cut_sub_parts_of_whole(ms::make_icosphere(4), 1.0 / 3.0)) == 1u);
}

BOOST_AUTO_TEST_CASE(disconnected_segments_are_split_into_their_pieces)
{
  // the two polar caps of a sphere in one segment, the band between them in another
  const Shape sphere = ms::make_icosphere(4);
  const msi::Mesh_arrays arrays =
      msi::make_mesh_arrays(to_mesh<Surface_mesh>(sphere), CGAL::parameters::default_values(), "test");
  std::vector<msi::Index> segment_of(arrays.number_of_faces, msi::no_index);
  msi::Segment_table table(arrays, segment_of);
  std::vector<msi::Index> caps, band, north;
  for(std::size_t f = 0; f < arrays.number_of_faces; ++f)
  {
    const double z = sphere.points[sphere.triangles[f][0]][2];
    (std::abs(z) > 0.5 ? caps : band).push_back(msi::Index(f));
    if(z > 0.5) north.push_back(msi::Index(f));
  }
  table.add(caps);
  table.add(band);
  msi::Face_workspace workspace(arrays.number_of_faces);
  table.split_disconnected(msi::make_dual_graph(arrays), workspace);
  BOOST_TEST(table.size() == 3u);
  BOOST_TEST(number_of_segments(segment_of) == 3u);
  const msi::Index north_id = segment_of[north.front()];
  for(msi::Index f : north) BOOST_TEST_REQUIRE(segment_of[f] == north_id);
  BOOST_TEST(table.faces(north_id).size() == north.size());
  BOOST_TEST(table.faces(0).size() + table.faces(2).size() == caps.size());
}

BOOST_AUTO_TEST_CASE(target_number_of_segments_is_honoured)
{
  const auto mesh = to_mesh<Surface_mesh>(ms::make_limbed_sphere(4, four_limbs));
  for(std::size_t target : {1u, 2u, 3u, 5u})
  {
    std::size_t count = 0;
    const auto ids = segment(mesh, count, msp::number_of_segments(target));
    check_valid_segmentation(mesh, ids, count);
    BOOST_TEST(count == target);
  }
}

BOOST_AUTO_TEST_CASE(segmentation_is_deterministic_and_mesh_types_agree)
{
  const Shape shape = ms::make_default_shape();
  std::size_t c1 = 0, c2 = 0, c3 = 0;
  const auto a = segment(to_mesh<Surface_mesh>(shape), c1);
  const auto b = segment(to_mesh<Surface_mesh>(shape), c2);
  const auto p = segment(to_mesh<Polyhedron>(shape), c3);
  BOOST_TEST(c1 == c2);
  BOOST_TEST(c1 == c3);
  BOOST_TEST(a == b);
  BOOST_TEST(a == p);
}

// The parallel tags run the mesh copy, the saliency, the features, the noise step's passes, the
// effective areas and the sub-parts on TBB's threads (when linked): the ids are those of the
// sequential call, on both mesh types and through every entry point.
BOOST_AUTO_TEST_CASE(parallel_tags_give_the_sequential_ids)
{
  const Shape shape = ms::make_default_shape(); // above the size where the loops go parallel
  const CGAL::parameters::Default_named_parameters none;
  std::size_t c_seq = 0, c_par = 0, c_poly = 0;
  const auto sm = to_mesh<Surface_mesh>(shape);
  const auto poly = to_mesh<Polyhedron>(shape);
  const auto sequential = segment(sm, c_seq);
  BOOST_TEST(segment(sm, c_par, none, CGAL::Parallel_if_available_tag()) == sequential, boost::test_tools::per_element());
  BOOST_TEST(segment(poly, c_poly, none, CGAL::Parallel_if_available_tag()) == sequential,
             boost::test_tools::per_element());
  BOOST_TEST(c_par == c_seq);
  BOOST_TEST(c_poly == c_seq);
#ifdef CGAL_LINKED_WITH_TBB
  std::size_t c_tbb = 0;
  BOOST_TEST(segment(poly, c_tbb, none, CGAL::Parallel_tag()) == sequential, boost::test_tools::per_element());
#endif

  auto saliency = get(CGAL::dynamic_vertex_property_t<double>(), poly);
  ms::vertex_saliency_values(poly, saliency);
  auto ids = get(CGAL::dynamic_face_property_t<std::size_t>(), poly);
  BOOST_TEST(ms::segmentation_from_saliency_values<CGAL::Parallel_if_available_tag>(poly, saliency, ids) == c_seq);
  std::vector<std::size_t> from;
  for(auto f : faces(poly)) from.push_back(get(ids, f));
  BOOST_TEST(from == sequential, boost::test_tools::per_element());

  const auto hierarchy = ms::segmentation_hierarchy_via_saliency_values<CGAL::Parallel_if_available_tag>(poly);
  const auto hierarchy_from = ms::segmentation_hierarchy_from_saliency_values<CGAL::Parallel_if_available_tag>(poly, saliency);
  for(const auto* h : {&hierarchy, &hierarchy_from})
  {
    BOOST_TEST(h->segments(poly, ids, c_seq) == c_seq);
    std::vector<std::size_t> level;
    for(auto f : faces(poly)) level.push_back(get(ids, f));
    BOOST_TEST(level == sequential, boost::test_tools::per_element());
  }
}

// The sub-parts of different segments are searched on TBB's threads with the parallel setting
// (when linked), each search with a cutter of its own, and split off in the segments' order: the
// table is the sequential search's, face for face, id for id. Two halves of a sphere, each with
// two small limbs, so that both searches find sub-parts to split off.
BOOST_AUTO_TEST_CASE(parallel_sub_parts_are_the_sequential_ones)
{
  const std::vector<ms::Limb> limbs = {{{1, 0.6, 0}, 0.25, 0.5}, {{1, -0.6, 0.3}, 0.25, 0.45},
                                       {{-1, 0.5, -0.2}, 0.25, 0.5}, {{-1, -0.6, 0}, 0.25, 0.55}};
  const Shape shape = ms::make_limbed_sphere(5, limbs, {1.0, 1.0, 1.0});
  const msi::Mesh_arrays mesh = msi::make_mesh_arrays(to_mesh<Surface_mesh>(shape), CGAL::parameters::default_values(), "test");
  BOOST_REQUIRE(mesh.number_of_faces >= msi::minimum_parallel_size);
  msi::Segmentation_settings settings;
  msi::Vertex_factors factors;
  const std::vector<double> saliency = msi::compute_vertex_saliency(mesh, settings.saliency, factors);
  const std::vector<msi::Index> features = msi::salient_features(mesh, saliency, settings.saliency_threshold, 3);
  const msi::Dual_graph graph = msi::make_dual_graph(mesh);
  const double sliver_area = settings.sliver_fraction * mesh.total_area;

  const auto sub_parts = [&](bool parallel, std::vector<msi::Index>& segment_of) {
    settings.parallel = parallel;
    msi::Segmentation_timings timings;
    msi::Part_cutter cutter(mesh, graph, settings, timings);
    segment_of.assign(mesh.number_of_faces, msi::no_index);
    msi::Segment_table segments(mesh, segment_of);
    std::vector<msi::Index> half[2];
    for(std::size_t f = 0; f < mesh.number_of_faces; ++f)
      half[mesh.points[mesh.face_vertices[f][0]][0] < 0].push_back(msi::Index(f));
    segments.add(half[0]);
    segments.add(half[1]);
    msi::cut_sub_parts(mesh, saliency, features, settings, sliver_area, cutter, segments, segment_of);
    BOOST_TEST(timings.boundary_smoothing.cpu > 0);
    std::vector<std::pair<std::vector<msi::Index>, double>> table;
    for(std::size_t s = 0; s < segments.size(); ++s) table.emplace_back(segments.faces(s), segments.area(s));
    return table;
  };
  std::vector<msi::Index> sequential_ids, parallel_ids;
  const auto sequential = sub_parts(false, sequential_ids);
  const auto parallel = sub_parts(true, parallel_ids);
  BOOST_TEST(sequential_ids == parallel_ids, boost::test_tools::per_element());
  BOOST_REQUIRE(sequential.size() == parallel.size());
  for(std::size_t s = 0; s < sequential.size(); ++s)
  {
    BOOST_TEST(sequential[s].first == parallel[s].first, boost::test_tools::per_element());
    BOOST_TEST(sequential[s].second == parallel[s].second); // the same sums, bit for bit
  }
  // sub-parts split off both halves
  std::set<int> halves_split;
  for(std::size_t s = 2; s < sequential.size(); ++s)
    halves_split.insert(mesh.points[mesh.face_vertices[sequential[s].first.front()][0]][0] < 0);
  BOOST_TEST_MESSAGE("sub-parts: " << sequential.size() - 2);
  BOOST_TEST(halves_split.size() == 2u);
}

// The effective areas of the part saliency, computed per face on TBB's threads with the parallel
// setting, are the sequential ones bit for bit, and sum to 1 over the mesh.
BOOST_AUTO_TEST_CASE(parallel_effective_areas_are_the_sequential_ones)
{
  const msi::Mesh_arrays mesh =
      msi::make_mesh_arrays(to_mesh<Surface_mesh>(ms::make_default_shape()), CGAL::parameters::default_values(), "test");
  BOOST_REQUIRE(mesh.number_of_faces >= msi::minimum_parallel_size);
  const std::vector<double> sequential = msi::relative_effective_areas(mesh, 0.5);
  BOOST_TEST(msi::relative_effective_areas(mesh, 0.5, true) == sequential, boost::test_tools::per_element());
  BOOST_TEST(std::accumulate(sequential.begin(), sequential.end(), 0.0) == 1.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(*std::min_element(sequential.begin(), sequential.end()) >= 0.0);
}

// Concave creases are told from convex ones by the mesh's orientation, not by the faces' own:
// the same triangles listed the other way round (oriented inwards) give the same segments.
// (Before, the inward mesh of the default shape gave 13 segments instead of 6.)
BOOST_AUTO_TEST_CASE(inward_oriented_faces_give_the_same_segmentation)
{
  ms::Generated_shape shape = ms::make_default_shape();
  const Surface_mesh outward = to_mesh<Surface_mesh>(shape);
  for(auto& t : shape.triangles)
    std::swap(t[1], t[2]);
  const Surface_mesh inward = to_mesh<Surface_mesh>(shape);
  BOOST_TEST(msi::make_mesh_arrays(outward, CGAL::parameters::default_values(), "test").orientation == 1.0);
  BOOST_TEST(msi::make_mesh_arrays(inward, CGAL::parameters::default_values(), "test").orientation == -1.0);
  std::size_t c_out = 0, c_in = 0;
  const auto a = segment(outward, c_out);
  const auto b = segment(inward, c_in);
  BOOST_TEST(c_out == c_in);
  BOOST_TEST(a == b);
  // boundaries kept only where most of their length runs along creases
  const auto np = msp::crease_fraction(0.8);
  BOOST_TEST(segment(outward, c_out, np) == segment(inward, c_in, np));
  BOOST_TEST(c_out == c_in);
}

// On an open mesh, the orientation does not depend on where the mesh lies (the signed volume
// is taken from the vertices' centroid: taken from the origin, it is +1 for the moved one).
BOOST_AUTO_TEST_CASE(orientation_of_an_open_mesh_does_not_depend_on_its_position)
{
  const ms::Generated_shape shape = ms::make_default_shape();
  ms::Generated_shape open = shape, moved = shape;
  open.triangles.clear();
  for(std::size_t t = 0; t < shape.triangles.size(); ++t)
    if(shape.part_of_triangle[t] != 1) // without the head: a hole at the neck
      open.triangles.push_back(shape.triangles[t]);
  moved.triangles = open.triangles;
  for(auto& p : moved.points)
    p = {p[0] + 40.0, p[1] + 60.0, p[2] + 60.0};
  for(auto& t : open.triangles)
    std::swap(t[1], t[2]);
  for(auto& t : moved.triangles)
    std::swap(t[1], t[2]);
  const auto np = CGAL::parameters::default_values();
  BOOST_TEST(msi::make_mesh_arrays(to_mesh<Surface_mesh>(open), np, "test").orientation == -1.0);
  BOOST_TEST(msi::make_mesh_arrays(to_mesh<Surface_mesh>(moved), np, "test").orientation == -1.0);
}

BOOST_AUTO_TEST_CASE(a_sphere_has_no_feature_and_stays_whole)
{
  const auto mesh = to_mesh<Surface_mesh>(ms::make_icosphere(4));
  std::size_t count = 0;
  const auto ids = segment(mesh, count);
  BOOST_TEST(count == 1u);
  check_valid_segmentation(mesh, ids, count);
}

BOOST_AUTO_TEST_CASE(tiny_meshes_components_and_open_meshes)
{
  CGAL::Mesh_saliency::Generated_shape tet;
  tet.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  tet.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  tet.part_of_triangle.assign(4, 0);
  std::size_t count = 0;
  auto ids = segment(to_mesh<Surface_mesh>(tet), count);
  check_valid_segmentation(to_mesh<Surface_mesh>(tet), ids, count);

  CGAL::Mesh_saliency::Generated_shape triangle;
  triangle.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  triangle.triangles = {{0, 1, 2}};
  ids = segment(to_mesh<Surface_mesh>(triangle), count);
  BOOST_TEST(count == 1u);
  BOOST_TEST(ids == std::vector<std::size_t>{0});

  Surface_mesh empty;
  ids = segment(empty, count);
  BOOST_TEST(count == 0u);

  // two limbed bodies side by side: each component gets its own segments
  Shape two = ms::make_limbed_sphere(4, four_limbs);
  const std::size_t offset = two.points.size(), faces_first = two.triangles.size();
  const Shape second = ms::make_limbed_sphere(4, four_limbs);
  for(auto p : second.points) two.points.push_back({p[0] + 10, p[1], p[2]});
  for(auto t : second.triangles) two.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  const auto mesh = to_mesh<Surface_mesh>(two);
  ids = segment(mesh, count);
  check_valid_segmentation(mesh, ids, count);
  std::set<std::size_t> first_ids(ids.begin(), ids.begin() + faces_first), second_ids(ids.begin() + faces_first, ids.end());
  for(std::size_t id : first_ids) BOOST_TEST(second_ids.count(id) == 0u); // no segment spans both
  BOOST_TEST(first_ids.size() >= 2u);
  BOOST_TEST(second_ids.size() >= 2u);

  // an open mesh: a bumpy grid
  const auto open = to_mesh<Surface_mesh>(grid(30, 30, 1.0, [](double x, double y) {
    return 3 * std::exp(-((x - 10) * (x - 10) + (y - 10) * (y - 10)) / 8) + 4 * std::exp(-((x - 20) * (x - 20) + (y - 18) * (y - 18)) / 6);
  }));
  ids = segment(open, count);
  check_valid_segmentation(open, ids, count);
}

BOOST_AUTO_TEST_CASE(invalid_parameters_are_reported)
{
  const auto mesh = to_mesh<Surface_mesh>(ms::make_icosphere(2));
  std::size_t count = 0;
  BOOST_CHECK_THROW(segment(mesh, count, msp::saliency_threshold(1.5)), std::invalid_argument);
  BOOST_CHECK_THROW(segment(mesh, count, msp::minimum_part_size(-0.1)), std::invalid_argument);
  BOOST_CHECK_THROW(segment(mesh, count, msp::maximum_number_of_segments(0)), std::invalid_argument);
  BOOST_CHECK_THROW(segment(mesh, count, msp::number_of_segments(-3)), std::invalid_argument);
  BOOST_CHECK_THROW(segment(mesh, count, msp::effective_area_weight(2.0)), std::invalid_argument);
  BOOST_CHECK_THROW(segment(mesh, count, msp::fuzzy_region_depth(-1)), std::invalid_argument);
  BOOST_CHECK_THROW(segment(mesh, count, msp::fuzzy_region_depth(1025)), std::invalid_argument);
  BOOST_CHECK_THROW(segment(mesh, count, msp::maximum_iteration_depth(0)), std::invalid_argument);
  BOOST_CHECK_THROW(segment(mesh, count, msp::number_of_rings(0)), std::invalid_argument);
}

// ---- the stages on their own ----

BOOST_AUTO_TEST_CASE(features_are_the_thresholded_local_maxima)
{
  // saliency = a bump function on a grid with two peaks, one below the threshold
  const Shape shape = grid(20, 20, 1.0, [](double, double) { return 0.0; });
  const auto mesh = to_mesh<Surface_mesh>(shape);
  const msi::Mesh_arrays arrays = msi::make_mesh_arrays(mesh, CGAL::parameters::default_values(), "test");
  std::vector<double> s(arrays.number_of_vertices);
  for(std::size_t v = 0; v < s.size(); ++v)
  {
    const auto& p = shape.points[v];
    s[v] = 0.9 * std::exp(-(std::pow(p[0] - 5, 2) + std::pow(p[1] - 5, 2)) / 4) +
           0.4 * std::exp(-(std::pow(p[0] - 15, 2) + std::pow(p[1] - 14, 2)) / 4);
  }
  const auto high = msi::salient_features(arrays, s, 0.5);
  BOOST_REQUIRE_EQUAL(high.size(), 1u);
  BOOST_TEST(high[0] == 5u * 21 + 5);
  const auto both = msi::salient_features(arrays, s, 0.2);
  BOOST_TEST(both.size() == 2u);
  std::fill(s.begin(), s.end(), 0.7); // a plateau: one feature, not 441
  BOOST_TEST(msi::salient_features(arrays, s, 0.5).size() == 1u);
}

BOOST_AUTO_TEST_CASE(features_are_the_maxima_of_their_ring_whatever_the_values)
{
  // random values (with ties) against the definition: above the threshold and the largest of
  // the 3-ring, ties to the smaller index; sequential and, above the size where the loops go
  // parallel (5,041 vertices), on TBB's threads when linked
  const Shape shape = grid(70, 70, 1.0, [](double x, double y) { return 0.1 * std::sin(x) * std::cos(y); });
  const auto mesh = to_mesh<Surface_mesh>(shape);
  const msi::Mesh_arrays arrays = msi::make_mesh_arrays(mesh, CGAL::parameters::default_values(), "test");
  std::mt19937 random(7);
  std::uniform_int_distribution<int> level(0, 20);
  msi::K_ring ring(arrays);
  for(int trial = 0; trial < 3; ++trial)
  {
    std::vector<double> s(arrays.number_of_vertices);
    for(double& value : s) value = 0.05 * level(random);
    for(unsigned rings : {0u, 1u, 2u, 3u})
    {
      std::vector<msi::Index> expected;
      for(std::size_t v = 0; v < s.size(); ++v)
      {
        if(!(s[v] > 0.3)) continue;
        ring.collect(v, rings);
        bool maximum = true;
        for(std::size_t i = 1; i < ring.number_of_crowns(); ++i)
          for(const msi::Index* u = ring.crown_begin(i); u != ring.crown_end(i); ++u)
            maximum = maximum && !(s[*u] > s[v] || (s[*u] == s[v] && *u < v));
        if(maximum) expected.push_back(msi::Index(v));
      }
      BOOST_TEST(!expected.empty());
      BOOST_TEST(msi::salient_features(arrays, s, 0.3, rings) == expected, boost::test_tools::per_element());
      BOOST_TEST(msi::salient_features(arrays, s, 0.3, rings, true) == expected, boost::test_tools::per_element());
    }
  }
}

// Boost's Boykov-Kolmogorov max flow on a fresh compressed sparse row graph: the reference
// for the reused Flow_network.
std::vector<char> cut_on_csr_graph(const std::vector<std::pair<std::size_t, std::size_t>>& arcs,
                                   const std::vector<double>& capacity, std::size_t n, std::size_t s, std::size_t t)
{
  using Graph = boost::compressed_sparse_row_graph<boost::directedS>;
  using Edge = boost::graph_traits<Graph>::edge_descriptor;
  // arcs sorted by source, stably, as the graph stores them
  std::vector<std::size_t> order(arcs.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return arcs[a].first < arcs[b].first; });
  std::vector<std::pair<std::size_t, std::size_t>> sorted;
  std::vector<std::size_t> position(arcs.size());
  for(std::size_t i = 0; i < order.size(); ++i)
  {
    sorted.push_back(arcs[order[i]]);
    position[order[i]] = i;
  }
  const Graph graph(boost::edges_are_sorted, sorted.begin(), sorted.end(), n);
  const auto index = get(boost::edge_index, graph);
  std::vector<Edge> edge(arcs.size());
  for(Edge e : boost::make_iterator_range(edges(graph))) edge[get(index, e)] = e;
  std::vector<double> cap(arcs.size()), residual(arcs.size());
  std::vector<Edge> reverse(arcs.size());
  for(std::size_t i = 0; i < arcs.size(); ++i)
  {
    cap[position[i]] = capacity[i];
    reverse[position[i]] = edge[position[i ^ 1]];
  }
  std::vector<boost::default_color_type> color(n);
  std::vector<Edge> predecessor(n);
  std::vector<long> distance(n);
  const auto vertex = get(boost::vertex_index, graph);
  boost::boykov_kolmogorov_max_flow(graph, boost::make_iterator_property_map(cap.begin(), index),
                                    boost::make_iterator_property_map(residual.begin(), index),
                                    boost::make_iterator_property_map(reverse.begin(), index),
                                    boost::make_iterator_property_map(predecessor.begin(), vertex),
                                    boost::make_iterator_property_map(color.begin(), vertex),
                                    boost::make_iterator_property_map(distance.begin(), vertex), vertex, s, t);
  // the source side: what the residual network reaches from the source
  std::vector<char> side(n, 0);
  std::vector<std::size_t> queue{s};
  side[s] = 1;
  for(std::size_t head = 0; head < queue.size(); ++head)
    for(Edge e : boost::make_iterator_range(out_edges(queue[head], graph)))
      if(residual[get(index, e)] > 0 && !side[target(e, graph)])
      {
        side[target(e, graph)] = 1;
        queue.push_back(target(e, graph));
      }
  return side;
}

BOOST_AUTO_TEST_CASE(the_reused_flow_network_cuts_as_a_fresh_graph_and_minimally)
{
  // one network refilled for graphs of growing and shrinking size (the reuse), each cut
  // compared with a fresh CSR graph's and, on the small ones, with every partition's capacity
  // capacities of a few decimals that binary floating point does not hold exactly: many cuts
  // tie up to rounding, and which one a run returns depends on every step it takes
  std::mt19937 random(11);
  std::uniform_int_distribution<int> tenths(1, 3);
  auto weight = [&](std::mt19937& r) { return 0.1 * tenths(r); };
  msi::Flow_network network;
  std::vector<char> side;
  for(std::size_t n : {8u, 40u, 9u, 300u, 10u, 60u, 2000u, 500u, 1000u, 200u})
  {
    const std::size_t source = n - 2, sink = n - 1;
    std::vector<std::pair<std::size_t, std::size_t>> arcs;
    std::vector<double> capacity;
    network.clear(n);
    std::uniform_int_distribution<std::size_t> node(0, n - 1);
    for(std::size_t i = 0; i < 3 * n; ++i)
    {
      const std::size_t u = node(random), v = node(random);
      if(u == v) continue;
      const double c = weight(random), back = (u == source || v == sink) ? 0.0 : c;
      arcs.emplace_back(u, v);
      capacity.push_back(c);
      arcs.emplace_back(v, u);
      capacity.push_back(back);
      network.add_arc_pair(msi::Index(u), msi::Index(v), c, back);
    }
    msi::minimum_cut(network, msi::Index(source), msi::Index(sink), side);
    BOOST_TEST(side == cut_on_csr_graph(arcs, capacity, n, source, sink), boost::test_tools::per_element());
    BOOST_TEST(side[source] == 1);
    BOOST_TEST(side[sink] == 0);
    auto cut_capacity = [&](const std::function<bool(std::size_t)>& in_source) {
      double sum = 0;
      for(std::size_t i = 0; i < arcs.size(); ++i)
        if(in_source(arcs[i].first) && !in_source(arcs[i].second)) sum += capacity[i];
      return sum;
    };
    const double found = cut_capacity([&](std::size_t v) { return side[v] != 0; });
    if(n <= 10)
    {
      double best = std::numeric_limits<double>::infinity();
      for(std::size_t mask = 0; mask < (std::size_t(1) << (n - 2)); ++mask)
        best = (std::min)(best, cut_capacity([&](std::size_t v) { return v == source || (v < n - 2 && (mask >> v & 1)); }));
      BOOST_TEST(found == best, boost::test_tools::tolerance(1e-12));
    }
  }
}

// Small random networks with many parallel arcs and some loops, capacities in quarters (which
// sum exactly), source arcs out of the source and sink arcs into the sink, as the cuts make them.
struct Random_network
{
  std::size_t n, source, sink;
  std::vector<std::tuple<std::size_t, std::size_t, double, double>> pairs; // u, v, capacity u -> v and v -> u

  Random_network(std::size_t nodes, std::mt19937& random) : n(nodes), source(nodes - 2), sink(nodes - 1)
  {
    std::uniform_int_distribution<std::size_t> node(0, n - 1);
    std::uniform_int_distribution<int> quarters(1, 8);
    for(std::size_t i = 0; i < 6 * n; ++i)
    {
      std::size_t u = node(random), v = node(random);
      if(v == source || u == sink) std::swap(u, v);
      if(u == sink || v == source) continue; // between the terminals
      const double c = 0.25 * quarters(random);
      pairs.emplace_back(u, v, c, (u == source || v == sink) ? 0.0 : c);
    }
  }
  void fill(msi::Flow_network& network) const
  {
    network.clear(n);
    for(const auto& [u, v, c, back] : pairs) network.add_arc_pair(msi::Index(u), msi::Index(v), c, back);
  }
  double capacity(const std::function<bool(std::size_t)>& in_source) const
  {
    double sum = 0;
    for(const auto& [u, v, c, back] : pairs)
    {
      if(in_source(u) && !in_source(v)) sum += c;
      if(in_source(v) && !in_source(u)) sum += back;
    }
    return sum;
  }
  double minimum_by_enumeration() const
  {
    double best = std::numeric_limits<double>::infinity();
    for(std::size_t mask = 0; mask < (std::size_t(1) << (n - 2)); ++mask)
      best = (std::min)(best, capacity([&](std::size_t v) { return v == source || (v < n - 2 && (mask >> v & 1)); }));
    return best;
  }
};

BOOST_AUTO_TEST_CASE(the_cut_is_minimal_on_networks_with_parallel_arcs)
{
  // the colours of Boost's source tree gave a cut above the minimum on 49 of these 400
  // networks; the residual network's reach gives the minimum on all
  std::mt19937 random(3);
  msi::Flow_network network;
  std::vector<char> side;
  std::size_t above = 0;
  for(std::size_t trial = 0; trial < 400; ++trial)
  {
    const Random_network graph(5 + trial % 8, random);
    graph.fill(network);
    msi::minimum_cut(network, msi::Index(graph.source), msi::Index(graph.sink), side);
    BOOST_TEST(side[graph.source] == 1);
    BOOST_TEST(side[graph.sink] == 0);
    above += graph.capacity([&](std::size_t v) { return side[v] != 0; }) != graph.minimum_by_enumeration();
  }
  BOOST_TEST(above == 0u);
}

BOOST_AUTO_TEST_CASE(merging_parallel_arcs_keeps_the_capacities_and_the_cut)
{
  std::mt19937 random(5);
  msi::Flow_network merged, plain;
  std::vector<char> merged_side, plain_side;
  for(std::size_t n : {6u, 12u, 30u, 7u, 200u})
  {
    const Random_network graph(n, random);
    graph.fill(merged);
    graph.fill(plain);
    merged.merge_parallel_arcs();
    std::set<std::pair<std::size_t, std::size_t>> distinct;
    std::map<std::pair<std::size_t, std::size_t>, double> expected;
    for(const auto& [u, v, c, back] : graph.pairs)
      if(u != v)
      {
        distinct.emplace((std::min)(u, v), (std::max)(u, v));
        expected[{u, v}] += c;
        expected[{v, u}] += back;
      }
    BOOST_TEST(merged.number_of_arcs() == 2 * distinct.size());
    msi::minimum_cut(merged, msi::Index(graph.source), msi::Index(graph.sink), merged_side);
    msi::minimum_cut(plain, msi::Index(graph.source), msi::Index(graph.sink), plain_side);
    // after the cut, the arcs are those of the merged network: one per ordered pair of nodes,
    // with the sum of the parallel arcs' capacities
    std::map<std::pair<std::size_t, std::size_t>, double> found;
    for(msi::Index a = 0; a < msi::Index(merged.number_of_arcs()); ++a)
      found[{merged.arc_source(a), merged.arc_target(a)}] += merged.arc_capacity(a);
    BOOST_TEST((found == expected));
    BOOST_TEST(merged_side == plain_side, boost::test_tools::per_element());
    if(n <= 12)
      BOOST_TEST(graph.capacity([&](std::size_t v) { return merged_side[v] != 0; }) == graph.minimum_by_enumeration());
  }
}

BOOST_AUTO_TEST_CASE(opposite_features_maximise_the_perimeter)
{
  msi::Mesh_arrays arrays;
  arrays.points = {{0, 0, 0}, {1, 0, 0}, {-3, 0, 0}, {0, 2, 0}, {4, 0.5, 0}};
  const std::vector<double> saliency(arrays.points.size(), 0.5);
  const std::vector<msi::Index> features = {0, 1, 2, 3, 4};
  const auto [a, b] = msi::opposite_features(arrays, saliency, features, msi::Vec3{0, 0, 0});
  BOOST_TEST(a == 2u); // (-3, 0) and (4, 0.5): perimeter 7.02 + 3 + 4.03
  BOOST_TEST(b == 4u);
  const auto [c, d] = msi::opposite_features(arrays, saliency, std::vector<msi::Index>{3}, msi::Vec3{0, 0, 0});
  BOOST_TEST(c == 3u);
  BOOST_TEST(d == 3u);
}

// Past maximum_opposite_candidates features, the most salient ones are searched: a pair far
// apart but of low saliency no longer wins, and the cost stays linear.
BOOST_AUTO_TEST_CASE(opposite_features_search_the_most_salient_when_there_are_many)
{
  const std::size_t m = msi::maximum_opposite_candidates + 2;
  msi::Mesh_arrays arrays;
  std::vector<double> saliency;
  std::vector<msi::Index> features;
  for(std::size_t i = 0; i < m; ++i)
  {
    arrays.points.push_back({double(i), 0, 0});
    saliency.push_back(i < 2 ? 0.1 : 0.9); // the two least salient are...
    features.push_back(msi::Index(i));
  }
  arrays.points[0] = {-5000, 0, 0}; // ...also the farthest apart
  arrays.points[1] = {0, 5000, 0};
  const auto [a, b] = msi::opposite_features(arrays, saliency, features, msi::Vec3{0, 0, 0});
  BOOST_TEST(a == 2u); // among the salient ones: the extremes of the row, 2 and m - 1
  BOOST_TEST(b == m - 1);
  saliency[0] = saliency[1] = 0.9; // all equally salient: ties go to the smaller indices, so 0 and 1 are in
  const auto [c, d] = msi::opposite_features(arrays, saliency, features, msi::Vec3{0, 0, 0});
  BOOST_TEST(c == 0u);
  BOOST_TEST(d == 1u);
}

struct Limb_fixture
{
  Shape shape = ms::make_limbed_sphere(5, {{{0, 0, 1}, 0.35, 1.0}});
  Surface_mesh mesh = to_mesh<Surface_mesh>(shape);
  msi::Mesh_arrays arrays = msi::make_mesh_arrays(mesh, CGAL::parameters::default_values(), "test");
  msi::Dual_graph graph = msi::make_dual_graph(arrays);
  msi::Face_workspace workspace{arrays.number_of_faces};
  std::size_t limb_faces = std::count(shape.part_of_triangle.begin(), shape.part_of_triangle.end(), 1u);

  // fraction of faces on the wrong side of the known limb boundary
  double error(const std::vector<msi::Index>& part) const
  {
    std::vector<char> in(arrays.number_of_faces, 0);
    for(auto f : part) in[f] = 1;
    std::size_t wrong = 0;
    for(std::size_t f = 0; f < in.size(); ++f) wrong += (in[f] != 0) != (shape.part_of_triangle[f] == 1);
    return double(wrong) / double(limb_faces);
  }
};

BOOST_FIXTURE_TEST_CASE(region_growing_from_a_tip_stops_near_the_crease, Limb_fixture)
{
  const std::vector<double> areas = msi::relative_effective_areas(arrays, 0.5);
  msi::Part_saliency_state part(arrays, areas, msi::Part_weights{});
  // the vertex farthest along the limb axis is the tip
  msi::Index tip = 0;
  for(std::size_t v = 0; v < arrays.number_of_vertices; ++v)
    if(arrays.points[v][2] > arrays.points[tip][2]) tip = msi::Index(v);
  const auto grown = msi::grow_region(arrays, graph, workspace, part, tip, [](msi::Index) { return true; },
                                      msi::Growth_settings{0.01});
  BOOST_TEST_MESSAGE("grown " << grown.size() << " faces, limb " << limb_faces << ", error " << error(grown));
  BOOST_TEST(error(grown) < 0.1);
  BOOST_TEST(grown.size() < arrays.number_of_faces / 2);
}

BOOST_FIXTURE_TEST_CASE(minimum_cut_moves_a_jagged_boundary_onto_the_crease, Limb_fixture)
{
  // the limb plus a random, jagged band of body faces up to two rings beyond its crease
  std::vector<char> in_part(arrays.number_of_faces, 0);
  std::vector<msi::Index> part;
  for(std::size_t f = 0; f < arrays.number_of_faces; ++f)
    if(shape.part_of_triangle[f] == 1) { in_part[f] = 1; part.push_back(msi::Index(f)); }
  const std::vector<msi::Index> limb = part;
  std::mt19937 rng(3);
  for(int ring = 0; ring < 2; ++ring)
  {
    std::vector<msi::Index> add;
    for(msi::Index f : part)
      for(msi::Index g : arrays.face_neighbors[f])
        if(!in_part[g] && rng() % 2 == 0) add.push_back(g);
    for(msi::Index g : add)
      if(!in_part[g]) { in_part[g] = 1; part.push_back(g); }
  }
  const double before = error(part);
  const auto smoothed = msi::smooth_part_boundary(arrays, graph, workspace, part, in_part, [](msi::Index) { return true; },
                                                  msi::Graph_cut_settings{4});
  BOOST_TEST_MESSAGE("misplaced faces before the cut " << before << ", after " << error(smoothed));
  // the boundary's length and its mean dihedral strength (1 - cos) / 2: on the crease, the
  // boundary is short and sharp
  auto boundary = [&](const std::vector<msi::Index>& faces) {
    std::vector<char> in(arrays.number_of_faces, 0);
    for(auto f : faces) in[f] = 1;
    double length = 0, strength = 0;
    for(auto f : faces)
      for(int side = 0; side < 3; ++side)
      {
        const msi::Index g = arrays.face_neighbors[f][side];
        if(in[g]) continue;
        const auto e = msi::edge_geometry(arrays, f, side);
        length += e.length;
        strength += e.length * e.one_minus_cos / 2;
      }
    return std::make_pair(length, strength / length);
  };
  const auto [length_before, strength_before] = boundary(part);
  const auto [length_after, strength_after] = boundary(smoothed);
  const auto [length_crease, strength_crease] = boundary(limb);
  BOOST_TEST_MESSAGE("boundary length " << length_before << " -> " << length_after << " (crease " << length_crease
                     << "), strength " << strength_before << " -> " << strength_after << " (crease " << strength_crease << ")");
  BOOST_TEST(before > 0.1);
  BOOST_TEST(error(smoothed) < 0.01);
  BOOST_TEST(length_after == length_crease, boost::test_tools::tolerance(0.05));
  BOOST_TEST(strength_after == strength_crease, boost::test_tools::tolerance(0.05));
}

// The coarse cut of a deep fuzzy region (Part_cutter) on clusters of faces, then the fine cut
// of a band around it: the same crease as the cut of every face, on a graph several times smaller.
BOOST_FIXTURE_TEST_CASE(a_coarse_cut_then_a_fine_band_find_the_crease, Limb_fixture)
{
  std::vector<char> in_part(arrays.number_of_faces, 0);
  std::vector<msi::Index> part;
  for(std::size_t f = 0; f < arrays.number_of_faces; ++f)
    if(shape.part_of_triangle[f] == 1) { in_part[f] = 1; part.push_back(msi::Index(f)); }
  // the limb and every body face within three rings of it
  for(int ring = 0; ring < 3; ++ring)
  {
    std::vector<msi::Index> add;
    for(msi::Index f : part)
      for(msi::Index g : arrays.face_neighbors[f])
        if(!in_part[g]) add.push_back(g);
    for(msi::Index g : add)
      if(!in_part[g]) { in_part[g] = 1; part.push_back(g); }
  }
  const auto all = [](msi::Index) { return true; };
  msi::Boundary_cut_workspace cut;
  msi::Graph_cut_settings fine_settings{8};
  std::vector<char> in = in_part;
  const auto fine = msi::smooth_part_boundary(arrays, graph, workspace, cut, part, in, all, fine_settings);
  const std::size_t fine_nodes = cut.network.number_of_nodes();
  for(msi::Index f : fine) in[f] = 0;

  msi::Graph_cut_settings coarse_settings{8};
  coarse_settings.cluster_radius = 3;
  in = in_part;
  const auto coarse = msi::smooth_part_boundary(arrays, graph, workspace, cut, part, in, all, coarse_settings);
  const std::size_t coarse_nodes = cut.network.number_of_nodes();
  const auto refined = msi::smooth_part_boundary(arrays, graph, workspace, cut, coarse, in, all, msi::Graph_cut_settings{6});
  BOOST_TEST_MESSAGE("misplaced faces: before " << error(part) << ", fine cut " << error(fine) << ", coarse "
                     << error(coarse) << ", refined " << error(refined) << "; flow nodes " << fine_nodes << " and "
                     << coarse_nodes);
  BOOST_TEST(error(part) > 0.1);
  BOOST_TEST(error(fine) < 0.01);
  BOOST_TEST(error(coarse) < 0.1);
  BOOST_TEST(error(refined) < 0.01);
  BOOST_TEST(coarse_nodes * 3 < fine_nodes);
}

BOOST_AUTO_TEST_CASE(a_part_thinner_than_the_fuzzy_region_keeps_its_inner_half)
{
  // the lower end of a capsule (radius 0.1, 2 long) up to 0.6, in a fuzzy region deeper than
  // the part, and no crease anywhere: with the deepest ring alone as source (the tip), the
  // cheapest cut circles the tip; with every face from half the depth on as source, the part
  // keeps at least that inner half
  const Shape shape = capsule(0.1, 2.0, 32, 8, 40);
  const msi::Mesh_arrays arrays =
      msi::make_mesh_arrays(to_mesh<Surface_mesh>(shape), CGAL::parameters::default_values(), "test");
  const msi::Dual_graph graph = msi::make_dual_graph(arrays);
  msi::Face_workspace workspace(arrays.number_of_faces);
  std::vector<char> in_part(arrays.number_of_faces, 0);
  std::vector<msi::Index> part;
  for(std::size_t f = 0; f < arrays.number_of_faces; ++f)
  {
    if(centroid_height(shape, f) < 0.6)
    {
      in_part[f] = 1;
      part.push_back(msi::Index(f));
    }
  }
  const auto cut = [&](double inner_terminal_fraction) {
    msi::Graph_cut_settings settings{64};
    settings.inner_terminal_fraction = inner_terminal_fraction;
    std::vector<char> in = in_part;
    return msi::area_of(arrays, msi::smooth_part_boundary(arrays, graph, workspace, part, in,
                                                           [](msi::Index) { return true; }, settings));
  };
  const double part_area = msi::area_of(arrays, part);
  const double deepest_ring = cut(1.0) / part_area, inner_half = cut(0.5) / part_area;
  BOOST_TEST_MESSAGE("area kept: deepest ring as source " << deepest_ring << ", inner half " << inner_half);
  BOOST_TEST(deepest_ring < 0.2);
  BOOST_TEST(inner_half > 0.4); // (here the cut runs out to the other tip: the sink side is as thin)
}

// Every level of the hierarchy is a valid segmentation with that many segments, each level is
// nested in the next coarser one, the automatic level and the level of a target count are what
// segmentation_via_saliency_values() writes, and both mesh types give the same hierarchy.
BOOST_AUTO_TEST_CASE(the_merge_hierarchy_holds_every_count)
{
  const Shape shape = ms::make_limbed_sphere(4, four_limbs);
  const auto mesh = to_mesh<Surface_mesh>(shape);
  const ms::Segmentation_hierarchy hierarchy = ms::segmentation_hierarchy_via_saliency_values(mesh);
  BOOST_TEST(hierarchy.number_of_faces() == num_faces(mesh));
  BOOST_TEST(hierarchy.coarsest_number_of_segments() == 1u);
  BOOST_TEST(hierarchy.finest_number_of_segments() >= 5u);
  BOOST_TEST(hierarchy.merges().size() ==
             hierarchy.finest_number_of_segments() - hierarchy.coarsest_number_of_segments());
  BOOST_TEST(hierarchy.automatic_number_of_segments() == 5u);

  std::size_t automatic = 0;
  BOOST_TEST(hierarchy.segments(hierarchy.automatic_number_of_segments()) == segment(mesh, automatic));
  std::vector<std::size_t> finer;
  for(std::size_t c = hierarchy.finest_number_of_segments(); c >= 1; --c)
  {
    BOOST_TEST_CONTEXT("level " << c)
    {
      std::map<Surface_mesh::Face_index, std::size_t> ids;
      BOOST_TEST(hierarchy.segments(mesh, boost::make_assoc_property_map(ids), c) == c);
      std::vector<std::size_t> level;
      for(auto f : faces(mesh)) level.push_back(ids.at(f));
      BOOST_TEST(level == hierarchy.segments(c));
      check_valid_segmentation(mesh, level, c);
      // nested: the faces of a segment of the finer level all lie in one segment of this one
      std::map<std::size_t, std::size_t> parent;
      for(std::size_t f = 0; f < finer.size(); ++f)
        BOOST_TEST_REQUIRE(parent.emplace(finer[f], level[f]).first->second == level[f]);
      // a target up to half the parts the main loop grows (16) reads the same hierarchy
      std::size_t count = 0;
      if(c <= 8)
        BOOST_TEST(segment(mesh, count, msp::number_of_segments(c)) == level);
      finer = level;
    }
  }
  // counts outside the hierarchy are clamped to its finest and coarsest levels
  BOOST_TEST(hierarchy.segments(0) == hierarchy.segments(1));
  BOOST_TEST(hierarchy.segments(1000) == hierarchy.segments(hierarchy.finest_number_of_segments()));

  const auto polyhedron = to_mesh<Polyhedron>(shape);
  const ms::Segmentation_hierarchy same = ms::segmentation_hierarchy_via_saliency_values(polyhedron);
  BOOST_TEST(same.merges() == hierarchy.merges());
  BOOST_TEST(same.segments(3) == hierarchy.segments(3));
  std::map<Surface_mesh::Face_index, std::size_t> other_ids;
  BOOST_CHECK_THROW(same.segments(to_mesh<Surface_mesh>(ms::make_icosphere(2)), boost::make_assoc_property_map(other_ids), 2),
                    std::invalid_argument);
}

// A target above what the pipeline finds is reached by cutting pieces from the largest
// segments: a sphere has no feature, and still gives as many connected segments as asked.
BOOST_AUTO_TEST_CASE(a_target_above_the_parts_found_is_reached)
{
  const auto mesh = to_mesh<Surface_mesh>(ms::make_icosphere(3));
  for(std::size_t target : {2u, 4u, 7u})
  {
    std::size_t count = 0;
    const auto ids = segment(mesh, count, msp::number_of_segments(target));
    BOOST_TEST(count == target);
    check_valid_segmentation(mesh, ids, count);
  }
  // more segments than faces: every face is a segment
  const auto tiny = to_mesh<Surface_mesh>(ms::make_icosphere(0));
  std::size_t count = 0;
  const auto ids = segment(tiny, count, msp::number_of_segments(100));
  BOOST_TEST(count == num_faces(tiny));
  check_valid_segmentation(tiny, ids, count);
}

BOOST_AUTO_TEST_SUITE_END()
