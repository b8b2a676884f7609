// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

#include <boost/test/unit_test.hpp>

#include <CGAL/Mesh_saliency/evaluation.h>
#include <CGAL/Mesh_saliency/seg_io.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <boost/mpl/list.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

// One suite per file, named after the file: CTest runs it alone (--run_test=test_evaluation).
BOOST_AUTO_TEST_SUITE(test_evaluation)

namespace MS = CGAL::Mesh_saliency;
typedef CGAL::Epick K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Surface_mesh;
typedef CGAL::Polyhedron_3<K> Polyhedron;
typedef boost::mpl::list<Surface_mesh, Polyhedron> Mesh_types;

namespace {

// A flat strip z = 0 of two rectangles, [0,1]x[0,1] and [1,4]x[0,1], each cut
// into two triangles, so that face areas differ (0.5, 0.5, 1.5, 1.5; total 4)
// and the area and face-count variants of the metrics differ.
//
//   v3 ---- v4 ------------ v5
//   | f1  / |          f3 / |
//   |   /   |          /    |
//   | / f0  |     /    f2   |
//   v0 ---- v1 ------------ v2
const std::vector<Point> strip_points = {Point(0, 0, 0), Point(1, 0, 0), Point(4, 0, 0),
                                         Point(0, 1, 0), Point(1, 1, 0), Point(4, 1, 0)};
const std::vector<std::vector<std::size_t>> strip_faces = {{0, 1, 4}, {0, 4, 3}, {1, 2, 5}, {1, 5, 4}};

template <class Mesh>
Mesh make_mesh(std::vector<Point> points, std::vector<std::vector<std::size_t>> polygons)
{
  Mesh m;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, m);
  BOOST_REQUIRE_EQUAL(num_faces(m), polygons.size());
  return m;
}

// Which polygon of the soup a face of the mesh came from, found by its vertices,
// so that the tests do not assume any face order.
template <class Mesh>
std::size_t polygon_of(const Mesh& m, typename boost::graph_traits<Mesh>::face_descriptor f,
                       const std::vector<Point>& points,
                       const std::vector<std::vector<std::size_t>>& polygons)
{
  std::vector<Point> corners;
  for(auto v : vertices_around_face(halfedge(f, m), m))
    corners.push_back(get(CGAL::vertex_point, m, v));
  for(std::size_t i = 0; i < polygons.size(); ++i)
  {
    std::size_t found = 0;
    for(std::size_t p : polygons[i])
      found += std::count(corners.begin(), corners.end(), points[p]) > 0 ? 1 : 0;
    if(found == polygons[i].size() && corners.size() == found)
      return i;
  }
  BOOST_FAIL("face not found in the soup");
  return 0;
}

// A face -> id property map holding `ids_by_polygon[polygon_of(f)]`.
template <class Mesh>
std::map<typename boost::graph_traits<Mesh>::face_descriptor, int>
strip_segmentation(const Mesh& m, const std::vector<int>& ids_by_polygon)
{
  std::map<typename boost::graph_traits<Mesh>::face_descriptor, int> ids;
  for(auto f : faces(m))
    ids[f] = ids_by_polygon[polygon_of(m, f, strip_points, strip_faces)];
  return ids;
}

template <class Map>
boost::associative_property_map<Map> pmap(Map& m)
{
  return boost::associative_property_map<Map>(m);
}

// Area-weighted mean distance of the face centroids of the strip to its area
// centroid (2, 0.5): centroids (2/3,1/3), (1/3,2/3), (3,1/3), (2,2/3).
const double strip_radius =
  (0.5 * (std::sqrt(65.) + std::sqrt(101.)) / 6 + 1.5 * (std::sqrt(37.) + 1) / 6) / 4;

const double tolerance = 1e-12;

bool psb_available()
{
  const bool ok = std::filesystem::exists(std::string(MESH_SALIENCY_PSB_DIR) + "/off/1.off");
  if(!ok)
    BOOST_TEST_MESSAGE("skipped: the Princeton benchmark data is not in " MESH_SALIENCY_PSB_DIR);
  return ok;
}

} // namespace

