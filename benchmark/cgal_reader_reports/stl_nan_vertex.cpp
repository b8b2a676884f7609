// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of the Mesh_saliency package for CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors
//
// Binary STL: CGAL::IO::internal::parse_binary_STL() (CGAL/IO/STL/STL_reader.h) merges equal
// vertices with a std::map<Point, int>, ordered by Point_3's operator< (x, then y, then z).
// A NaN coordinate compares neither less nor greater than anything, which breaks the map's
// strict weak ordering: the NaN vertex is "found" equal to whichever real vertex the tree
// search meets, and a real vertex may be found once and missed once. The reader returns true
// either way. The file is a tetrahedron (4 triangles, 4 vertices) with one coordinate made NaN:
// with (0, 0, NaN) the NaN vertex disappears into (0, 0, 0), two triangles become degenerate
// and a third a duplicate, and CGAL::Polygon_mesh_processing::IO::read_polygon_mesh() keeps 1
// triangle of 4; with (NaN, 0, 0) the real vertex (1, 0, 0) is merged with the NaN one in the
// two triangles that hold both, and gets an index of its own in the fourth.
#include "reader_reproducer.h"

#include <CGAL/IO/STL.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cmath>
#include <cstdint>
#include <sstream>

// A binary STL of the tetrahedron (0,0,0) (1,0,0) (0,1,0) (0,0,1), coordinate `k` of vertex
// `v` replaced by NaN (v < 0: none).
static std::string tetrahedron(int v, int k)
{
  float vertices[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  if(v >= 0)
    vertices[v][k] = std::nanf("");
  const int triangles[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  std::string bytes(80, ' ');
  bytes.replace(0, 10, "binary STL");
  const auto put = [&bytes](const void* data, std::size_t size) {
    bytes.append(static_cast<const char*>(data), size);
  };
  const std::uint32_t count = 4;
  put(&count, 4);
  for(const auto& triangle : triangles)
  {
    const float normal[3] = {0, 0, 0};
    put(normal, sizeof normal);
    for(int corner : triangle)
      put(vertices[corner], sizeof vertices[corner]);
    const std::uint16_t attributes = 0;
    put(&attributes, 2);
  }
  return bytes;
}

int main()
{
  print_version();
  bool shown = false;
  const struct
  {
    const char* what;
    int v, k;
  } cases[] = {{"finite tetrahedron (control)", -1, 0},
               {"vertex (0, 0, 1) made (0, 0, NaN)", 3, 2},
               {"vertex (0, 0, 0) made (NaN, 0, 0)", 0, 0}};
  for(const auto& c : cases)
  {
    const std::string bytes = tetrahedron(c.v, c.k);
    std::printf("\n=== %s: binary STL, 4 triangles, %zu bytes\n", c.what, bytes.size());
    shown |= run_in_child("CGAL::IO::read_STL(std::istream&, points, triangles)", [&] {
      std::istringstream in(bytes);
      Points points;
      Polygons triangles;
      const bool ok = CGAL::IO::read_STL(in, points, triangles);
      print_soup("read_STL", ok, points, triangles);
      std::size_t degenerate = 0;
      for(const std::vector<std::size_t>& t : triangles)
        degenerate += (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) ? 1 : 0;
      for(const Point& p : points)
        std::printf("  point (%g, %g, %g)\n", p.x(), p.y(), p.z());
      std::printf("%zu points (4 in the file), %zu degenerate triangles\n", points.size(), degenerate);
      // A correct reader returns false for a non-finite coordinate, or keeps the 4 vertices
      // and the 4 triangles.
      return (ok && (points.size() != 4 || degenerate != 0)) ? 1 : 0;
    }) != Outcome::clean;
    const Temp_file file(bytes, ".stl");
    shown |= run_in_child("CGAL::IO::read_polygon_mesh(\"x.stl\", Surface_mesh&)", [&] {
      Mesh mesh;
      const bool ok = CGAL::IO::read_polygon_mesh(file.name(), mesh);
      std::printf("read_polygon_mesh returned %s (%zu vertices, %zu faces)\n", ok ? "true" : "false",
                  std::size_t(mesh.number_of_vertices()), std::size_t(mesh.number_of_faces()));
      return (ok && mesh.number_of_faces() != 4) ? 1 : 0;
    }) != Outcome::clean;
    shown |= run_in_child("CGAL::Polygon_mesh_processing::IO::read_polygon_mesh(\"x.stl\", Surface_mesh&)", [&] {
      Mesh mesh;
      const bool ok = CGAL::Polygon_mesh_processing::IO::read_polygon_mesh(file.name(), mesh);
      std::printf("PMP::IO::read_polygon_mesh returned %s (%zu vertices, %zu faces of 4)\n", ok ? "true" : "false",
                  std::size_t(mesh.number_of_vertices()), std::size_t(mesh.number_of_faces()));
      return (ok && mesh.number_of_faces() != 4) ? 1 : 0;
    }) != Outcome::clean;
  }
  return shown ? EXIT_FAILURE : EXIT_SUCCESS;
}
