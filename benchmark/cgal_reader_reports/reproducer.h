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
// What the reproducers share: an OFF text read by CGAL's polygon soup reader, the one that
// CGAL::IO::read_polygon_mesh() and read_OFF(Surface_mesh) use.
#ifndef CGAL_READER_REPORTS_REPRODUCER_H
#define CGAL_READER_REPORTS_REPRODUCER_H

#include <CGAL/IO/OFF.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/version_macros.h>

#include <array>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

inline bool read_soup(const std::string& text)
{
  std::printf("CGAL %s, reading:\n%s\n", CGAL_VERSION_STR, text.c_str());
  std::istringstream in(text);
  std::vector<CGAL::Simple_cartesian<double>::Point_3> points;
  std::vector<std::vector<std::size_t>> polygons;
  const bool ok = CGAL::IO::read_OFF(in, points, polygons);
  std::printf("read_OFF returned %s (%zu points, %zu polygons)\n", ok ? "true" : "false", points.size(),
              polygons.size());
  return ok;
}

#endif