// S1 = {f0,f1 | f2,f3}, S2 = {f0 | f1,f2,f3}: see the figure above for the values.
BOOST_AUTO_TEST_CASE_TEMPLATE(strip_pair_a, Mesh, Mesh_types)
{
  const Mesh m = make_mesh<Mesh>(strip_points, strip_faces);
  auto s1 = strip_segmentation(m, {0, 0, 1, 1});
  auto s2 = strip_segmentation(m, {0, 1, 1, 1});

  // Cuts: C1 = {v1, v4} (edge f0|f3), C2 = {v0, v1, v4} (edges f0|f1, f0|f3).
  // Only v0 is off the other cut, at distance 1 from v1: mean 1/5.
  const std::optional<double> cd = MS::cut_discrepancy(m, pmap(s1), pmap(s2));
  BOOST_REQUIRE(cd.has_value());
  BOOST_TEST(*cd == 0.2 / strip_radius, boost::test_tools::tolerance(tolerance));

  // Reference segments {f0} (0.5) fully matched; {f1,f2,f3} (3.5) best matched by
  // {f2,f3} (3): Rm = 0.5/4. Segment {f0,f1} (1) best matched by 0.5: Rf = 0.5/4.
  const MS::Hamming_distance h = MS::hamming_distance(m, pmap(s1), pmap(s2));
  BOOST_TEST(h.rm == 0.125, boost::test_tools::tolerance(tolerance));
  BOOST_TEST(h.rf == 0.125, boost::test_tools::tolerance(tolerance));
  BOOST_TEST(h.hd == 0.125, boost::test_tools::tolerance(tolerance));

  // Disagreeing pairs: (f0,f1), (f1,f2), (f1,f3) of 6; the benchmark divides by 4*1.
  const MS::Rand_index r = MS::rand_index(m, pmap(s1), pmap(s2));
  BOOST_TEST(r.error == 0.5, boost::test_tools::tolerance(tolerance));
  BOOST_TEST(r.ri == 0.5, boost::test_tools::tolerance(tolerance));
  BOOST_TEST(r.benchmark_error == 0.75, boost::test_tools::tolerance(tolerance));

  // By area: E12 = (.5, .5, 0, 0), E21 = (0, 6/7, 1/7, 1/7): GCE = min(1, 8/7)/4,
  // LCE = (0 + .5 + 0 + 0)/4. By count: E12 = (.5,.5,0,0), E21 = (0,2/3,1/3,1/3).
  const MS::Consistency_error c = MS::consistency_error(m, pmap(s1), pmap(s2));
  BOOST_TEST(c.gce == 0.25, boost::test_tools::tolerance(tolerance));
  BOOST_TEST(c.lce == 0.125, boost::test_tools::tolerance(tolerance));
  BOOST_TEST(c.gce_faces == 0.25, boost::test_tools::tolerance(tolerance));
  BOOST_TEST(c.lce_faces == 0.125, boost::test_tools::tolerance(tolerance));
}

