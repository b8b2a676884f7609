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
// PLY: no reader checks a face's vertex indices against the number of vertices.
// CGAL::IO::internal::read_PLY_faces() (CGAL/IO/PLY/PLY_reader.h) copies them into the soup
// with std::size_t(index): read_PLY() into a soup returns true with an index 1000000 among 3
// points, or -1 as 2^64 - 1. Into a Surface_mesh, both mesh readers then index a vector with
// it: CGAL::IO::read_polygon_mesh("x.ply") (the soup, then Generic_facegraph_builder.h:144
// `vertices[m_faces[i][j]]`) and CGAL::IO::read_PLY(std::istream&, Surface_mesh&)
// (Surface_mesh/IO/PLY.h:337, 5.5.1: 326, `m_map_v2v[std::size_t(indices[i])]`). ASan:
// heap-buffer-overflow (or SEGV on a wild address); without it, a crash or garbage vertices.
#include "reader_reproducer.h"

#include <CGAL/IO/PLY.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <sstream>

static std::string ply_with_face(const char* index_type, const char* face)
{
  return std::string("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                     "property float z\nelement face 1\nproperty list uchar ") +
         index_type + " vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n" + face + "\n";
}

int main()
{
  print_version();
  bool shown = false;
  for(const std::string& bytes : {ply_with_face("int", "3 0 1 1000000"), ply_with_face("int", "3 0 1 -1")})
  {
    std::printf("\n");
    print_bytes(bytes);
    shown |= run_in_child("CGAL::IO::read_PLY(std::istream&, points, polygons)", [&] {
      std::istringstream in(bytes);
      Points points;
      Polygons polygons;
      const bool ok = CGAL::IO::read_PLY(in, points, polygons);
      return (print_soup("read_PLY", ok, points, polygons) > 0 && ok) ? 1 : 0;
    }) != Outcome::clean;
    const Temp_file file(bytes, ".ply");
    shown |= run_in_child("CGAL::IO::read_polygon_mesh(\"x.ply\", Surface_mesh&)", [&] {
      Mesh mesh;
      const bool ok = CGAL::IO::read_polygon_mesh(file.name(), mesh);
      std::printf("read_polygon_mesh returned %s (%zu vertices, %zu faces)\n", ok ? "true" : "false",
                  std::size_t(mesh.number_of_vertices()), std::size_t(mesh.number_of_faces()));
      return ok ? 1 : 0;
    }) != Outcome::clean;
    shown |= run_in_child("CGAL::IO::read_PLY(std::istream&, Surface_mesh&)", [&] {
      std::istringstream in(bytes);
      Mesh mesh;
      const bool ok = CGAL::IO::read_PLY(in, mesh);
      std::printf("read_PLY returned %s (%zu vertices, %zu faces)\n", ok ? "true" : "false",
                  std::size_t(mesh.number_of_vertices()), std::size_t(mesh.number_of_faces()));
      return ok ? 1 : 0;
    }) != Outcome::clean;
  }
  return shown ? EXIT_FAILURE : EXIT_SUCCESS;
}
