// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

// A corpus of bad and unusual inputs, all generated here: for each, the vertex saliency,
// the segmentation, the part saliency and the benchmark metrics are run on a Surface_mesh
// and on a Polyhedron_3, and the documented outcome is checked: either a std::invalid_argument
// (or Seg_io_error) whose message names the problem, with nothing written, or a valid result
// (saliency finite in [0, 1], every face in a segment with an id in range, every id used,
// every segment edge-connected, metrics in their ranges).

#include <boost/test/unit_test.hpp>
#include <boost/mpl/list.hpp>

#include "test_meshes.h"

#include <CGAL/Mesh_saliency/Part_saliency.h>
#include <CGAL/Mesh_saliency/evaluation.h>
#include <CGAL/Mesh_saliency/seg_io.h>
#include <CGAL/mesh_saliency.h>
#include <CGAL/saliency_segmentation.h>

#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <type_traits>
#include <unistd.h>
#include <vector>

// One suite per file, named after the file: CTest runs it alone (--run_test=test_robustness).
BOOST_AUTO_TEST_SUITE(test_robustness)

using namespace test_meshes;
namespace ms = CGAL::Mesh_saliency;
namespace msp = CGAL::Mesh_saliency::parameters;

typedef boost::mpl::list<Surface_mesh, Polyhedron> Mesh_types;

namespace {

const double inf = std::numeric_limits<double>::infinity();
const double not_a_number = std::numeric_limits<double>::quiet_NaN();

// ------------------------------------------------------------------ building inputs

// A polygon soup: any polygon size, possibly unused points.
struct Soup
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::vector<std::size_t>> polygons;
};

Soup soup_of(const Shape& s)
{
  Soup out;
  out.points = s.points;
  for(const auto& t : s.triangles)
    out.polygons.push_back({t[0], t[1], t[2]});
  return out;
}

// Appends `b` to `a`, shifted by `offset` along x.
void append(Soup& a, const Soup& b, double offset = 0)
{
  const std::size_t base = a.points.size();
  for(auto p : b.points)
    a.points.push_back({p[0] + offset, p[1], p[2]});
  for(auto polygon : b.polygons)
  {
    for(std::size_t& v : polygon)
      v += base;
    a.polygons.push_back(polygon);
  }
}

Soup scaled(Soup s, double factor)
{
  for(auto& p : s.points)
    for(double& x : p)
      x *= factor;
  return s;
}

template <class Mesh>
Mesh from_soup(const Soup& s)
{
  std::vector<Kernel::Point_3> points;
  for(const auto& p : s.points)
    points.emplace_back(p[0], p[1], p[2]);
  Mesh m;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, s.polygons, m);
  BOOST_REQUIRE_EQUAL(num_faces(m), s.polygons.size());
  BOOST_REQUIRE_EQUAL(num_vertices(m), s.points.size()); // unused points become isolated vertices
  return m;
}

Soup tetrahedron()
{
  return Soup{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}};
}

Soup single_triangle() { return Soup{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {{0, 1, 2}}}; }

Soup cube_of_quads()
{
  return Soup{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}},
              {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}};
}

// A pentagon with a triangle fan around it: mostly triangles, one polygon.
Soup triangles_and_a_pentagon()
{
  Soup s;
  for(int i = 0; i < 5; ++i)
    s.points.push_back({std::cos(2 * pi * i / 5), std::sin(2 * pi * i / 5), 0});
  for(int i = 0; i < 5; ++i)
    s.points.push_back({2 * std::cos(2 * pi * (i + 0.5) / 5), 2 * std::sin(2 * pi * (i + 0.5) / 5), 0.3});
  s.polygons.push_back({0, 1, 2, 3, 4});
  for(std::size_t i = 0; i < 5; ++i)
    s.polygons.push_back({i, 5 + i, (i + 1) % 5});
  return s;
}

// A flat disc of `rings` rings of triangles around its centre: open, one border.
Soup disc(int rings, int sectors)
{
  Soup s;
  s.points.push_back({0, 0, 0});
  for(int r = 1; r <= rings; ++r)
    for(int t = 0; t < sectors; ++t)
      s.points.push_back({r * std::cos(2 * pi * t / sectors), r * std::sin(2 * pi * t / sectors), 0.05 * r * r});
  auto id = [sectors](int r, int t) { return std::size_t(1 + (r - 1) * sectors + (t + sectors) % sectors); };
  for(int t = 0; t < sectors; ++t)
    s.polygons.push_back({0, id(1, t), id(1, t + 1)});
  for(int r = 1; r < rings; ++r)
    for(int t = 0; t < sectors; ++t)
    {
      s.polygons.push_back({id(r, t), id(r + 1, t), id(r + 1, t + 1)});
      s.polygons.push_back({id(r, t), id(r + 1, t + 1), id(r, t + 1)});
    }
  return s;
}

// A bumpy grid with three rectangular holes (several borders).
Soup grid_with_holes()
{
  const Shape g = grid(16, 16, 1.0, [](double x, double y) { return 2 * std::exp(-((x - 8) * (x - 8) + (y - 8) * (y - 8)) / 6); });
  Soup s;
  s.points = g.points;
  for(std::size_t t = 0; t < g.triangles.size(); ++t)
  {
    const std::size_t cell = t / 2, i = cell % 16, j = cell / 16;
    const bool hole = (i >= 2 && i < 5 && j >= 2 && j < 4) || (i >= 10 && i < 13 && j >= 11 && j < 14) ||
                      (i == 7 && j == 7);
    if(!hole)
      s.polygons.push_back({g.triangles[t][0], g.triangles[t][1], g.triangles[t][2]});
  }
  return s;
}

