// Copyright (c) 2026 The Mesh_saliency authors.
// This file is part of the Mesh_saliency package for CGAL.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Author(s): The Mesh_saliency authors

// The checked reading path of the shipped programs (CGAL/Mesh_saliency/IO/read_mesh.h): each
// input on which the fuzzer found CGAL 5.5's OFF reader reading out of bounds, overflowing or
// allocating what a header announces is refused with a message naming the problem; the valid
// OFF variants, ASCII and binary, read as CGAL reads them; soups are repaired only when asked.
// Every input is generated here.

#include <boost/test/unit_test.hpp>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Mesh_saliency/IO/read_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

// One suite per file, named after the file: CTest runs it alone (--run_test=test_read_mesh).
BOOST_AUTO_TEST_SUITE(test_read_mesh)

namespace {

typedef CGAL::Epick Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
namespace ms = CGAL::Mesh_saliency;

std::string be32(std::uint32_t w)
{
  std::string s(4, '\0');
  for(int k = 0; k < 4; ++k)
    s[k] = char((w >> (24 - 8 * k)) & 0xff);
  return s;
}
std::string be_float(float f)
{
  std::uint32_t w;
  std::memcpy(&w, &f, 4);
  return be32(w);
}
std::string be_int(std::int32_t i) { return be32(std::uint32_t(i)); }

// A binary OFF tetrahedron as CGAL 5.5's soup reader takes it: per face its size and indices.
std::string binary_tetrahedron(std::int32_t vertices, std::int32_t faces, std::int32_t edges,
                               std::int32_t first_index = 0, std::int32_t first_size = 3)
{
  std::string s = "OFF BINARY\n" + be_int(vertices) + be_int(faces) + be_int(edges);
  const float p[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for(const auto& q : p)
    for(float x : q)
      s += be_float(x);
  const int f[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  for(int i = 0; i < 4; ++i)
  {
    s += be_int(i == 0 ? first_size : 3);
    for(int k = 0; k < 3; ++k)
      s += be_int(i == 0 && k == 0 ? first_index : f[i][k]);
  }
  return s;
}

const std::string tetrahedron_faces = "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";

std::string refusal(const std::string& bytes)
{
  Mesh m;
  try
  {
    ms::read_OFF_checked(bytes, "bad.off", m);
  }
  catch(const ms::Mesh_read_error& e)
  {
    BOOST_CHECK(m.is_empty());
    BOOST_CHECK_EQUAL(std::string(e.what()).rfind("bad.off: ", 0), 0u);
    BOOST_CHECK_EQUAL(ms::OFF_problem(bytes), std::string(e.what()).substr(9));
    return e.what();
  }
  BOOST_ERROR("accepted: " << bytes.substr(0, 60));
  return "";
}

void check_refused(const std::string& bytes, const std::string& expected)
{
  const std::string message = refusal(bytes);
  BOOST_CHECK_MESSAGE(message.find(expected) != std::string::npos, "'" << message << "' lacks '" << expected << "'");
}

} // namespace

// COFF and STOFF: CGAL's scan_color()/scan_texture() index the line's values past their end.
BOOST_AUTO_TEST_CASE(colour_and_texture_lines)
{
  check_refused("COFF\n4 4 0\n0 0 0 255 0 0\n1 0 0 0 255\n0 1 0 0 0 255\n0 0 1 9 9 9\n" + tetrahedron_faces,
                "COFF vertex line 4 has 5 values, expected 3 plus 0, 1, 3 or 4 for the colour");
  check_refused("COFF\n4 4 0\n0 0 0 255 0 0\n1 0 0\n0 1 0 0 0 255\n0 0 1 9 9 9\n" + tetrahedron_faces,
                "COFF vertex line 4 has 0 colour values, the vertex lines before it 3");
  check_refused("COFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1 255 0 0\n3 0 1 3\n3 0 3 2\n3 1 2 3\n",
                "COFF face line 8 has 0 colour values, the face lines before it 3");
  check_refused("COFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1 255 0\n3 0 1 3\n3 0 3 2\n3 1 2 3\n",
                "COFF face line 7 has 2 values after its indices");
  check_refused("COFF\n4 4 0\n0 0 0 300 0 0\n1 0 0 0 0 0\n0 1 0 0 0 0\n0 0 1 0 0 0\n" + tetrahedron_faces,
                "colour value outside [0, 255]");
  check_refused("COFF\n4 4 0\n0 0 0 0.5 0 2.5\n1 0 0 0 0 0\n0 1 0 0 0 0\n0 0 1 0 0 0\n" + tetrahedron_faces,
                "colour value outside");
  check_refused("COFF\n4 4 0\n0 0 0 -1\n1 0 0 0\n0 1 0 0\n0 0 1 0\n" + tetrahedron_faces, "colour value outside");
  check_refused("STOFF\n4 4 0\n0 0 0 0 0\n1 0 0 1 0\n0 1 0 0 1\n0 0 1 1 1\n" + tetrahedron_faces,
                "STOFF (texture coordinates without colours) is refused");
  check_refused("STCOFF\n4 4 0\n0 0 0 0 0\n1 0 0 1 0\n0 1 0 0 1\n0 0 1 1\n" + tetrahedron_faces,
                "STCOFF vertex line 6 has 4 values, expected 5 plus 0, 1, 3 or 4");
  check_refused("NOFF\n4 4 0\n0 0 0 0 0 1\n1 0 0 0 0\n0 1 0 0 0 1\n0 0 1 0 0 1\n" + tetrahedron_faces,
                "NOFF vertex line 4 has 5 values, expected 6");
  check_refused("OFF\n4 4 0\n0 0 0\n1 0\n0 1 0\n0 0 1\n" + tetrahedron_faces, "OFF vertex line 4 has 2 values, expected 3");
  check_refused("OFF\n4 4 0\n0 0 0\n1 0 0\n0 1,5 0\n0 0 1\n" + tetrahedron_faces, "'1,5', not a number");
  check_refused("OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1e999\n" + tetrahedron_faces, "out of the range of double");
}

// The header parser's `2 * n_h` (int) overflows, for binary and ASCII headers.
BOOST_AUTO_TEST_CASE(edge_count_overflow)
{
  check_refused(binary_tetrahedron(4, 4, 0x7fffffff), "binary header's edge count 2147483647 is out of [0, 2^30)");
  check_refused(binary_tetrahedron(4, 4, -6), "binary header's edge count -6");
  check_refused("OFF\n4 4 1500000000\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n" + tetrahedron_faces,
                "edge count 1500000000 overflows");
  check_refused("OFF\n4 4 9999999999\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n" + tetrahedron_faces, "too large");
}

// Negative indices and sizes, converted from double to std::size_t by CGAL's scanner.
BOOST_AUTO_TEST_CASE(negative_and_huge_indices)
{
  check_refused("OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 -1 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n",
                "OFF face line 7 has the negative vertex index -1");
  check_refused("OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1e30 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n",
                "not a whole number in [0, 4)");
  check_refused("OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 4 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n",
                "vertex index 4, not a whole number in [0, 4)");
  check_refused("OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n-3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n",
                "announces -3 vertices");
  check_refused("OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n60000000000 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n",
                "announces 60000000000 vertices but has 3 indices");
  check_refused(binary_tetrahedron(4, 4, 0, -1), "binary face 0 has vertex index -1");
  check_refused(binary_tetrahedron(4, 4, 0, 0, -1), "binary face 0 has -1 vertices");
  check_refused(binary_tetrahedron(4, 4, 0, 0, 100000000), "binary face 0 announces 100000000 vertices, more than");
}

// Counts larger than the file: CGAL's reader resizes its arrays to them before reading.
BOOST_AUTO_TEST_CASE(announced_counts)
{
  check_refused("OFF\n999999999 1 0\n0 0 0\n", "the header announces 999999999 vertices and 1 faces, but the file "
                                                 "has only 7 bytes after it");
  check_refused("OFF 3 999999 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "announces 3 vertices and 999999 faces");
  check_refused(binary_tetrahedron(999999999, 4, 0), "binary header announces 999999999 vertices and 4 faces");
  check_refused(binary_tetrahedron(-1, 4, 0), "a count is negative");
  check_refused(binary_tetrahedron(4, 5, 0), "binary header announces 4 vertices and 5 faces (at least 128 bytes)");
  check_refused("OFF\n4 -4 0\n", "the header's face count (line 2) is '-4', not a count (negative)");
  check_refused("OFF\n4 5 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n" + tetrahedron_faces + "# " + std::string(40, '-') + "\n",
                "the file ends before OFF face 4");
}

BOOST_AUTO_TEST_CASE(headers)
{
  check_refused("", "the file is empty");
  check_refused("this is not an OFF file\n", "not an OFF file: it starts with 'this'");
  check_refused("SKEL\n1 0\n0 0 0\n", "not an OFF file");
  check_refused("OFF", "not followed by white space");
  check_refused("OFF BINARY\n" + be_int(4), "binary header cut short");
  check_refused("OFF BINARI\n", "expected the counts or BINARY");
  check_refused("COFF BINARY\n" + be_int(0) + be_int(0) + be_int(0), "binary COFF is refused");
  check_refused("nOFF\n4 4 4 0\n", "nOFF of dimension 4");
  check_refused("4OFF\n4 4 0\n0 0 0 1\n1 0 0 0\n0 1 0 1\n0 0 1 1\n" + tetrahedron_faces,
                "4OFF vertex line 4 has a homogeneous coordinate 0");
}

// What the check accepts, CGAL reads as it would without the check.
BOOST_AUTO_TEST_CASE(valid_variants)
{
  const std::vector<std::string> files = {
    "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n" + tetrahedron_faces,
    "# comment\nOFF # after the keyword\n# a line\n4 4 6\n0 0 0 # a point\n\n1 0 0\n0 1 0\n0 0 1\n" + tetrahedron_faces,
    "COFF\n4 4 0\n0 0 0 255 0 0\n1 0 0 0 255 0\n0 1 0 0 0 255\n0 0 1 9 9 9\n" + tetrahedron_faces,
    "COFF\n4 4 0\n0 0 0 1 0 0 1\n1 0 0 0 0.5 0 1\n0 1 0 0 0 1 1\n0 0 1 .1 .2 .3 1\n"
    "3 0 2 1 7\n3 0 1 3 8\n3 0 3 2 9\n3 1 2 3 148\n",
    "NOFF\n4 4 0\n0 0 0 0 0 -1\n1 0 0 0 0 -1\n0 1 0 0 0 -1\n0 0 1 1 1 1\n" + tetrahedron_faces,
    "STCOFF\n4 4 0\n0 0 0 255 0 0 0 0\n1 0 0 0 255 0 1 0\n0 1 0 0 0 255 0 1\n0 0 1 9 9 9 1 1\n" + tetrahedron_faces,
    "4OFF\n4 4 0\n0 0 0 2\n2 0 0 2\n0 2 0 2\n0 0 2 2\n" + tetrahedron_faces,
    "nOFF\n3 4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n" + tetrahedron_faces,
    "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1 255 0 0\n3 0 1 3\n3 0 3 2\n3 1 2 3",
    binary_tetrahedron(4, 4, 0),
  };
  for(const std::string& bytes : files)
  {
    BOOST_TEST_CONTEXT(bytes.substr(0, 40))
    {
      BOOST_CHECK_EQUAL(ms::OFF_problem(bytes), "");
      Mesh checked, plain;
      BOOST_CHECK(ms::read_OFF_checked(bytes, "good.off", checked).empty());
      std::istringstream in(bytes);
      BOOST_REQUIRE(CGAL::IO::read_OFF(in, plain));
      BOOST_CHECK_EQUAL(num_vertices(checked), 4u);
      BOOST_CHECK_EQUAL(num_faces(checked), 4u);
      BOOST_CHECK(CGAL::is_closed(checked));
      BOOST_CHECK_EQUAL(num_faces(checked), num_faces(plain));
      auto p = plain.points().begin();
      for(const Kernel::Point_3& q : checked.points())
        BOOST_CHECK_EQUAL(q, *p++);
      BOOST_CHECK_EQUAL(checked.point(Mesh::Vertex_index(1)), Kernel::Point_3(1, 0, 0));
    }
  }
}

// A tetrahedron with one face the wrong way round is a polygon soup: refused as it is,
// repaired and oriented when asked, and the notes say so. Quads are triangulated when asked.
BOOST_AUTO_TEST_CASE(repair_and_triangulate)
{
  const std::string soup = "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  BOOST_CHECK_EQUAL(ms::OFF_problem(soup), "");
  Mesh m;
  BOOST_CHECK_EXCEPTION(ms::read_OFF_checked(soup, "soup.off", m), ms::Mesh_read_error,
                        [](const ms::Mesh_read_error& e) {
                          return std::string(e.what()).find("soup.off: CGAL's reader cannot make a polygon mesh") == 0;
                        });
  BOOST_CHECK(m.is_empty());
  ms::Mesh_read_options repair;
  repair.repair = true;
  const std::vector<std::string> notes = ms::read_OFF_checked(soup, "soup.off", m, repair);
  BOOST_REQUIRE_EQUAL(notes.size(), 2u);
  BOOST_CHECK(notes[0].find("read as a polygon soup of 4 points and 4 polygons") != std::string::npos);
  BOOST_CHECK(notes[1].find("soup oriented: ") == 0);
  BOOST_CHECK(notes[1].find("soup oriented: 0 polygons") == std::string::npos);
  BOOST_CHECK(CGAL::is_valid_polygon_mesh(m) && CGAL::is_closed(m) && num_faces(m) == 4);

  const std::string cube = "OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
                           "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";
  Mesh quads, triangles;
  BOOST_CHECK(ms::read_OFF_checked(cube, "cube.off", quads).empty());
  BOOST_CHECK_EQUAL(num_faces(quads), 6u);
  ms::Mesh_read_options triangulate;
  triangulate.triangulate = true;
  const std::vector<std::string> t = ms::read_OFF_checked(cube, "cube.off", triangles, triangulate);
  BOOST_REQUIRE_EQUAL(t.size(), 1u);
  BOOST_CHECK_EQUAL(t[0], "6 non-triangular faces triangulated");
  BOOST_CHECK_EQUAL(num_faces(triangles), 12u);

  // Found by the fuzzer: quads with coincident corners (a soup, repaired). CGAL 5.5 cannot
  // triangulate them: the refusal names the problem and leaves the mesh empty, as documented.
  // CGAL 6.1 triangulates them: then every face is a triangle.
  const std::string flat = "OFF\n8 6 0\n0 0 0\n1 0 1\n0 1 0\n0 1 0\n0 0 1\n1 0 0\n1 1 1\n0 1 0\n"
                           "4 0 3 2 1\n4 4 3 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 1 0 4 7\n";
  Mesh degenerate;
  ms::Mesh_read_options both;
  both.repair = both.triangulate = true;
  try
  {
    ms::read_OFF_checked(flat, "flat.off", degenerate, both);
    BOOST_CHECK(!degenerate.is_empty());
    BOOST_CHECK(CGAL::is_triangle_mesh(degenerate));
  }
  catch(const ms::Mesh_read_error& e)
  {
    BOOST_CHECK(std::string(e.what()).find("flat.off: its non-triangular faces cannot be triangulated") == 0);
    BOOST_CHECK(degenerate.is_empty());
  }
}

// Files: OFF by its extension in any case, checked; a missing file named.
BOOST_AUTO_TEST_CASE(files)
{
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "mesh_saliency_test_read_mesh";
  std::filesystem::create_directories(dir);
  const std::string bad = (dir / "bad.OFF").string(), good = (dir / "good.off").string();
  std::ofstream(bad, std::ios::binary) << "OFF\n999999999 1 0\n0 0 0\n";
  std::ofstream(good, std::ios::binary) << "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n" << tetrahedron_faces;
  Mesh m;
  BOOST_CHECK_EXCEPTION(ms::read_polygon_mesh_checked(bad, m), ms::Mesh_read_error, [&](const ms::Mesh_read_error& e) {
    return std::string(e.what()).find(bad + ": the header announces 999999999 vertices") == 0;
  });
  BOOST_CHECK(ms::read_polygon_mesh_checked(good, m).empty());
  BOOST_CHECK_EQUAL(num_faces(m), 4u);
  Mesh n;
  const std::string missing = (dir / "missing.off").string();
  BOOST_CHECK_EXCEPTION(ms::read_polygon_mesh_checked(missing, n), ms::Mesh_read_error,
                        [&](const ms::Mesh_read_error& e) { return std::string(e.what()) == missing + ": cannot open the file"; });
  const std::string missing_ply = (dir / "missing.ply").string();
  BOOST_CHECK_EXCEPTION(ms::read_polygon_mesh_checked(missing_ply, n), ms::Mesh_read_error,
                        [&](const ms::Mesh_read_error& e) { return std::string(e.what()) == missing_ply + ": cannot open the file"; });
  std::filesystem::remove_all(dir);
}

BOOST_AUTO_TEST_SUITE_END()
