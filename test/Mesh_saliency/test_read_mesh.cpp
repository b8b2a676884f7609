// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

// The checked reading path of the shipped programs (CGAL/Mesh_saliency/IO/read_mesh.h): each
// input on which the fuzzer found CGAL 5.5's OFF reader reading out of bounds, overflowing or
// allocating what a header announces is refused with a message naming the problem; the valid
// OFF variants, ASCII and binary, read as CGAL reads them; soups are repaired only when asked.
// PLY, OBJ and STL files read as written, and every hostile file of issue 25 refused.
// Every input is generated here.

#include <boost/test/unit_test.hpp>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Mesh_saliency/IO/read_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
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
                        [&](const ms::Mesh_read_error& e) { return std::string(e.what()) == missing + ": no such file"; });
  const std::string missing_ply = (dir / "missing.ply").string();
  BOOST_CHECK_EXCEPTION(ms::read_polygon_mesh_checked(missing_ply, n), ms::Mesh_read_error,
                        [&](const ms::Mesh_read_error& e) { return std::string(e.what()) == missing_ply + ": no such file"; });
  std::filesystem::remove_all(dir);
}

namespace {

// A file of its own in a fresh folder, removed with it.
struct Scratch_folder
{
  std::filesystem::path dir;
  explicit Scratch_folder(const std::string& name) : dir(std::filesystem::temp_directory_path() / name)
  {
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
  }
  ~Scratch_folder() { std::filesystem::remove_all(dir); }
  std::string file(const std::string& name, const std::string& bytes) const
  {
    const std::string path = (dir / name).string();
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }
};

std::string le32(std::uint32_t w)
{
  std::string s(4, '\0');
  for(int k = 0; k < 4; ++k)
    s[k] = char((w >> (8 * k)) & 0xff);
  return s;
}
std::string le_float(float f)
{
  std::uint32_t w;
  std::memcpy(&w, &f, 4);
  return le32(w);
}

const float tetrahedron_points[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
const int tetrahedron_triangles[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};

std::string ply_header(const std::string& format, const std::string& index_type = "int")
{
  return "ply\nformat " + format + " 1.0\ncomment made by the test\nelement vertex 4\nproperty float x\n"
         "property float y\nproperty float z\nproperty uchar red\nelement face 4\nproperty list uchar " +
         index_type + " vertex_indices\nproperty float quality\nend_header\n";
}

// The tetrahedron, with a colour per vertex and a quality per face the reader skips; `value`
// replaces vertex 1's y.
std::string binary_ply(float value = 0, std::uint32_t last_index = 2)
{
  std::string s = ply_header("binary_little_endian");
  for(int v = 0; v < 4; ++v)
  {
    for(int k = 0; k < 3; ++k)
      s += le_float(v == 1 && k == 1 ? value : tetrahedron_points[v][k]);
    s += char(200);
  }
  for(int f = 0; f < 4; ++f)
  {
    s += char(3);
    for(int k = 0; k < 3; ++k)
      s += le32(f == 3 && k == 2 ? last_index : std::uint32_t(tetrahedron_triangles[f][k]));
    s += le_float(0.5f);
  }
  return s;
}

std::string binary_stl(float value = 0)
{
  std::string s(80, ' ');
  s += le32(4);
  for(int f = 0; f < 4; ++f)
  {
    for(int k = 0; k < 3; ++k)
      s += le_float(0);
    for(int c = 0; c < 3; ++c)
      for(int k = 0; k < 3; ++k)
      {
        const int v = tetrahedron_triangles[f][c];
        s += le_float(v == 3 && k == 1 ? value : tetrahedron_points[v][k]);
      }
    s += std::string(2, '\0');
  }
  return s;
}

// Files of a test: (name, bytes) and the expected message after "path: ".
using File_cases = std::vector<std::pair<std::pair<std::string, std::string>, std::string>>;

// What the examples ask for.
ms::Mesh_read_options examples_read_options()
{
  ms::Mesh_read_options options;
  options.repair = options.triangulate = true;
  return options;
}

// The faces of `m` as lists of points, in face order.
std::vector<std::vector<Kernel::Point_3>> face_points(const Mesh& m)
{
  std::vector<std::vector<Kernel::Point_3>> out;
  for(auto f : faces(m))
  {
    out.emplace_back();
    for(auto v : CGAL::vertices_around_face(halfedge(f, m), m))
      out.back().push_back(m.point(v));
  }
  return out;
}

} // namespace

// PLY (ASCII, binary of either byte order), OBJ and STL (ASCII, binary): the same tetrahedron,
// faces in file order, each face starting at its first corner in the file.
BOOST_AUTO_TEST_CASE(ply_obj_stl_read_as_written)
{
  const Scratch_folder scratch("mesh_saliency_test_formats");
  std::string ascii_ply = ply_header("ascii");
  for(const auto& p : tetrahedron_points)
    ascii_ply += std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(p[2]) + " 7\n";
  std::string obj = "# tetrahedron\no t\n", ascii_stl = "solid t\n";
  for(const auto& p : tetrahedron_points)
    obj += "v " + std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(p[2]) + "\nvn 0 0 1\n";
  std::string big_endian = ply_header("binary_big_endian", "uint");
  for(int v = 0; v < 4; ++v)
  {
    for(int k = 0; k < 3; ++k)
      big_endian += be_float(tetrahedron_points[v][k]);
    big_endian += char(1);
  }
  for(int f = 0; f < 4; ++f)
  {
    const int* t = tetrahedron_triangles[f];
    ascii_ply += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + " 0.5\n";
    // OBJ: 1-based, then relative, with texture and normal indices
    obj += f % 2 == 0 ? "f " + std::to_string(t[0] + 1) + "/1/1 " + std::to_string(t[1] + 1) + "//1 " + std::to_string(t[2] + 1) + "\n"
                      : "f " + std::to_string(t[0] - 4) + " " + std::to_string(t[1] - 4) + " " + std::to_string(t[2] - 4) + "\n";
    ascii_stl += "  facet normal 0 0 0\n    outer loop\n";
    for(int c = 0; c < 3; ++c)
    {
      const float* p = tetrahedron_points[t[c]];
      ascii_stl += "      vertex " + std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(p[2]) + "\n";
    }
    ascii_stl += "    endloop\n  endfacet\n";
    big_endian += char(3);
    for(int k = 0; k < 3; ++k)
      big_endian += be32(std::uint32_t(t[k]));
    big_endian += be_float(0.5f);
  }
  ascii_stl += "endsolid t\n";
  Mesh expected;
  BOOST_REQUIRE(ms::read_polygon_mesh_checked(scratch.file("t.off", std::string("OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n") +
                                                                       "3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n"),
                                              expected)
                  .empty());
  const std::vector<std::pair<std::string, std::string>> files = {
    {"ascii.ply", ascii_ply}, {"binary.PLY", binary_ply()}, {"big_endian.ply", big_endian},
    {"t.obj", obj},           {"ascii.stl", ascii_stl},     {"binary.stl", binary_stl()}};
  for(const auto& [name, bytes] : files)
  {
    BOOST_TEST_INFO("file " << name);
    Mesh m;
    BOOST_CHECK(ms::read_polygon_mesh_checked(scratch.file(name, bytes), m).empty());
    BOOST_CHECK(CGAL::is_valid_polygon_mesh(m) && CGAL::is_closed(m));
    BOOST_CHECK_EQUAL(num_vertices(m), 4u);
    BOOST_CHECK(face_points(m) == face_points(expected));
  }
}

// Every hostile file of issue 25 that reached CGAL's unchecked readers: a message naming the
// file and the problem, and an empty mesh.
BOOST_AUTO_TEST_CASE(hostile_files_are_refused)
{
  const Scratch_folder scratch("mesh_saliency_test_hostile");
  const std::string ply3 = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                           "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
                           "0 0 0\n1 0 0\n0 1 0\n";
  const std::string obj3 = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  std::string binary_list = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                            "property float z\nelement face 1\nproperty list uint int vertex_indices\nend_header\n";
  for(int k = 0; k < 9; ++k)
    binary_list += le_float(k == 4 ? 1.f : 0.f);
  binary_list += le32(100000000);
  const File_cases cases = {
    {{"oor.ply", ply3 + "3 0 1 1000000\n"}, "face 0 refers to vertex 1000000, but there are 3 vertices"},
    {{"n.ply", ply3 + "3 0 1 3\n"}, "face 0 refers to vertex 3, but there are 3 vertices"},
    {{"neg.ply", ply3 + "3 0 1 -1\n"}, "face 0 has a negative vertex index -1"},
    {{"huge.ply", binary_ply(0, 0xFFFFFFFFu)}, "face 3 has a negative vertex index -1"},
    {{"short_list.ply", ply3 + "2 0 1\n"}, "face 0 has 2 vertices, at least 3 are needed"},
    {{"text.ply", ply3 + "3 0 1 x\n"}, "line 13: 'x' is not an integer of the property's type"},
    {{"cut.ply", ply3 + "3 0 1"}, "face 0, property vertex_indices: a list of 3 values, more than the 4 bytes left hold"},
    {{"cut2.ply", ply3 + "3 0 1   "}, "the file ends in face 0, property vertex_indices"},
    {{"nan.ply", binary_ply(std::nanf(""))}, "vertex 1 has a coordinate that is not a finite number (nan)"},
    {{"inf.ply", binary_ply(HUGE_VALF)}, "vertex 1 has a coordinate that is not a finite number (inf)"},
    {{"spin.ply", "ply\nformat ascii 1.0\nelement junk 9223372036854775807\nend_header\n"}, "no vertex element"},
    {{"announced.ply", "ply\nformat ascii 1.0\nelement vertex 1000000000\nproperty float x\nproperty float y\n"
                       "property float z\nend_header\n0 0 0\n"},
     "the header announces 1000000000 vertex elements of at least 6 bytes each, more than the 6 bytes after the header hold"},
    {{"list.ply", binary_list}, "face 0, property vertex_indices: a list of 100000000 values, more than the 0 bytes left hold"},
    {{"no_y.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float z\nend_header\n0 0\n"},
     "the vertex element has no property y"},
    {{"no_end.ply", "ply\nformat ascii 1.0\nelement vertex 1\n"}, "the header has no end_header line"},
    {{"zero.obj", obj3 + "f 0 1 2\n"}, "line 4: '0' is not a vertex index"},
    {{"past.obj", obj3 + "f 1 2 4\n"}, "line 4: vertex index 4, but there are 3 vertices (counted from 1)"},
    {{"relative.obj", "v 0 0 0\nf -3 -2 -1\nv 1 0 0\nv 0 1 0\n"},
     "line 2: the relative index -3 refers to a vertex before the first (1 defined so far)"},
    {{"overflow.obj", obj3 + "f 1 2 99999999999999999999\n"}, "line 4: '99999999999999999999' is not a vertex index"},
    {{"token.obj", obj3 + "f 1 2 " + std::string(5000, '3') + "\n"}, "line 4: '333333333333333333333333...' is not a vertex index"},
    {{"two.obj", obj3 + "f 1 2\n"}, "line 4: a face needs at least 3 vertices, it has 2"},
    {{"coordinate.obj", "v 0 0 zero\n"}, "line 1: 'zero' is not a number"},
    {{"nan.obj", "v 0 nan 0\n"}, "line 1: vertex 1 has a coordinate that is not a finite number (nan)"},
    {{"nan.stl", binary_stl(std::nanf(""))}, "a corner of triangle 1 has a coordinate that is not a finite number (nan)"},
    {{"short.stl", "abc"}, "not an STL file: 3 bytes, shorter than a binary STL's header and not starting with 'solid'"},
    {{"empty.stl", ""}, "not an STL file: 0 bytes"},
    {{"garbage.stl", std::string(80, 'x') + le32(1) + "abc"}, "neither a binary STL (its 87 bytes are not the 84 + 50 x 1"},
    {{"ascii.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nendloop\nendfacet\n"},
     "line 5: a facet with 1 vertices, at least 3 are needed"},
    {{"zero.stl", std::string(80, ' ') + le32(0)}, "no faces nor vertices, nothing to segment"},
    {{"empty.off", "OFF\n0 0 0\n"}, "no faces nor vertices, nothing to segment"},
    {{"points.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"}, "vertices but no faces, nothing to segment"},
    {{"points.obj", obj3}, "vertices but no faces, nothing to segment"},
    {{"oor.ts", "GOCAD TSurf 1\nTFACE\nVRTX 1 0 0 0\nVRTX 2 1 0 0\nVRTX 3 0 1 0\nTRGL 1 2 1000000\nEND\n"},
     "the format '.ts' is not read"},
    {{"no_extension", "OFF\n"}, "the format (no extension) is not read"},
    // found by the fuzzer in CI: a pentagon with two pairs of coincident corners failed a
    // precondition of CGAL's constrained triangulation in triangulate_faces()
    {{"coincident.obj", "#obj0 0\nv 1 0 0\nv 0 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv  4 1 5 8\n]\nv 0 0 0\nv 1 0 0\n"
                        "v 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 0 1\nf 1 4 3 2 8\n"},
     "its non-triangular faces cannot be triangulated: face 0 (counted from 0) has two corners at the same point"}};
  for(const auto& [file, expected] : cases)
  {
    const std::string path = scratch.file(file.first, file.second);
    BOOST_TEST_INFO("file " << file.first);
    Mesh m;
    BOOST_CHECK_EXCEPTION(ms::read_polygon_mesh_checked(path, m, examples_read_options()), ms::Mesh_read_error,
                          [&](const ms::Mesh_read_error& e) {
                            BOOST_TEST_INFO("message: " << e.what());
                            return std::string(e.what()).find(path + ": " + expected) == 0;
                          });
    BOOST_CHECK(m.is_empty());
  }
  // Not regular files: a folder named like a mesh, a device behind a symbolic link.
  std::filesystem::create_directories(scratch.dir / "folder.off");
  std::filesystem::create_symlink("/dev/zero", scratch.dir / "zero.off");
  for(const char* name : {"folder.off", "zero.off"})
  {
    Mesh m;
    const std::string path = (scratch.dir / name).string();
    BOOST_CHECK_EXCEPTION(ms::read_polygon_mesh_checked(path, m), ms::Mesh_read_error, [&](const ms::Mesh_read_error& e) {
      return std::string(e.what()) == path + ": not a regular file (a directory, a device or a FIFO), not read";
    });
  }
}

// Found by the fuzzer: CGAL 5.5's triangulate_faces() returns true and leaves faces that are not
// triangles, cuts a non-planar pentagon into triangles whose halfedges do not link up (the
// saliency then circulated without end), reads uninitialised data or loops without end.
// Convex polygons are now cut into fans and only simple ones go to CGAL
// (IO/internal/triangulate_polygons.h): each file gives a valid triangle mesh or a refusal.
BOOST_AUTO_TEST_CASE(failed_triangulations_are_refused)
{
  const Scratch_folder scratch("mesh_saliency_test_triangulation");
  const File_cases cases = {
    {{"left.obj", std::string("#obj\nv 0 0 0\nv)1 0 0\n$v \xb4 0 1 0\nv 0 0 1\nv\x18") +
                    "1 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 11\nv 1 1 1\nv 0 1 1\nf 1 4 3 2\n"
                    "f 5 6 7 8\nf 1 2 6 5\nf 1 3 7\nv 0 0 0\nv)1 0 0\n$v \xb4 0 1 0\nv 0 0 1\nv\x18" +
                    "1 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 11\nv 1 1 1\nv 0 1 1\nf 1 4 3 2\n"
                    "f 5 6 7 8\nf 1 2 6 5\nf 1 3 7 6\nf 5 4 8 7\nf 4 1 5 8 6\nf 5 4 8 7\nf 4 1 5 8\n"},
     "its non-triangular faces cannot be triangulated"},
    {{"pentagon.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\nf 1 4 6 7 8\n"
                      "f 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n"},
     "its non-triangular faces cannot be triangulated"},
    // a polygon flat to a segment: CGAL 5.5 read uninitialised data triangulating it (UBSan)
    {{"flat.obj",
                      "#obj\nv 0 0 044444444444444444444444444 0 0 0\n1 0 0 0 0  2 1 1\nv 0 1 1\nf 1 1 1\n"
                      "v 0 1 1\nTTlistTTTTTTTTTTTTTTTTTTTTTTTTTTTTTTTTTTTTTTf 0 4 3 8\n 1 0 0\nv 1 0 0\nv 1 1 0\n"
                      "v 0 1 0\nv 0 0 15 8\n\n0 5\nv 9 1 1\nv 0 1 1\nf 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\n"
                      "f 1 3 7 6 1 3 4 5 7\n)f 4 1 5 8\n\nv 0 1 1\nf 1 4 3 2\n8\nf 1 2 6 5\n"
                      "f 2 3 7 6 1 3 4 5#f01 2 6 5\nf 2 3 7 1 5  1 5 8\n"},
     "its non-triangular faces cannot be triangulated: face 2 (counted from 0) is flat to a segment (no area)"},
    // found by the fuzzer in CI: CGAL 5.5's constrained triangulation looped without end on it
    {{"endless.obj",
                      "#obj\nvformcta 0 0 0\nr 1 0 00 0 0 2\n20f 4 1 5 8\nq 1 1 0\nv 4 0 2\n0 2 0 \nv0 0 0\n"
                      "v 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\nf 1 4  6 7 8\nf 1 2 6 5\n"
                      "f 2 3 7 6\nf 3 8 8 7\nf 4 1 5 8\nq 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\n~ 1 1 1\nv 0 1 1\n"
                      "f 1 4  6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 3 4 8\n"},
     "its non-triangular faces cannot be triangulated"}};
  for(const auto& [file, expected] : cases)
  {
    const std::string path = scratch.file(file.first, file.second);
    BOOST_TEST_INFO("file " << file.first);
    Mesh m;
    try
    {
      ms::read_polygon_mesh_checked(path, m, examples_read_options());
      BOOST_CHECK(CGAL::is_triangle_mesh(m) && CGAL::is_valid_polygon_mesh(m));
    }
    catch(const ms::Mesh_read_error& e)
    {
      BOOST_TEST_INFO("message: " << e.what());
      BOOST_CHECK(std::string(e.what()).find(path + ": " + expected) == 0);
      BOOST_CHECK(m.is_empty());
    }
  }
}

// A polygon through the same vertex again and again (1.5 million references in the issue, more
// than 120 s in CGAL's repair, which starts its scan over after each split): split in one pass.
BOOST_AUTO_TEST_CASE(pinched_polygons_are_split_in_one_pass)
{
  std::vector<std::vector<std::size_t>> polygons = {{0, 1, 2, 0, 3, 4}, {5, 5, 6, 7}, {0, 1, 2}, {1, 2, 3, 1, 2, 3}};
  BOOST_CHECK_EQUAL(ms::internal::split_pinched_polygons(polygons, 8), 2u);
  const std::vector<std::vector<std::size_t>> expected = {{0, 3, 4}, {5, 5, 6, 7}, {0, 1, 2}, {1, 2, 3}, {0, 1, 2}, {1, 2, 3}};
  BOOST_CHECK(polygons == expected); // the loops at the end; consecutive repeats left in polygons not split

  const Scratch_folder scratch("mesh_saliency_test_pinched");
  std::string off = "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n300000";
  for(int k = 0; k < 100000; ++k)
    off += " 0 1 2";
  Mesh m;
  ms::Mesh_read_options repair;
  repair.repair = true;
  const std::vector<std::string> notes = ms::read_polygon_mesh_checked(scratch.file("p.off", off + "\n"), m, repair);
  BOOST_REQUIRE(!notes.empty());
  BOOST_TEST_INFO("note: " << notes[0]);
  BOOST_CHECK(notes[0].find("1 polygons through a vertex more than once split into 100000, 1 duplicate or unused points "
                            "and 99999 degenerate or duplicate polygons removed") != std::string::npos);
  BOOST_CHECK_EQUAL(num_faces(m), 1u);
}

BOOST_AUTO_TEST_SUITE_END()