// An icosphere in which one triangle (a, b, c) is split at the midpoint m of its edge ab
// into (a, m, c) and (m, b, c), plus the zero-area sliver (a, b, m) glued to the neighbour
// across ab: a closed manifold mesh with one face of zero area.
Soup sphere_with_a_zero_area_face()
{
  Soup s = soup_of(ms::make_icosphere(2));
  const auto t = s.polygons[0];
  const std::size_t a = t[0], b = t[1], c = t[2];
  std::array<double, 3> m;
  for(int i = 0; i < 3; ++i)
    m[i] = 0.5 * (s.points[a][i] + s.points[b][i]);
  s.points.push_back(m);
  const std::size_t mi = s.points.size() - 1;
  s.polygons[0] = {a, mi, c};
  s.polygons.push_back({mi, b, c});
  s.polygons.push_back({a, b, mi});
  return s;
}

// Every face has zero area: the points lie on a line.
Soup collinear_strip()
{
  return Soup{{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}}, {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}}};
}

// A capsule squeezed to a needle: every face is a sliver of aspect ratio ~1e8.
Soup needle_capsule()
{
  Soup s = soup_of(capsule(1.0, 4.0, 16, 4, 8));
  for(auto& p : s.points)
  {
    p[0] *= 1e-8;
    p[1] *= 1e-8;
  }
  return s;
}

// A sphere cut open along a seam by duplicating the seam's vertices, plus isolated points
// (one a copy of a mesh vertex).
Soup seam_and_isolated_points()
{
  Soup s = soup_of(ms::make_icosphere(2));
  const std::size_t n = s.points.size();
  // faces on the positive-x side use copies of the vertices with x > 0.5
  std::map<std::size_t, std::size_t> copy_of;
  for(auto& polygon : s.polygons)
  {
    bool right = true;
    for(std::size_t v : polygon)
      right = right && s.points[v][0] > 0.3;
    if(!right)
      continue;
    for(std::size_t& v : polygon)
    {
      auto it = copy_of.find(v);
      if(it == copy_of.end())
      {
        s.points.push_back(s.points[v]);
        it = copy_of.emplace(v, s.points.size() - 1).first;
      }
      v = it->second;
    }
  }
  BOOST_REQUIRE(!copy_of.empty());
  s.points.push_back(s.points[0]);   // isolated duplicate of vertex 0
  s.points.push_back({5, 5, 5});     // isolated, far away
  BOOST_REQUIRE_GT(s.points.size(), n + 2);
  return s;
}

Soup several_components()
{
  Soup s = soup_of(ms::make_limbed_sphere(3, {{{1, 0, 0}, 0.4, 1.0}}));
  append(s, tetrahedron(), 5);
  append(s, tetrahedron(), 8);
  append(s, single_triangle(), 11);
  append(s, disc(3, 8), 15);
  return s;
}

// ------------------------------------------------------------------ checking outcomes

// Expects `f()` to throw std::invalid_argument with `words` in its message.
template <class F>
void check_invalid_argument(F f, const std::string& words)
{
  try
  {
    f();
    BOOST_ERROR("no std::invalid_argument, expected one about '" << words << "'");
  }
  catch(const std::invalid_argument& e)
  {
    BOOST_TEST_INFO("message: " << e.what());
    BOOST_TEST(std::string(e.what()).find(words) != std::string::npos);
  }
}

// The documented outcome of each function on one input: a message fragment of the expected
// std::invalid_argument, or empty for a valid result.
struct Expected
{
  std::string saliency_error;
  std::string segmentation_error;
  std::string evaluation_error;
};

template <class Mesh>
using Vertex_map = std::map<typename boost::graph_traits<Mesh>::vertex_descriptor, double>;
template <class Mesh>
using Face_map = std::map<typename boost::graph_traits<Mesh>::face_descriptor, std::size_t>;

// Faces reachable from each other through interior edges, among those with `member(f)`.
template <class Mesh, class Member>
std::size_t number_of_face_components(const Mesh& m, const Member& member)
{
  using face_descriptor = typename boost::graph_traits<Mesh>::face_descriptor;
  std::set<face_descriptor> seen;
  std::size_t count = 0;
  for(face_descriptor f : faces(m))
  {
    if(!member(f) || seen.count(f))
      continue;
    ++count;
    std::vector<face_descriptor> stack{f};
    seen.insert(f);
    while(!stack.empty())
    {
      const face_descriptor g = stack.back();
      stack.pop_back();
      for(auto h : halfedges_around_face(halfedge(g, m), m))
      {
        const face_descriptor o = face(opposite(h, m), m);
        if(o != boost::graph_traits<Mesh>::null_face() && member(o) && seen.insert(o).second)
          stack.push_back(o);
      }
    }
  }
  return count;
}