// S1 = {f0,f1 | f2,f3}, S3 = {f0,f1,f2 | f3}: the area and count variants differ.
BOOST_AUTO_TEST_CASE_TEMPLATE(strip_pair_b, Mesh, Mesh_types)
{
  const Mesh m = make_mesh<Mesh>(strip_points, strip_faces);
  auto s1 = strip_segmentation(m, {0, 0, 1, 1});
  auto s3 = strip_segmentation(m, {7, 7, 7, 3});

  // C1 = {v1, v4}, C3 = {v1, v4, v5} (f3 meets f0 and f2): only v5 is off the other
  // cut, 3 from v4 (the edge v4v5; v5v1 is sqrt(10)). Mean 3/5.
  const std::optional<double> cd = MS::cut_discrepancy(m, pmap(s1), pmap(s3));
  BOOST_REQUIRE(cd.has_value());
  BOOST_TEST(*cd == 0.6 / strip_radius, boost::test_tools::tolerance(tolerance));

  // {f0,f1,f2} (2.5) best matched by f2 (1.5): Rm = 1/4; {f2,f3} (3) best matched by
  // 1.5: Rf = 1.5/4.
  const MS::Hamming_distance h = MS::hamming_distance(m, pmap(s1), pmap(s3));
  BOOST_TEST(h.rm == 0.25, boost::test_tools::tolerance(tolerance));
  BOOST_TEST(h.rf == 0.375, boost::test_tools::tolerance(tolerance));
  BOOST_TEST(h.hd == 0.3125, boost::test_tools::tolerance(tolerance));

  // Disagreeing pairs: (f2,f3), (f0,f2), (f1,f2).
  const MS::Rand_index r = MS::rand_index(m, pmap(s1), pmap(s3));
  BOOST_TEST(r.error == 0.5, boost::test_tools::tolerance(tolerance));

  // By area: E12 = (0, 0, .5, .5), E21 = (.6, .6, .4, 0): GCE = min(1, 1.6)/4,
  // LCE = .4/4. By count: E12 = (0,0,.5,.5), E21 = (1/3,1/3,2/3,0): LCE = .5/4.
  const MS::Consistency_error c = MS::consistency_error(m, pmap(s1), pmap(s3));
  BOOST_TEST(c.gce == 0.25, boost::test_tools::tolerance(tolerance));
  BOOST_TEST(c.lce == 0.1, boost::test_tools::tolerance(tolerance));
  BOOST_TEST(c.gce_faces == 0.25, boost::test_tools::tolerance(tolerance));
  BOOST_TEST(c.lce_faces == 0.125, boost::test_tools::tolerance(tolerance));

  // Swapping the roles swaps Rm and Rf and leaves the symmetric metrics unchanged.
  const MS::Segmentation_comparison swapped = MS::compare_segmentations(m, pmap(s3), pmap(s1));
  BOOST_TEST(swapped.hamming.rm == h.rf, boost::test_tools::tolerance(tolerance));
  BOOST_TEST(swapped.hamming.rf == h.rm, boost::test_tools::tolerance(tolerance));
  BOOST_TEST(*swapped.cut_discrepancy == *cd, boost::test_tools::tolerance(tolerance));
  BOOST_TEST(swapped.rand.error == r.error, boost::test_tools::tolerance(tolerance));
  BOOST_TEST(swapped.consistency.gce == c.gce, boost::test_tools::tolerance(tolerance));
  BOOST_TEST(swapped.consistency.lce == c.lce, boost::test_tools::tolerance(tolerance));
  BOOST_TEST(swapped.consistency.lce_faces == c.lce_faces, boost::test_tools::tolerance(tolerance));
}

BOOST_AUTO_TEST_CASE_TEMPLATE(relabelled_segmentations_score_zero, Mesh, Mesh_types)
{
  const Mesh m = make_mesh<Mesh>(strip_points, strip_faces);
  auto s = strip_segmentation(m, {0, 1, 1, 2});
  auto relabelled = strip_segmentation(m, {-5, 40, 40, 3});
  const MS::Segmentation_comparison c = MS::compare_segmentations(m, pmap(s), pmap(relabelled));
  BOOST_REQUIRE(c.cut_discrepancy.has_value());
  BOOST_TEST(*c.cut_discrepancy == 0.);
  BOOST_TEST(c.hamming.rm == 0.);
  BOOST_TEST(c.hamming.rf == 0.);
  BOOST_TEST(c.hamming.hd == 0.);
  BOOST_TEST(c.rand.error == 0.);
  BOOST_TEST(c.rand.ri == 1.);
  BOOST_TEST(c.consistency.gce == 0.);
  BOOST_TEST(c.consistency.lce == 0.);
  BOOST_TEST(c.consistency.gce_faces == 0.);
  BOOST_TEST(c.consistency.lce_faces == 0.);
}

