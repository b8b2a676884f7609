// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

// Writes a generated model in the benchmark's format, for tests that need a data folder
// without downloaded data: a sphere with five limbs (make_limbed_sphere()) as OFF, and its
// known parts as a .seg file.
//   make_test_model SUBDIVISIONS OUT.off OUT.seg      (20 * 4^SUBDIVISIONS triangles)

#include <CGAL/Mesh_saliency/seg_io.h>
#include <CGAL/Mesh_saliency/shapes.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <string>

int main(int argc, char** argv)
{
  namespace ms = CGAL::Mesh_saliency;
  if(argc != 4)
  {
    std::cerr << "usage: make_test_model SUBDIVISIONS OUT.off OUT.seg\n";
    return 2;
  }
  try
  {
    const int subdivisions = std::atoi(argv[1]);
    if(subdivisions < 0 || subdivisions > 8)
      throw std::runtime_error("SUBDIVISIONS must be in [0, 8]");
    const ms::Generated_shape shape =
      ms::make_limbed_sphere(unsigned(subdivisions), {{{0, 1, 0}, 0.45, 0.55}, {{1, 0.25, 0}, 0.3, 1.1},
                                                      {{-1, 0.25, 0.1}, 0.3, 1.0}, {{0.45, -1, 0}, 0.35, 1.3},
                                                      {{-0.45, -1, -0.1}, 0.35, 1.2}});
    std::ofstream off(argv[2]);
    off.precision(17);
    off << "OFF\n" << shape.points.size() << " " << shape.triangles.size() << " 0\n";
    for(const auto& p : shape.points)
      off << p[0] << " " << p[1] << " " << p[2] << "\n";
    for(const auto& t : shape.triangles)
      off << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
    if(!off.flush())
      throw std::runtime_error(std::string("cannot write ") + argv[2]);
    ms::write_seg(argv[3], shape.part_of_triangle);
  }
  catch(const std::exception& e)
  {
    std::cerr << "make_test_model: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