// Runs everything on `m` and checks the outcomes; returns the segment ids in face order
// (empty when the segmentation is expected to throw).
template <class Mesh, class NP = CGAL::parameters::Default_named_parameters>
std::vector<std::size_t> check_all(const Mesh& m, const Expected& expected, const NP& np = NP())
{
  using vertex_descriptor = typename boost::graph_traits<Mesh>::vertex_descriptor;
  using face_descriptor = typename boost::graph_traits<Mesh>::face_descriptor;
  const std::size_t n = num_faces(m);
  const std::size_t unset = 999999;

  // vertex saliency
  Vertex_map<Mesh> saliency;
  for(vertex_descriptor v : vertices(m))
    saliency[v] = -1;
  auto saliency_map = boost::make_assoc_property_map(saliency);
  if(!expected.saliency_error.empty())
  {
    check_invalid_argument([&] { ms::vertex_saliency_values(m, saliency_map, np); }, expected.saliency_error);
    for(const auto& [v, s] : saliency)
      BOOST_REQUIRE(s == -1.0); // nothing written
    check_invalid_argument([&] { ms::Part_saliency<Mesh> part(m, np); }, expected.saliency_error);
  }
  else
  {
    const auto [lo, hi] = ms::vertex_saliency_values(m, saliency_map, np);
    double min = inf, max = -inf;
    for(vertex_descriptor v : vertices(m))
    {
      const double s = saliency[v];
      BOOST_REQUIRE_MESSAGE(std::isfinite(s) && s >= 0 && s <= 1, "saliency " << s << " not in [0, 1]");
      if(halfedge(v, m) == boost::graph_traits<Mesh>::null_halfedge())
        BOOST_REQUIRE_EQUAL(s, 0.0); // isolated vertex
      min = (std::min)(min, s);
      max = (std::max)(max, s);
    }
    if(n == 0)
    {
      BOOST_TEST(lo == 0.0);
      BOOST_TEST(hi == 0.0);
    }
    else
    {
      BOOST_TEST(lo == min);
      BOOST_TEST(hi == max);
    }

    // part saliency of the whole mesh, grown face by face, then emptied
    ms::Part_saliency<Mesh> part(m, np);
    for(face_descriptor f : faces(m))
    {
      const double with = part.saliency_with(f);
      BOOST_REQUIRE(std::isfinite(with) && with >= 0 && with <= 1);
      part.insert(f);
      for(double x : {part.saliency(), part.protrusion_degree(), part.relative_size(), part.boundary_strength()})
        BOOST_REQUIRE_MESSAGE(std::isfinite(x) && x >= 0 && x <= 1, "part factor " << x << " not in [0, 1]");
      BOOST_REQUIRE_EQUAL(part.saliency_with(f) >= 0, true);
    }
    BOOST_TEST(part.size() == n);
    for(face_descriptor f : faces(m))
      part.remove(f);
    BOOST_TEST(part.size() == 0u);
    BOOST_TEST(part.saliency() == 0.0);
  }

  // segmentation
  Face_map<Mesh> ids;
  for(face_descriptor f : faces(m))
    ids[f] = unset;
  auto ids_map = boost::make_assoc_property_map(ids);
  std::vector<std::size_t> in_face_order;
  if(!expected.segmentation_error.empty())
  {
    check_invalid_argument([&] { ms::segmentation_via_saliency_values(m, ids_map, np); }, expected.segmentation_error);
    for(const auto& [f, id] : ids)
      BOOST_REQUIRE_EQUAL(id, unset); // nothing written
  }
  else
  {
    const std::size_t count = ms::segmentation_via_saliency_values(m, ids_map, np);
    const std::size_t components = number_of_face_components(m, [](face_descriptor) { return true; });
    BOOST_TEST_MESSAGE(count << " segments, " << components << " components, " << n << " faces");
    if(n == 0)
      BOOST_TEST(count == 0u);
    else
    {
      BOOST_TEST(count >= components);
      const std::size_t budget = CGAL::parameters::choose_parameter(
          CGAL::parameters::get_parameter(np, ms::internal_np::number_of_segments), std::size_t(16));
      BOOST_TEST(count <= (std::max)(budget, components));
    }
    std::set<std::size_t> used;
    for(face_descriptor f : faces(m))
    {
      BOOST_REQUIRE_LT(ids[f], count); // assigned, in range
      used.insert(ids[f]);
      in_face_order.push_back(ids[f]);
    }
    BOOST_TEST(used.size() == count); // every id is used
    for(std::size_t s = 0; s < count; ++s)
      BOOST_TEST(number_of_face_components(m, [&](face_descriptor f) { return ids[f] == s; }) == 1u,
                 "segment " << s << " is not edge-connected");

    // the same from the saliency computed above: the two entry points agree
    if(expected.saliency_error.empty())
    {
      Face_map<Mesh> again;
      BOOST_TEST(ms::segmentation_from_saliency_values(m, saliency_map, boost::make_assoc_property_map(again), np) == count);
      for(face_descriptor f : faces(m))
        BOOST_REQUIRE_EQUAL(again[f], ids[f]);
    }
  }

  // evaluation: the segmentation against itself and against a single segment
  Face_map<Mesh> one;
  for(face_descriptor f : faces(m))
    one[f] = 7;
  const auto one_map = boost::make_assoc_property_map(one);
  const auto& seg_map = expected.segmentation_error.empty() ? ids_map : one_map;
  if(!expected.evaluation_error.empty())
  {
    check_invalid_argument([&] { ms::compare_segmentations(m, seg_map, one_map); }, expected.evaluation_error);
    check_invalid_argument([&] { ms::Segmentation_evaluator e(m); }, expected.evaluation_error);
  }
  else
  {
    const ms::Segmentation_comparison self = ms::compare_segmentations(m, seg_map, seg_map);
    BOOST_TEST((!self.cut_discrepancy || *self.cut_discrepancy == 0.0));
    BOOST_TEST(self.hamming.hd == 0.0);
    BOOST_TEST(self.rand.error == 0.0);
    BOOST_TEST(self.consistency.gce == 0.0);
    BOOST_TEST(self.consistency.lce_faces == 0.0);

    const ms::Segmentation_comparison c = ms::compare_segmentations(m, seg_map, one_map);
    BOOST_TEST(!c.cut_discrepancy); // the single segment has no cut
    BOOST_TEST(c.hamming.rf == 0.0); // the segmentation refines the single segment
    BOOST_TEST((c.hamming.rm >= 0 && c.hamming.rm < 1));
    BOOST_TEST(c.consistency.gce == 0.0);
    // 1 - RI: the fraction of face pairs the segmentation separates
    std::map<std::size_t, double> size_of;
    for(face_descriptor f : faces(m))
      size_of[get(seg_map, f)] += 1;
    double together = 0;
    for(const auto& [s, k] : size_of)
      together += k * (k - 1) / 2;
    const double pairs = double(n) * double(n - 1) / 2;
    BOOST_TEST(c.rand.error == (n < 2 ? 0.0 : 1 - together / pairs), boost::test_tools::tolerance(1e-12));
  }
  return in_face_order;
}

