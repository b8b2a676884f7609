// Copyright (c) 2026 The Mesh_saliency authors.
//
// This file is part of CGAL (www.cgal.org).
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : The Mesh_saliency authors

// The shapes that made a step superlinear (issue 25), at growing sizes, through the shipped
// programs' path: the file written, read and checked (read_polygon_mesh_checked()), repaired,
// then the vertex saliency and the segmentation.
// - strip: a nearly collinear zigzag triangle strip (vertex i at (i 1e-3, 1e-9 (i mod 2), 0)),
//   as a binary PLY: one vertex in 18 a salient feature, which made the opposite-feature
//   search quadratic;
// - pinched: one OFF polygon through the same 3 points again and again, which CGAL's repair
//   (split_pinched_polygons_in_polygon_soup) splits in quadratic time.
// Prints, per size, the seconds of each step and their ratio to the smallest size's, then the
// exponent of a least-squares fit of log(time) against log(size) from the smallest to the
// largest.
//   worst_case_scaling [largest_strip_vertices [largest_pinched_references]]
// (default 1000000 and 1500000; the sizes go up by about 3 from 10,000).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Real_timer.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Mesh_saliency/IO/read_mesh.h>
#include <CGAL/mesh_saliency.h>
#include <CGAL/saliency_segmentation.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace {

using Mesh = CGAL::Surface_mesh<CGAL::Epick::Point_3>;
namespace ms = CGAL::Mesh_saliency;

void write_strip(const std::string& path, std::size_t n)
{
  std::ofstream out(path, std::ios::binary);
  out << "ply\nformat binary_little_endian 1.0\nelement vertex " << n
      << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << n - 2
      << "\nproperty list uchar int vertex_indices\nend_header\n";
  auto put = [&out](const void* p, std::size_t size) { out.write(static_cast<const char*>(p), std::streamsize(size)); };
  for(std::size_t i = 0; i < n; ++i)
  {
    const float p[3] = {float(double(i) * 1e-3), float(1e-9 * double(i % 2)), 0.f};
    put(p, sizeof p); // the machines this runs on are little-endian
  }
  for(std::size_t i = 0; i + 2 < n; ++i)
  {
    const unsigned char three = 3;
    const std::int32_t even[3] = {std::int32_t(i), std::int32_t(i + 1), std::int32_t(i + 2)};
    const std::int32_t odd[3] = {std::int32_t(i + 1), std::int32_t(i), std::int32_t(i + 2)};
    put(&three, 1);
    put(i % 2 == 0 ? even : odd, sizeof even);
  }
}

void write_pinched(const std::string& path, std::size_t references)
{
  std::ofstream out(path, std::ios::binary);
  out << "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n" << references;
  for(std::size_t k = 0; k < references; ++k)
    out << ' ' << k % 3;
  out << '\n';
}

struct Row
{
  std::size_t size;
  double read, pipeline;
};

double exponent(const std::vector<Row>& rows, double Row::*time)
{
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for(const Row& r : rows)
  {
    const double x = std::log(double(r.size)), y = std::log((std::max)(r.*time, 1e-6));
    sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  const double n = double(rows.size());
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

void report(const char* name, const std::vector<Row>& rows, bool with_pipeline)
{
  std::printf("\n%s\n| size | read s | ratio | %s\n|---:|---:|---:|%s\n", name,
              with_pipeline ? "saliency + segmentation s | ratio |" : "", with_pipeline ? "---:|---:|" : "");
  for(const Row& r : rows)
  {
    std::printf("| %zu | %.3f | %.1f |", r.size, r.read, r.read / rows.front().read);
    if(with_pipeline)
      std::printf(" %.3f | %.1f |", r.pipeline, r.pipeline / rows.front().pipeline);
    std::printf("\n");
  }
  std::printf("exponent (size %zu to %zu): read %.2f", rows.front().size, rows.back().size, exponent(rows, &Row::read));
  if(with_pipeline)
    std::printf(", saliency + segmentation %.2f", exponent(rows, &Row::pipeline));
  std::printf("\n");
}

std::vector<std::size_t> sizes(std::size_t largest)
{
  std::vector<std::size_t> out;
  for(std::size_t s = 10000; s < largest; s *= 3)
    out.push_back(s);
  out.push_back(largest);
  return out;
}

} // namespace

int main(int argc, char* argv[])
{
  const std::size_t largest_strip = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 1000000;
  const std::size_t largest_pinched = argc > 2 ? std::strtoul(argv[2], nullptr, 10) : 1500000;
  if(largest_strip < 10000 || largest_pinched < 10000)
  {
    std::cerr << "worst_case_scaling: the largest sizes must be at least 10000\n";
    return EXIT_FAILURE;
  }
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "mesh_saliency_worst_case";
  std::filesystem::create_directories(dir);
  try
  {
    std::vector<Row> strip, pinched;
    for(std::size_t n : sizes(largest_strip))
    {
      const std::string file = (dir / "strip.ply").string();
      write_strip(file, n);
      Mesh m;
      CGAL::Real_timer read, pipeline;
      read.start();
      ms::read_polygon_mesh_checked(file, m, {true, true});
      read.stop();
      pipeline.start();
      auto ids = m.add_property_map<Mesh::Face_index, std::size_t>("f:id", 0).first;
      const std::size_t segments = ms::segmentation_via_saliency_values(m, ids);
      pipeline.stop();
      std::fprintf(stderr, "strip %zu vertices: %zu segments\n", n, segments);
      strip.push_back({n, read.time(), pipeline.time()});
    }
    for(std::size_t n : sizes(largest_pinched))
    {
      const std::string file = (dir / "pinched.off").string();
      write_pinched(file, n);
      Mesh m;
      CGAL::Real_timer read;
      read.start();
      ms::read_polygon_mesh_checked(file, m, {true, true});
      read.stop();
      std::fprintf(stderr, "pinched %zu references: %zu faces\n", n, std::size_t(num_faces(m)));
      pinched.push_back({n, read.time(), 0});
    }
    report("zigzag strip (binary PLY), by vertices", strip, true);
    report("pinched polygon (OFF, read with repair), by references", pinched, false);
  }
  catch(const std::exception& e)
  {
    std::cerr << "worst_case_scaling: " << e.what() << "\n";
    std::filesystem::remove_all(dir);
    return EXIT_FAILURE;
  }
  std::filesystem::remove_all(dir);
  return EXIT_SUCCESS;
}
