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
// OBJ: CGAL::IO::internal::read_OBJ() (CGAL/IO/OBJ.h) checks the face indices once, at the end,
// with `maxi > points.size() || mini < -points.size()`, maxi being the largest index already
// made 0-based: index n + 1 among n vertices (0-based n) passes. Index 0, invalid in OBJ, is
// taken as a relative index (`i < 1`) and becomes points.size(), one past the vertices read
// so far. A relative index is resolved against the vertices read before the face but checked
// against all of them: `f -3 -2 -1` after one vertex gives -2 and -1, stored as 2^64 - 2 and
// 2^64 - 1, and passes when two vertices follow. read_OBJ() returns true with these indices,
// and CGAL::IO::read_polygon_mesh("x.obj") indexes its vector of vertices with them
// (Generic_facegraph_builder.h:144): ASan heap-buffer-overflow or SEGV. Index n + 2 is
// rejected: the check is there, one off. Last, an index that does not fit an int ends the
// face's `while(iss >> i)` quietly: read_OBJ() returns true with a polygon of 2 vertices.
#include "reader_reproducer.h"

#include <CGAL/IO/OBJ.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <sstream>

int main()
{
  print_version();
  bool shown = false;
  const std::string files[] = {"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n",
                               "v 0 0 0\nf -3 -2 -1\nv 1 0 0\nv 0 1 0\n", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 5\n",
                               "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999\n"};
  for(const std::string& bytes : files)
  {
    std::printf("\n");
    print_bytes(bytes);
    shown |= run_in_child("CGAL::IO::read_OBJ(std::istream&, points, polygons)", [&] {
      std::istringstream in(bytes);
      Points points;
      Polygons polygons;
      const bool ok = CGAL::IO::read_OBJ(in, points, polygons);
      const bool out_of_range = print_soup("read_OBJ", ok, points, polygons) > 0;
      bool short_polygon = false;
      for(const std::vector<std::size_t>& polygon : polygons)
        short_polygon |= polygon.size() < 3;
      if(short_polygon)
        std::printf("a polygon of fewer than 3 vertices (the file's face has 3)\n");
      return (ok && (out_of_range || short_polygon)) ? 1 : 0;
    }) != Outcome::clean;
    const Temp_file file(bytes, ".obj");
    shown |= run_in_child("CGAL::IO::read_polygon_mesh(\"x.obj\", Surface_mesh&)", [&] {
      Mesh mesh;
      const bool ok = CGAL::IO::read_polygon_mesh(file.name(), mesh);
      std::printf("read_polygon_mesh returned %s (%zu vertices, %zu faces)\n", ok ? "true" : "false",
                  std::size_t(mesh.number_of_vertices()), std::size_t(mesh.number_of_faces()));
      return 0;
    }) != Outcome::clean;
  }
  return shown ? EXIT_FAILURE : EXIT_SUCCESS;
}