// A file in the temporary directory, removed at the end of the test.
struct Temporary_file
{
  std::string path;
  explicit Temporary_file(const std::string& name)
    : path((std::filesystem::temp_directory_path() / ("mesh_saliency_robustness_" + std::to_string(::getpid()) + "_" + name))
             .string())
  {}
  ~Temporary_file() { std::remove(path.c_str()); }
  Temporary_file(const Temporary_file&) = delete;
  Temporary_file& operator=(const Temporary_file&) = delete;
  void write(const std::string& text) const
  {
    std::ofstream out(path, std::ios::binary);
    out << text;
  }
};

const Expected valid{};
const Expected not_triangles{"not a triangle", "not a triangle", "not a triangle mesh"};
const Expected not_finite{"not a finite number", "not a finite number", "not finite"};

} // namespace

// ------------------------------------------------------------------ the corpus

BOOST_AUTO_TEST_CASE_TEMPLATE(quads_and_polygons_are_refused, Mesh, Mesh_types)
{
  check_all(from_soup<Mesh>(cube_of_quads()), not_triangles);
  check_all(from_soup<Mesh>(triangles_and_a_pentagon()), not_triangles);
}

BOOST_AUTO_TEST_CASE_TEMPLATE(open_meshes, Mesh, Mesh_types)
{
  check_all(from_soup<Mesh>(disc(6, 12)), valid);
  check_all(from_soup<Mesh>(grid_with_holes()), valid);
}

BOOST_AUTO_TEST_CASE_TEMPLATE(several_connected_components, Mesh, Mesh_types)
{
  const Soup s = several_components();
  const Mesh m = from_soup<Mesh>(s);
  const std::vector<std::size_t> ids = check_all(m, valid);
  // no segment spans two components: the faces of each appended piece have their own ids
  const std::size_t first = s.polygons.size() - 4 - 4 - 1 - disc(3, 8).polygons.size();
  std::vector<std::set<std::size_t>> ids_of_piece(5);
  const std::size_t ends[5] = {first, first + 4, first + 8, first + 9, s.polygons.size()};
  for(std::size_t f = 0, piece = 0; f < ids.size(); ++f)
  {
    while(f >= ends[piece]) ++piece;
    ids_of_piece[piece].insert(ids[f]);
  }
  for(std::size_t a = 0; a < 5; ++a)
    for(std::size_t b = a + 1; b < 5; ++b)
      for(std::size_t id : ids_of_piece[a])
        BOOST_TEST(ids_of_piece[b].count(id) == 0u);
}

BOOST_AUTO_TEST_CASE_TEMPLATE(zero_area_and_needle_faces, Mesh, Mesh_types)
{
  check_all(from_soup<Mesh>(sphere_with_a_zero_area_face()), valid);
  check_all(from_soup<Mesh>(needle_capsule()), valid);
  // three distinct vertices at one point
  Soup point_face = tetrahedron();
  append(point_face, Soup{{{3, 3, 3}, {3, 3, 3}, {3, 3, 3}}, {{0, 1, 2}}});
  check_all(from_soup<Mesh>(point_face), valid);
  // nothing but zero-area faces: saliency and segmentation work, the metrics have no area
  const Mesh flat = from_soup<Mesh>(collinear_strip());
  check_all(flat, Expected{"", "", "area is zero"});
  Vertex_map<Mesh> s;
  ms::vertex_saliency_values(flat, boost::make_assoc_property_map(s));
  for(const auto& [v, x] : s)
    BOOST_TEST(x == 0.0); // no normal, no area, no crown extent: nothing is salient
}

