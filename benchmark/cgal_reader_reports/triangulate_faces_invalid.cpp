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
// Not a reader's, but met on the way from a file to a mesh (found by this package's fuzzer
// through an OBJ file): CGAL::Polygon_mesh_processing::triangulate_faces() on a valid
// Surface_mesh, an open cube whose top is a non-planar pentagon, returns true and leaves
// halfedges whose next and prev do not match (is_valid_polygon_mesh(): "prev(next(hd)) != hd"),
// so that a later circulation around a vertex never ends. CGAL 5.5.1: present; 6.1.1 (whose
// triangulate_faces() was rewritten): the mesh stays valid.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/version_macros.h>

#include <cstdio>
#include <cstdlib>
#include <vector>

int main()
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  using Point = CGAL::Epick::Point_3;
  const std::vector<Point> points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                     {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const std::vector<std::vector<std::size_t>> polygons = {
    {0, 3, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  std::printf("CGAL %s\n", CGAL_VERSION_STR);
  CGAL::Surface_mesh<Point> mesh;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  const bool valid_before = CGAL::is_valid_polygon_mesh(mesh);
  const bool triangulated = PMP::triangulate_faces(mesh);
  const bool valid_after = CGAL::is_valid_polygon_mesh(mesh, true);
  std::printf("valid before: %s; triangulate_faces() returned %s, %zu faces; valid after: %s\n",
              valid_before ? "yes" : "no", triangulated ? "true" : "false", std::size_t(num_faces(mesh)),
              valid_after ? "yes" : "no");
  return valid_before && triangulated && !valid_after ? EXIT_FAILURE : EXIT_SUCCESS;
}
