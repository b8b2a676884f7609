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
// GOCAD (.ts): CGAL::IO::read_GOCAD() (CGAL/IO/GOCAD.h) stores a TRGL's ids as
// `offset + i`, offset being minus the first VRTX's id, and never checks them against the
// vertices read: it returns true with an index 999999 among 3 points, and
// CGAL::IO::read_polygon_mesh("x.ts") then indexes its vector of vertices with it
// (Generic_facegraph_builder.h:144): ASan heap-buffer-overflow or SEGV. The VRTX ids are not
// looked up either, only counted from the first one: ids 10 20 30 (legal GOCAD) give indices
// 0 10 20. A first id of -2147483648 is a signed overflow in `offset -= i` (UBSan, stderr).
#include "reader_reproducer.h"

#include <CGAL/IO/GOCAD.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <sstream>

int main()
{
  print_version();
  bool shown = false;
  const std::string files[] = {
      "GOCAD TSurf 1\nTFACE\nVRTX 1 0 0 0\nVRTX 2 1 0 0\nVRTX 3 0 1 0\nTRGL 1 2 1000000\nEND\n",
      "GOCAD TSurf 1\nTFACE\nVRTX 10 0 0 0\nVRTX 20 1 0 0\nVRTX 30 0 1 0\nTRGL 10 20 30\nEND\n",
      "GOCAD TSurf 1\nTFACE\nVRTX -2147483648 0 0 0\nVRTX -2147483647 1 0 0\nVRTX -2147483646 0 1 0\n"
      "TRGL -2147483648 -2147483647 -2147483646\nEND\n"};
  for(const std::string& bytes : files)
  {
    std::printf("\n");
    print_bytes(bytes);
    shown |= run_in_child("CGAL::IO::read_GOCAD(std::istream&, points, polygons)", [&] {
      std::istringstream in(bytes);
      Points points;
      Polygons polygons;
      const bool ok = CGAL::IO::read_GOCAD(in, points, polygons);
      return (print_soup("read_GOCAD", ok, points, polygons) > 0 && ok) ? 1 : 0;
    }) != Outcome::clean;
    const Temp_file file(bytes, ".ts");
    shown |= run_in_child("CGAL::IO::read_polygon_mesh(\"x.ts\", Surface_mesh&)", [&] {
      Mesh mesh;
      const bool ok = CGAL::IO::read_polygon_mesh(file.name(), mesh);
      std::printf("read_polygon_mesh returned %s (%zu vertices, %zu faces)\n", ok ? "true" : "false",
                  std::size_t(mesh.number_of_vertices()), std::size_t(mesh.number_of_faces()));
      return 0;
    }) != Outcome::clean;
  }
  return shown ? EXIT_FAILURE : EXIT_SUCCESS;
}
