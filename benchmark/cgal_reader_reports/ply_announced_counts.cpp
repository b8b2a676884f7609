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
// PLY: the readers allocate what the file announces before reading the bytes that would back
// it. PLY_read_typed_list_with_typed_size::get() (CGAL/IO/PLY/PLY_reader.h) resizes a list to
// its count before reading its items: a 4-byte count 10^8 in a binary face (12 bytes of body)
// allocates and zeroes 400 MB, and a count of 2^32 - 1 would ask for 16 GB; a signed count -1
// becomes 2^64 - 1 and std::length_error is thrown out of read_PLY(). The Surface_mesh reader
// (Surface_mesh/IO/PLY.h, read_PLY(std::istream&, Surface_mesh&)) reserves the mesh for the
// announced "element vertex 1000000000" before reading a vertex: 4 GB of v:connectivity
// first, then 24 GB of v:point, then 4 GB for its own map of vertices, about 32 GB asked for
// by a 115-byte file (the soup reader pushes the points back one by one: not affected).
// This program's operator new records the largest block asked for, and refuses (throws
// std::bad_alloc) any block over 1 GiB, so that nothing is allocated for real beyond that, with
// or without ASan; the peak resident set size (getrusage) shows what was touched.
#include "reader_reproducer.h"

#include <CGAL/IO/PLY.h>

#include <sys/resource.h>

#include <atomic>
#include <cstdint>
#include <new>
#include <stdexcept>
#include <sstream>

static std::atomic<std::size_t> largest_request{0};
static const std::size_t refused_above = std::size_t(1) << 30;

void* operator new(std::size_t size)
{
  std::size_t seen = largest_request.load();
  while(size > seen && !largest_request.compare_exchange_weak(seen, size))
  {
  }
  void* p = size > refused_above ? nullptr : std::malloc(size == 0 ? 1 : size);
  if(p == nullptr)
    throw std::bad_alloc();
  return p;
}
void* operator new[](std::size_t size) { return operator new(size); }
// Not inlined: g++ 12 -O2 would see free() called on a pointer from operator new in the callers
// and warn (-Wmismatched-new-delete), not knowing that this operator new is malloc().
__attribute__((noinline)) static void release(void* p) noexcept { std::free(p); }
void operator delete(void* p) noexcept { release(p); }
void operator delete[](void* p) noexcept { release(p); }
void operator delete(void* p, std::size_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t) noexcept { release(p); }

static long peak_rss_mb()
{
  rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024;
}

// Runs `read` and prints the largest block asked for and the growth of the peak RSS; returns 1
// when the reader asked for more than 16 MB (far more than the few bytes of these files).
static int measure(const char* reader, const std::function<bool()>& read)
{
  const long rss_before = peak_rss_mb();
  largest_request = 0;
  bool ok = false;
  std::string thrown;
  try
  {
    ok = read();
  }
  catch(const std::bad_alloc&)
  {
    thrown = "std::bad_alloc";
  }
  catch(const std::length_error& e)
  {
    thrown = std::string("std::length_error: ") + e.what();
  }
  catch(const std::exception& e)
  {
    thrown = std::string("an exception: ") + e.what();
  }
  const std::size_t largest = largest_request;
  if(thrown.empty())
    std::printf("%s returned %s", reader, ok ? "true" : "false");
  else
    std::printf("%s threw %s", reader, thrown.c_str());
  std::printf("; largest block asked for: %zu bytes (%.1f MB)%s; peak RSS grew by %ld MB\n", largest, largest / 1e6,
              largest > refused_above ? ", refused" : "", peak_rss_mb() - rss_before);
  return (largest > (std::size_t(16) << 20) || !thrown.empty()) ? 1 : 0;
}

int main()
{
  print_version();
  bool shown = false;

  const std::string header = "ply\nformat binary_little_endian 1.0\nelement face 1\n";
  std::string list_count = header + "property list uint int vertex_indices\nend_header\n";
  const std::uint32_t count = 100000000;
  list_count.append(reinterpret_cast<const char*>(&count), 4);
  list_count.append(8, '\0'); // two indices of the 10^8
  std::printf("\n");
  print_bytes(list_count);
  shown |= run_in_child("CGAL::IO::read_PLY(std::istream&, points, polygons): a list count 10^8", [&] {
    return measure("read_PLY", [&] {
      std::istringstream in(list_count);
      Points points;
      Polygons polygons;
      return CGAL::IO::read_PLY(in, points, polygons);
    });
  }) != Outcome::clean;

  std::string negative_count = header + "property list int int vertex_indices\nend_header\n";
  negative_count.append("\xff\xff\xff\xff", 4);
  std::printf("\n");
  print_bytes(negative_count);
  shown |= run_in_child("CGAL::IO::read_PLY(std::istream&, points, polygons): a list count -1", [&] {
    return measure("read_PLY", [&] {
      std::istringstream in(negative_count);
      Points points;
      Polygons polygons;
      return CGAL::IO::read_PLY(in, points, polygons);
    });
  }) != Outcome::clean;

  const std::string vertex_count = "ply\nformat ascii 1.0\nelement vertex 1000000000\nproperty float x\n"
                                   "property float y\nproperty float z\nend_header\n0 0 0\n";
  std::printf("\n");
  print_bytes(vertex_count);
  shown |= run_in_child("CGAL::IO::read_PLY(std::istream&, Surface_mesh&): element vertex 10^9", [&] {
    return measure("read_PLY", [&] {
      std::istringstream in(vertex_count);
      Mesh mesh;
      return CGAL::IO::read_PLY(in, mesh);
    });
  }) != Outcome::clean;
  // The soup reader pushes the vertices back one by one: not affected by this count.
  run_in_child("CGAL::IO::read_PLY(std::istream&, points, polygons): element vertex 10^9 (control)", [&] {
    return measure("read_PLY", [&] {
      std::istringstream in(vertex_count);
      Points points;
      Polygons polygons;
      return CGAL::IO::read_PLY(in, points, polygons);
    });
  });
  return shown ? EXIT_FAILURE : EXIT_SUCCESS;
}