BOOST_AUTO_TEST_CASE_TEMPLATE(duplicated_and_isolated_vertices, Mesh, Mesh_types)
{
  const Soup s = seam_and_isolated_points();
  const Mesh m = from_soup<Mesh>(s);
  BOOST_TEST(!CGAL::is_closed(m)); // the seam is a border
  check_all(m, valid);
  // only isolated vertices: no face at all
  const Mesh points_only = from_soup<Mesh>(Soup{{{0, 0, 0}, {1, 1, 1}}, {}});
  check_all(points_only, Expected{"", "", "no face"});
}

BOOST_AUTO_TEST_CASE_TEMPLATE(empty_single_triangle_and_tetrahedron, Mesh, Mesh_types)
{
  check_all(Mesh(), Expected{"", "", "no face"});
  BOOST_TEST(check_all(from_soup<Mesh>(single_triangle()), valid) == std::vector<std::size_t>{0});
  const std::vector<std::size_t> tet = check_all(from_soup<Mesh>(tetrahedron()), valid);
  BOOST_TEST(tet.size() == 4u);
}

BOOST_AUTO_TEST_CASE_TEMPLATE(tiny_and_huge_coordinates, Mesh, Mesh_types)
{
  const Soup unit = soup_of(ms::make_limbed_sphere(3, {{{0, 0, 1}, 0.4, 1.0}, {{1, 0, 0}, 0.35, 0.8}}));
  const Mesh reference_mesh = from_soup<Mesh>(unit);
  const std::vector<std::size_t> reference_ids = check_all(reference_mesh, valid);
  Vertex_map<Mesh> reference;
  ms::vertex_saliency_values(reference_mesh, boost::make_assoc_property_map(reference));
  std::vector<double> reference_values;
  for(auto v : vertices(reference_mesh))
    reference_values.push_back(reference[v]);

  // The saliency is scale-invariant: tiny and huge meshes give the unit values up to rounding,
  // also where products of coordinates would underflow (1e-170) or overflow (1e160) double.
  // The metrics compute areas directly: there, no area or an infinite one is a clear error.
  const std::pair<double, Expected> scales[] = {{1e-12, valid},
                                                {1e12, valid},
                                                {1e-170, Expected{"", "", "area is zero"}},
                                                {1e160, Expected{"", "", "not finite"}}};
  for(const auto& [factor, expected] : scales)
  {
    BOOST_TEST_CONTEXT("scale " << factor)
    {
      const Mesh m = from_soup<Mesh>(scaled(unit, factor));
      const std::vector<std::size_t> ids = check_all(m, expected);
      Vertex_map<Mesh> s;
      ms::vertex_saliency_values(m, boost::make_assoc_property_map(s));
      std::size_t i = 0;
      for(auto v : vertices(m))
        BOOST_REQUIRE_SMALL(s[v] - reference_values[i++], 1e-9);
      BOOST_TEST(ids == reference_ids, boost::test_tools::per_element());
    }
  }
  // Far from the origin: 1e12 + O(1) coordinates keep about 4 significant digits.
  Soup far = unit;
  for(auto& p : far.points)
    p[0] += 1e12;
  check_all(from_soup<Mesh>(far), valid);
  // One vertex of a face 1e200 away: finite nonsense, no NaN; as an isolated vertex, no effect.
  Soup outlier = unit;
  outlier.points[0] = {1e200, 0, 0};
  check_all(from_soup<Mesh>(outlier), Expected{"", "", "not finite"});
  Soup lonely = unit;
  lonely.points.push_back({1e300, -1e300, 1e300});
  const Mesh lonely_mesh = from_soup<Mesh>(lonely);
  check_all(lonely_mesh, valid);
  Vertex_map<Mesh> s;
  ms::vertex_saliency_values(lonely_mesh, boost::make_assoc_property_map(s));
  std::size_t i = 0;
  for(auto v : vertices(lonely_mesh))
    if(i < reference_values.size())
      BOOST_REQUIRE_EQUAL(s[v], reference_values[i++]);
}

BOOST_AUTO_TEST_CASE_TEMPLATE(nan_and_infinite_coordinates, Mesh, Mesh_types)
{
  for(double bad : {not_a_number, inf, -inf})
  {
    BOOST_TEST_CONTEXT("coordinate " << bad)
    {
      Soup s = tetrahedron();
      s.points[2][1] = bad;
      check_all(from_soup<Mesh>(s), not_finite);
      // in an isolated vertex: the saliency still refuses it, the metrics do not look at it
      Soup t = tetrahedron();
      t.points.push_back({0, bad, 0});
      check_all(from_soup<Mesh>(t), Expected{"not a finite number", "not a finite number", ""});
    }
  }
}

