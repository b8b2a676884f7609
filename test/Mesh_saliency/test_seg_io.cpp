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

#include <CGAL/Mesh_saliency/seg_io.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <boost/mpl/list.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

// One suite per file, named after the file: CTest runs it alone (--run_test=test_seg_io).
BOOST_AUTO_TEST_SUITE(test_seg_io)

namespace MS = CGAL::Mesh_saliency;
typedef CGAL::Epick K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Surface_mesh;
typedef CGAL::Polyhedron_3<K> Polyhedron;
typedef boost::mpl::list<Surface_mesh, Polyhedron> Mesh_types;

namespace {

// A file in the temporary directory, removed at the end of the test.
struct Temporary_file
{
  std::string path;
  explicit Temporary_file(const std::string& name)
    : path((std::filesystem::temp_directory_path() /
            ("mesh_saliency_" + std::to_string(::getpid()) + "_" + name))
             .string())
  {}
  ~Temporary_file() { std::remove(path.c_str()); }
  void write(const std::string& text) const
  {
    std::ofstream out(path, std::ios::binary);
    out << text;
  }
};

// Expects `f` to throw a Seg_io_error naming `file` and `line`.
template <class F>
void check_error(F f, const std::string& file, std::size_t line, const std::string& word)
{
  try
  {
    f();
    BOOST_ERROR("no exception for '" << word << "'");
  }
  catch(const MS::Seg_io_error& e)
  {
    const std::string what = e.what();
    BOOST_TEST_INFO("message: " << what);
    BOOST_TEST(e.file() == file);
    BOOST_TEST(e.line() == line);
    BOOST_TEST(what.find(file) == 0u);
    BOOST_TEST(what.find(word) != std::string::npos);
    if(line > 0)
      BOOST_TEST(what.find(file + ":" + std::to_string(line) + ":") == 0u);
  }
}

std::vector<std::size_t> parse(const std::string& text, std::size_t expected = std::size_t(-1))
{
  std::istringstream in(text);
  return MS::read_seg(in, "input.seg", expected);
}

} // namespace

BOOST_AUTO_TEST_CASE(reads_ids_and_tolerates_blanks)
{
  BOOST_TEST(parse("3\n0\n12\n") == std::vector<std::size_t>({3, 0, 12}),
             boost::test_tools::per_element());
  // CRLF, spaces around the number, no final newline.
  BOOST_TEST(parse(" 3\r\n0 \t\n12", 3) == std::vector<std::size_t>({3, 0, 12}),
             boost::test_tools::per_element());
  BOOST_TEST(parse("").empty());
}

BOOST_AUTO_TEST_CASE(malformed_lines_name_file_and_line)
{
  check_error([] { parse("1\n2\nx\n"); }, "input.seg", 3, "not a non-negative integer");
  check_error([] { parse("1\n1.5\n"); }, "input.seg", 2, "not a non-negative integer");
  check_error([] { parse("1\n2 3\n"); }, "input.seg", 2, "not a non-negative integer");
  check_error([] { parse("4\n-1\n"); }, "input.seg", 2, "negative");
  check_error([] { parse("4\n\n5\n"); }, "input.seg", 2, "empty line");
  check_error([] { parse("99999999999999999999999\n"); }, "input.seg", 1, "too large");
  // One line too many: the error is on the first extra line.
  check_error([] { parse("0\n1\n2\n", 2); }, "input.seg", 3, "more lines");
  // One too few: the error is after the last line.
  check_error([] { parse("0\n1\n", 3); }, "input.seg", 3, "the mesh has 3 faces");
}

BOOST_AUTO_TEST_CASE(missing_file)
{
  const std::string path = "/nonexistent/dir/model.seg";
  check_error([&] { MS::read_seg(path); }, path, 0, "cannot open");
  check_error([&] { MS::write_seg(path, std::vector<int>{1}); }, path, 0, "no folder");
}