BOOST_AUTO_TEST_CASE_TEMPLATE(one_segment_and_one_segment_per_face, Mesh, Mesh_types)
{
  const Mesh m = make_mesh<Mesh>(strip_points, strip_faces);
  auto s = strip_segmentation(m, {0, 0, 1, 1});
  auto single = strip_segmentation(m, {4, 4, 4, 4});
  auto each = strip_segmentation(m, {0, 1, 2, 3});

  // No cut on one side: undefined.
  BOOST_TEST(!MS::cut_discrepancy(m, pmap(s), pmap(single)).has_value());
  BOOST_TEST(!MS::cut_discrepancy(m, pmap(single), pmap(single)).has_value());

  // Everything in one segment: Rm = 0 (each reference segment lies inside it),
  // Rf = 1 - the largest reference segment's area share = 1 - 3/4.
  const MS::Hamming_distance h = MS::hamming_distance(m, pmap(single), pmap(s));
  BOOST_TEST(h.rm == 0., boost::test_tools::tolerance(tolerance));
  BOOST_TEST(h.rf == 0.25, boost::test_tools::tolerance(tolerance));

  // Pairs split by s: 4 of 6.
  BOOST_TEST(MS::rand_index(m, pmap(single), pmap(s)).error == 4. / 6,
             boost::test_tools::tolerance(tolerance));
  // Pairs joined by s: 2 of 6.
  BOOST_TEST(MS::rand_index(m, pmap(each), pmap(s)).error == 2. / 6,
             boost::test_tools::tolerance(tolerance));

  // One refines the other: all consistency errors are 0.
  for(const MS::Consistency_error& c : {MS::consistency_error(m, pmap(single), pmap(s)),
                                        MS::consistency_error(m, pmap(s), pmap(each))})
  {
    BOOST_TEST(c.gce == 0.);
    BOOST_TEST(c.lce == 0.);
    BOOST_TEST(c.gce_faces == 0.);
    BOOST_TEST(c.lce_faces == 0.);
  }

  // Every face its own segment against s: every interior edge is cut, C = {v0, v1, v4, v5}.
  // v0 is 1 from v1, v5 is 3 from v4: (1 + 3) / (2 + 4).
  const std::optional<double> cd = MS::cut_discrepancy(m, pmap(each), pmap(s));
  BOOST_REQUIRE(cd.has_value());
  BOOST_TEST(*cd == 4. / 6 / strip_radius, boost::test_tools::tolerance(tolerance));
}