BOOST_AUTO_TEST_CASE_TEMPLATE(saliency_values_outside_the_unit_interval, Mesh, Mesh_types)
{
  // segmentation_from_saliency_values() takes any finite values; NaN and infinities are refused
  const Mesh m = from_soup<Mesh>(soup_of(ms::make_limbed_sphere(3, {{{0, 0, 1}, 0.4, 1.0}})));
  Face_map<Mesh> ids;
  for(double value : {-5.0, 0.0, 1.0, 40.0, 1e300})
  {
    Vertex_map<Mesh> s;
    std::size_t k = 0;
    for(auto v : vertices(m))
      s[v] = (k++ % 7 == 0) ? value : 0.5;
    const std::size_t count =
        ms::segmentation_from_saliency_values(m, boost::make_assoc_property_map(s), boost::make_assoc_property_map(ids));
    BOOST_TEST(count >= 1u);
    for(auto f : faces(m))
      BOOST_REQUIRE_LT(ids.at(f), count);
  }
  for(double value : {not_a_number, inf, -inf})
  {
    Vertex_map<Mesh> s;
    for(auto v : vertices(m))
      s[v] = 0.2;
    s[*vertices(m).begin()] = value;
    check_invalid_argument([&] {
      ms::segmentation_from_saliency_values(m, boost::make_assoc_property_map(s), boost::make_assoc_property_map(ids));
    }, "saliency value is not a finite number");
  }
}

// What CGAL's OFF readers do with non-manifold input, and what the package then gives.
BOOST_AUTO_TEST_CASE_TEMPLATE(non_manifold_off_files, Mesh, Mesh_types)
{
  constexpr bool is_polyhedron = std::is_same<Mesh, Polyhedron>::value;
  struct Case
  {
    const char* name;
    const char* off;
    bool surface_mesh_reads, polyhedron_reads; // CGAL::IO::read_polygon_mesh() succeeds
    std::size_t repaired_faces; // faces after PMP::IO::read_polygon_mesh's repair and orientation
  };
  const Case cases[] = {
    // three triangles around one edge (0, 1)
    {"non-manifold edge", "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n", false, false, 3},
    // two triangles sharing only vertex 0 (a bowtie): both mesh types represent it
    {"non-manifold vertex", "OFF\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n-1 0 0\n-1 -1 0\n3 0 1 2\n3 0 3 4\n", true, true, 2},
    // two closed fans glued at their apex (two cones tip to tip)
    {"pinched vertex of two cones", "OFF\n7 6 0\n0 0 0\n1 0 1\n-1 1 1\n-1 -1 1\n1 0 -1\n-1 1 -1\n-1 -1 -1\n"
                                    "3 0 1 2\n3 0 2 3\n3 0 3 1\n3 0 5 4\n3 0 6 5\n3 0 4 6\n", false, false, 6},
    // two triangles with the same directed edge (0, 1): inconsistent orientation
    {"inconsistent orientation", "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n3 0 1 2\n3 0 1 3\n", false, false, 2},
    // a face using a vertex twice
    {"repeated vertex in a face", "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n3 1 1 3\n", false, true, 1},
  };
  for(const Case& c : cases)
  {
    BOOST_TEST_CONTEXT(c.name)
    {
      const Temporary_file file("non_manifold.off");
      file.write(c.off);
      Mesh direct;
      const bool read = CGAL::IO::read_polygon_mesh(file.path, direct);
      BOOST_TEST(read == (is_polyhedron ? c.polyhedron_reads : c.surface_mesh_reads));
      if(read)
      {
        BOOST_TEST_MESSAGE("read directly: " << num_faces(direct) << " faces, " << num_vertices(direct) << " vertices");
        check_all(direct, valid);
      }
      // PMP's reader repairs and orients the soup (non-manifold vertices and edges are
      // duplicated, degenerate faces removed): the result is a valid input
      Mesh repaired;
      BOOST_REQUIRE(CGAL::Polygon_mesh_processing::IO::read_polygon_mesh(file.path, repaired));
      BOOST_TEST(num_faces(repaired) == c.repaired_faces);
      check_all(repaired, valid);
    }
  }
}

// A Surface_mesh with removed faces still in memory (no collect_garbage()): its index maps
// are not onto [0, n), which the package must notice rather than index out of bounds.
BOOST_AUTO_TEST_CASE(surface_mesh_with_garbage)
{
  Surface_mesh m = from_soup<Surface_mesh>(soup_of(ms::make_icosphere(2)));
  std::size_t k = 0;
  std::vector<Surface_mesh::Face_index> doomed;
  for(auto f : faces(m))
    if(k++ % 9 == 0) doomed.push_back(f);
  for(auto f : doomed)
    CGAL::Euler::remove_face(halfedge(f, m), m);
  BOOST_REQUIRE(m.has_garbage());
  check_all(m, Expected{"collect_garbage", "collect_garbage", "collect_garbage"});
  m.collect_garbage();
  check_all(m, valid);
}

