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
// PLY: the readers loop over an element's announced number of items and, for each, over its
// properties (CGAL/IO/PLY.h, internal::read_PLY(); Surface_mesh/IO/PLY.h, read_PLY()). An
// element without properties reads no byte per item, so nothing ends the loop but its count:
// "element junk 9223372036854775807" (a 65-byte file) keeps read_PLY() busy for centuries,
// and "element vertex N" without properties makes N points (0, 0, 0) out of no byte at all.
// Every reading runs in a child process killed by SIGALRM after a few seconds, so that the
// program ends: the hang shows as "did not return within N s". The time of a bounded count
// (10^9 items) gives the rate, and the time of the real count.
#include "reader_reproducer.h"

#include <CGAL/IO/PLY.h>

#include <chrono>
#include <sstream>

static std::string ply_with_element(const char* element)
{
  return std::string("ply\nformat ascii 1.0\nelement ") + element + "\nend_header\n";
}

static double soup_seconds(const std::string& bytes, bool& ok, std::size_t& points_read)
{
  std::istringstream in(bytes);
  Points points;
  Polygons polygons;
  const auto start = std::chrono::steady_clock::now();
  ok = CGAL::IO::read_PLY(in, points, polygons);
  const std::chrono::duration<double> time = std::chrono::steady_clock::now() - start;
  points_read = points.size();
  return time.count();
}

int main()
{
  print_version();
  bool shown = false;
  const unsigned limit = 10; // seconds

  const std::string bounded = ply_with_element("junk 1000000000");
  print_bytes(bounded);
  shown |= run_in_child("CGAL::IO::read_PLY(std::istream&, points, polygons), 10^9 items of no property", [&] {
    bool ok = false;
    std::size_t points = 0;
    const double seconds = soup_seconds(bounded, ok, points);
    std::printf("read_PLY returned %s after %.2f s: %.2f ns an item, so 2^63 - 1 items take %.0f years\n",
                ok ? "true" : "false", seconds, seconds, seconds * 9.223372036854775807e9 / (3600. * 24 * 365));
    return seconds > 0.5 ? 1 : 0;
  }, 120) != Outcome::clean;

  const std::string hang = ply_with_element("junk 9223372036854775807");
  std::printf("\n");
  print_bytes(hang);
  shown |= run_in_child("CGAL::IO::read_PLY(std::istream&, points, polygons)", [&] {
    bool ok = false;
    std::size_t points = 0;
    const double seconds = soup_seconds(hang, ok, points);
    std::printf("read_PLY returned %s after %.2f s\n", ok ? "true" : "false", seconds);
    return 0;
  }, limit) != Outcome::clean;
  shown |= run_in_child("CGAL::IO::read_PLY(std::istream&, Surface_mesh&)", [&] {
    std::istringstream in(hang);
    Mesh mesh;
    const bool ok = CGAL::IO::read_PLY(in, mesh);
    std::printf("read_PLY returned %s\n", ok ? "true" : "false");
    return 0;
  }, limit) != Outcome::clean;

  const std::string points_from_nothing = ply_with_element("vertex 1000000");
  std::printf("\n");
  print_bytes(points_from_nothing);
  shown |= run_in_child("CGAL::IO::read_PLY(std::istream&, points, polygons), a vertex element of no property", [&] {
    bool ok = false;
    std::size_t points = 0;
    const double seconds = soup_seconds(points_from_nothing, ok, points);
    std::printf("read_PLY returned %s after %.2f s with %zu points, out of a %zu-byte file\n", ok ? "true" : "false",
                seconds, points, points_from_nothing.size());
    return (ok && points != 0) ? 1 : 0;
  }, limit) != Outcome::clean;
  return shown ? EXIT_FAILURE : EXIT_SUCCESS;
}