BOOST_AUTO_TEST_CASE_TEMPLATE(vectors_and_evaluator_agree_with_maps, Mesh, Mesh_types)
{
  const Mesh m = make_mesh<Mesh>(strip_points, strip_faces);
  auto s1 = strip_segmentation(m, {0, 0, 1, 1});
  auto s2 = strip_segmentation(m, {0, 1, 1, 1});
  const auto fim = CGAL::get_initialized_face_index_map(m);
  std::vector<long> v1(num_faces(m)), v2(num_faces(m));
  for(auto f : faces(m))
  {
    v1[get(fim, f)] = s1[f];
    v2[get(fim, f)] = s2[f];
  }
  const MS::Segmentation_comparison from_maps = MS::compare_segmentations(m, pmap(s1), pmap(s2));
  const MS::Segmentation_comparison from_vectors = MS::compare_segmentations(m, v1, v2);
  const MS::Segmentation_evaluator evaluator(m);
  const MS::Segmentation_comparison from_evaluator =
    evaluator.compare(evaluator.segmentation(v1), evaluator.segmentation(m, pmap(s2)));
  BOOST_TEST(evaluator.number_of_faces() == 4u);
  BOOST_TEST(evaluator.area() == 4., boost::test_tools::tolerance(tolerance));
  BOOST_TEST(evaluator.average_radius() == strip_radius, boost::test_tools::tolerance(tolerance));
  BOOST_TEST(evaluator.segmentation(v2).number_of_cut_vertices() == 3u);
  for(const MS::Segmentation_comparison& c : {from_vectors, from_evaluator})
  {
    BOOST_TEST(*c.cut_discrepancy == *from_maps.cut_discrepancy);
    BOOST_TEST(c.hamming.hd == from_maps.hamming.hd);
    BOOST_TEST(c.rand.error == from_maps.rand.error);
    BOOST_TEST(c.consistency.gce == from_maps.consistency.gce);
    BOOST_TEST(c.consistency.lce_faces == from_maps.consistency.lce_faces);
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(invalid_input_throws, Mesh, Mesh_types)
{
  const Mesh m = make_mesh<Mesh>(strip_points, strip_faces);
  const std::vector<int> ok(4, 0), short_ids(3, 0), long_ids(5, 0);
  BOOST_CHECK_THROW(MS::compare_segmentations(m, ok, short_ids), std::invalid_argument);
  BOOST_CHECK_THROW(MS::rand_index(m, long_ids, ok), std::invalid_argument);
  BOOST_CHECK_THROW(MS::Segmentation_evaluator(m).segmentation(short_ids), std::invalid_argument);

  const Mesh empty;
  const std::vector<int> none;
  BOOST_CHECK_THROW(MS::hamming_distance(empty, none, none), std::invalid_argument);
  BOOST_CHECK_THROW(MS::rand_index(empty, none, none), std::invalid_argument);
  BOOST_CHECK_THROW(MS::Segmentation_evaluator{empty}, std::invalid_argument);

  const Mesh quads = make_mesh<Mesh>(strip_points, {{0, 1, 4, 3}, {1, 2, 5, 4}});
  const std::vector<int> two = {0, 1};
  BOOST_CHECK_THROW(MS::cut_discrepancy(quads, two, two), std::invalid_argument);
  BOOST_CHECK_THROW(MS::consistency_error(quads, two, two), std::invalid_argument);

  // All points on a line: zero area, no length unit for CD nor area for HD.
  const Mesh flat = make_mesh<Mesh>({Point(0, 0, 0), Point(1, 0, 0), Point(2, 0, 0), Point(3, 0, 0)},
                                    {{0, 1, 2}, {0, 2, 3}});
  BOOST_CHECK_THROW(MS::hamming_distance(flat, two, two), std::invalid_argument);
  // ... but the Rand index does not need the geometry.
  BOOST_TEST(MS::rand_index(flat, two, std::vector<int>{3, 3}).error == 1.);
}

// The benchmark's own evaluator on the development split (prediction first).
BOOST_AUTO_TEST_CASE_TEMPLATE(princeton_reference_values, Mesh, Mesh_types)
{
  if(!psb_available())
    return;
  struct Reference
  {
    int model, prediction, reference;
    double cd, hd, rm, rf, ri_benchmark, ri_exact, gce_faces, lce_faces, gce, lce;
  };
  const std::vector<Reference> references = {
    {1, 0, 1, 0.124176, 0.12403, 0.0805103, 0.167551, 0.0613007, 0.0612942, 0.169579, 0.106244,
     0.150408, 0.0911961},
    {181, 0, 2, 0.268568, 0.190845, 0.15273, 0.22896, 0.150593, -1, 0.235577, 0.0349262,
     0.235979, 0.0351324}};
  const auto relative = boost::test_tools::tolerance(1e-4);
  for(const Reference& r : references)
  {
    const std::string dir = MESH_SALIENCY_PSB_DIR;
    const std::string model = std::to_string(r.model);
    Mesh m;
    BOOST_REQUIRE(CGAL::IO::read_polygon_mesh(dir + "/off/" + model + ".off", m));
    // The .seg lines follow the file's face order, which is faces(m) order (see test_seg_io).
    std::map<typename boost::graph_traits<Mesh>::face_descriptor, std::size_t> s1, s2;
    BOOST_REQUIRE(MS::read_seg(dir + "/seg/" + model + "/" + model + "_" +
                                 std::to_string(r.prediction) + ".seg", m, pmap(s1)) > 1);
    BOOST_REQUIRE(MS::read_seg(dir + "/seg/" + model + "/" + model + "_" +
                                 std::to_string(r.reference) + ".seg", m, pmap(s2)) > 1);
    const MS::Segmentation_comparison c = MS::compare_segmentations(m, pmap(s1), pmap(s2));
    BOOST_TEST_CONTEXT("model " << r.model)
    {
      BOOST_REQUIRE(c.cut_discrepancy.has_value());
      BOOST_TEST(*c.cut_discrepancy == r.cd, relative);
      BOOST_TEST(c.hamming.hd == r.hd, relative);
      BOOST_TEST(c.hamming.rm == r.rm, relative);
      BOOST_TEST(c.hamming.rf == r.rf, relative);
      BOOST_TEST(c.rand.benchmark_error == r.ri_benchmark, relative);
      if(r.ri_exact > 0)
        BOOST_TEST(c.rand.error == r.ri_exact, relative);
      BOOST_TEST(c.consistency.gce_faces == r.gce_faces, relative);
      BOOST_TEST(c.consistency.lce_faces == r.lce_faces, relative);
      BOOST_TEST(c.consistency.gce == r.gce, relative);
      BOOST_TEST(c.consistency.lce == r.lce, relative);
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()