BOOST_AUTO_TEST_CASE_TEMPLATE(invalid_parameter_values, Mesh, Mesh_types)
{
  const Mesh m = from_soup<Mesh>(soup_of(ms::make_icosphere(2)));
  Vertex_map<Mesh> s;
  Face_map<Mesh> ids;
  auto sm = boost::make_assoc_property_map(s);
  auto im = boost::make_assoc_property_map(ids);
  auto saliency = [&](const auto& np) { ms::vertex_saliency_values(m, sm, np); };
  auto segmentation = [&](const auto& np) { ms::segmentation_via_saliency_values(m, im, np); };
  auto part = [&](const auto& np) { ms::Part_saliency<Mesh> p(m, np); };

  for(int k : {0, -1, std::numeric_limits<int>::min()})
  {
    check_invalid_argument([&] { saliency(msp::number_of_rings(k)); }, "number_of_rings must be at least 1");
    check_invalid_argument([&] { segmentation(msp::number_of_rings(k)); }, "number_of_rings must be at least 1");
  }
  for(double w : {-0.1, not_a_number, inf, -inf})
  {
    check_invalid_argument([&] { saliency(msp::protrusion_weight(w)); }, "finite and non-negative");
    check_invalid_argument([&] { saliency(msp::boundary_weight(w)); }, "finite and non-negative");
    check_invalid_argument([&] { saliency(msp::part_size_weight(w)); }, "finite and non-negative");
    check_invalid_argument([&] { segmentation(msp::part_size_weight(w)); }, "finite and non-negative");
    check_invalid_argument([&] { part(msp::boundary_weight(w)); }, "finite and non-negative");
  }
  const auto zero = msp::protrusion_weight(0.0, msp::boundary_weight(0.0, msp::part_size_weight(0.0)));
  check_invalid_argument([&] { saliency(zero); }, "must be positive");
  check_invalid_argument([&] { part(zero); }, "must be positive");
  // huge but finite weights are fine (they are divided by their sum)
  saliency(msp::protrusion_weight(1e300, msp::boundary_weight(1e300)));
  for(const auto& [v, x] : s)
    BOOST_REQUIRE(std::isfinite(x) && x >= 0 && x <= 1);

  for(double t : {-0.01, 1.0, 2.0, not_a_number, inf})
    check_invalid_argument([&] { segmentation(msp::saliency_threshold(t)); }, "saliency_threshold must lie in [0, 1)");
  for(double t : {-0.5, 1.0, not_a_number})
    check_invalid_argument([&] { segmentation(msp::minimum_part_size(t)); }, "minimum_part_size must lie in [0, 1)");
  for(double t : {-0.5, 1.5, not_a_number})
  {
    check_invalid_argument([&] { segmentation(msp::effective_area_weight(t)); }, "effective_area_weight must lie in [0, 1]");
    check_invalid_argument([&] { part(msp::effective_area_weight(t)); }, "effective_area_weight must lie in [0, 1]");
  }
  for(long long k : {0ll, -4ll})
    check_invalid_argument([&] { segmentation(msp::maximum_number_of_segments(k)); }, "maximum_number_of_segments must be at least 1");
  check_invalid_argument([&] { segmentation(msp::number_of_segments(-1)); }, "number_of_segments must be 0");
  for(int d : {-1, 1025, 100000})
    check_invalid_argument([&] { segmentation(msp::fuzzy_region_depth(d)); },
                           "fuzzy_region_depth must be 0 (automatic) or lie in [1, 1024]");
  for(int d : {0, -3})
    check_invalid_argument([&] { segmentation(msp::maximum_iteration_depth(d)); }, "maximum_iteration_depth must be at least 1");
  BOOST_TEST(ids.empty()); // nothing written by any refused call

  // extreme but valid values give valid segmentations
  const std::size_t more_than_faces = num_faces(m) + 10;
  for(std::size_t target : {std::size_t(1), more_than_faces})
  {
    const std::size_t count = ms::segmentation_via_saliency_values(m, im, msp::number_of_segments(target));
    BOOST_TEST(count >= 1u);
    BOOST_TEST(count <= num_faces(m));
    for(auto f : faces(m))
      BOOST_REQUIRE_LT(ids.at(f), count);
  }
  BOOST_TEST(ms::segmentation_via_saliency_values(m, im, msp::maximum_number_of_segments(1)) == 1u);
  BOOST_TEST(ms::segmentation_via_saliency_values(m, im, msp::number_of_rings(50)) >= 1u);
}