BOOST_AUTO_TEST_CASE(write_read_round_trip)
{
  const Temporary_file file("round_trip.seg");
  const std::vector<int> ids = {2, 0, 0, 7, 1};
  MS::write_seg(file.path, ids);
  BOOST_TEST(MS::read_seg(file.path, 5) == std::vector<std::size_t>({2, 0, 0, 7, 1}),
             boost::test_tools::per_element());
  check_error([&] { MS::write_seg(file.path, std::vector<int>{1, -2}); }, file.path, 2, "negative");
}

// CGAL must keep the face order of the OFF file, since .seg files are in that order.
// The faces are listed in an order no traversal would produce.
BOOST_AUTO_TEST_CASE_TEMPLATE(off_face_order_is_kept, Mesh, Mesh_types)
{
  // A consistently oriented octahedron, faces shuffled and some started at
  // another corner, as OFF text.
  const std::vector<Point> points = {Point(1, 0, 0),  Point(-1, 0, 0), Point(0, 1, 0),
                                     Point(0, -1, 0), Point(0, 0, 1),  Point(0, 0, -1)};
  const std::vector<std::array<int, 3>> off_faces = {{4, 1, 3}, {2, 0, 5}, {0, 2, 4}, {5, 3, 1},
                                                     {1, 2, 5}, {3, 0, 4}, {0, 3, 5}, {2, 1, 4}};
  std::ostringstream off;
  off << "OFF\n" << points.size() << " " << off_faces.size() << " 0\n";
  for(const Point& p : points)
    off << p << "\n";
  for(const auto& f : off_faces)
    off << "3 " << f[0] << " " << f[1] << " " << f[2] << "\n";
  const Temporary_file mesh_file("order.off");
  mesh_file.write(off.str());

  Mesh m;
  BOOST_REQUIRE(CGAL::IO::read_polygon_mesh(mesh_file.path, m));
  BOOST_REQUIRE_EQUAL(num_faces(m), off_faces.size());
  std::size_t i = 0;
  for(auto f : faces(m))
  {
    // Same corners in the same cyclic order, starting anywhere.
    std::vector<Point> corners;
    for(auto v : vertices_around_face(halfedge(f, m), m))
      corners.push_back(get(CGAL::vertex_point, m, v));
    BOOST_REQUIRE_EQUAL(corners.size(), 3u);
    const std::array<int, 3>& expected = off_faces[i];
    bool same = false;
    for(int shift = 0; shift < 3; ++shift)
      same = same || (corners[0] == points[expected[shift]] &&
                      corners[1] == points[expected[(shift + 1) % 3]] &&
                      corners[2] == points[expected[(shift + 2) % 3]]);
    BOOST_TEST(same, "face " << i << " of faces(m) is not face " << i << " of the file");
    ++i;
  }

  // Hence line i of a .seg file lands on the i-th face of the file.
  const Temporary_file seg_file("order.seg");
  seg_file.write("10\n11\n12\n13\n14\n15\n16\n17\n");
  std::map<typename boost::graph_traits<Mesh>::face_descriptor, int> ids;
  boost::associative_property_map<decltype(ids)> ids_map(ids);
  BOOST_TEST(MS::read_seg(seg_file.path, m, ids_map) == 18u);
  i = 0;
  for(auto f : faces(m))
    BOOST_TEST(ids[f] == int(10 + i++));

  // Writing back gives the same file.
  const Temporary_file out("order_out.seg");
  MS::write_seg(out.path, m, ids_map);
  std::ifstream in(out.path);
  std::stringstream text;
  text << in.rdbuf();
  BOOST_TEST(text.str() == "10\n11\n12\n13\n14\n15\n16\n17\n");

  // A .seg file of another mesh is refused and the map is left alone.
  seg_file.write("1\n2\n");
  check_error([&] { MS::read_seg(seg_file.path, m, ids_map); }, seg_file.path, 3, "8 faces");
  BOOST_TEST(ids[*faces(m).begin()] == 10);
}

BOOST_AUTO_TEST_SUITE_END()