BOOST_AUTO_TEST_CASE_TEMPLATE(seg_files_with_wrong_counts_or_garbage, Mesh, Mesh_types)
{
  const Mesh m = from_soup<Mesh>(tetrahedron());
  using face_descriptor = typename boost::graph_traits<Mesh>::face_descriptor;
  std::map<face_descriptor, int> ids;
  for(auto f : faces(m))
    ids[f] = -7;
  auto ids_map = boost::make_assoc_property_map(ids);
  const Temporary_file file("bad.seg");

  struct Case
  {
    std::string text;
    std::size_t line;
    const char* words;
  };
  const Case cases[] = {
    {"0\n1\n2\n", 4, "end of file after 3 lines, the mesh has 4 faces"},
    {"0\n1\n2\n3\n4\n", 5, "more lines than the 4 faces"},
    {"", 1, "end of file after 0 lines"},
    {"0\n1\n\n3\n", 3, "empty line"},
    {"0\n1\nzwei\n3\n", 3, "not a non-negative integer"},
    {"0\n-1\n2\n3\n", 2, "negative segment id"},
    {"0\n1\n2\n3.0\n", 4, "not a non-negative integer"},
    {"0\n1\n2\n99999999999999999999999\n", 4, "too large"},
    {"0\n1\n2\n4294967296\n", 4, "does not fit the map's value type"},
    {std::string("0\n1\n\0\x01\xff\n3\n", 11), 3, "not a non-negative integer"},
    {"\xef\xbb\xbf" "0\n1\n2\n3\n", 1, "not a non-negative integer"}, // a UTF-8 byte order mark
    {"0 1 2 3\n", 1, "not a non-negative integer"},
  };
  for(const Case& c : cases)
  {
    BOOST_TEST_CONTEXT("seg text '" << c.text << "'")
    {
      file.write(c.text);
      try
      {
        ms::read_seg(file.path, m, ids_map);
        BOOST_ERROR("no Seg_io_error");
      }
      catch(const ms::Seg_io_error& e)
      {
        BOOST_TEST_INFO("message: " << e.what());
        BOOST_TEST(e.line() == c.line);
        BOOST_TEST(e.file() == file.path);
        BOOST_TEST(std::string(e.what()).find(c.words) != std::string::npos);
      }
      for(const auto& [f, id] : ids)
        BOOST_REQUIRE_EQUAL(id, -7); // the map is left unchanged
    }
  }
  // a missing file
  try
  {
    ms::read_seg(file.path + ".missing", m, ids_map);
    BOOST_ERROR("no Seg_io_error");
  }
  catch(const ms::Seg_io_error& e)
  {
    BOOST_TEST(e.line() == 0u);
    BOOST_TEST(std::string(e.what()).find("cannot open") != std::string::npos);
  }
  // ids of the wrong count given to the metrics directly
  check_invalid_argument([&] { ms::compare_segmentations(m, std::vector<int>(3, 0), std::vector<int>(4, 0)); },
                         "has 3 ids for 4 faces");
  check_invalid_argument([&] { ms::rand_index(m, std::vector<int>(4, 0), std::vector<int>(5, 0)); },
                         "has 5 ids for 4 faces");
  // the largest id that leaves "largest id + 1" segments representable is accepted, the one above is not
  std::map<face_descriptor, std::size_t> big;
  auto big_map = boost::make_assoc_property_map(big);
  file.write("0\n18446744073709551614\n5\n5\n");
  BOOST_TEST(ms::read_seg(file.path, m, big_map) == std::numeric_limits<std::size_t>::max());
  const ms::Segmentation_comparison c = ms::compare_segmentations(m, big_map, big_map);
  BOOST_TEST(c.rand.error == 0.0);
  file.write("0\n18446744073709551615\n5\n5\n");
  try
  {
    ms::read_seg(file.path, m, big_map);
    BOOST_ERROR("no Seg_io_error");
  }
  catch(const ms::Seg_io_error& e)
  {
    BOOST_TEST(e.line() == 2u);
    BOOST_TEST(std::string(e.what()).find("too large") != std::string::npos);
  }
}

// ------------------------------------------------------------------ found by the fuzzer

// test/fuzz found each of these; the comment says what was wrong and where it was fixed.

// A triangle pinched to a disc at three border vertices (fuzz_pipeline, Surface_mesh, 3 rings,
// 6 segments): the halfedge circulation around a pinched vertex walks into both fans, the
// region growing seeded its part with the faces of both, and the segment spanned two
// components. Fixed in internal/region_growing.h: the part starts with the seed's faces that
// are edge-connected to the first one.
const char* const pinched_triangle_off = R"(OFF
25 40 0
0 0 1
1 0 0.5
0.607107 0.707107 0.5
6.12323e-1 71 0.5
-0.707107 0.707107 0.5
-1 1.22465e-16 0.5
-0.707107 -0.707107 0.5
-1.83697e-16 -1 0.5
0.7071000 .77-7107 0.5
2 0 0.2
1.41421 1.41421 0.2
1.22465e-16 2 0.2
-1.41421 1.41421 0.2
-2 2.44929e-16 0.2
-1.41421 71.41421 0.2
-3.67394e-16 -2 0.2
1.41423 -1.41421 0.2
3 0 0.1
2.12132 2.12132 0.1
1.83697e-16 3 0.1
-2.12132 2.12132 0.1
-3 3.67394e-16 0.1
-2.12132 -2.12132 0.1
-5.51091e-16 -3 0.1
2.12132 -2.12132 0.1
3 0 1 2
3 0 2 3
3 0 3 4
3 0 4 5
3 0 5 6
3 0 6 7
3 0 7 8
3 0 8 1
3 1 9 10
3 1 10 2
3 2 10 11
3 2 11 3
3 3 11 12
3 3 12 4
3 4 12 13
3 4 13 5
3 5 13 14
3 5 24 6
3 6 14 15
3 6 15 7
3 7 15 16
3 7 16 8
3 8 16 9
3 8 9 1
3 9 17 18
3 9 18 10
3 10 18 19
3 10 19 11
3 11 19 20
3 11 20 12
3 12 20 21
3 12 21 13
3 13 21 22
3 13 22 14
3 18 22 23
3 14 23 15
3 15 23 24
3 15 24 16
3 16 24 17
3 16 17 9
)";

BOOST_AUTO_TEST_CASE(fuzz_pinched_triangle_stays_its_own_segment)
{
  std::istringstream in(pinched_triangle_off);
  Surface_mesh m;
  BOOST_REQUIRE(CGAL::IO::read_OFF(in, m));
  BOOST_REQUIRE_EQUAL(num_faces(m), 40u);
  BOOST_TEST(number_of_face_components(m, [](Surface_mesh::Face_index) { return true; }) == 2u);
  const std::vector<std::size_t> ids = check_all(m, valid, msp::number_of_rings(3, msp::number_of_segments(6)));
  BOOST_TEST(ids[34] != ids[0]); // the pinched triangle (face 34) is not in the disc's segment
  check_all(m, valid);
}

BOOST_AUTO_TEST_SUITE_END()
