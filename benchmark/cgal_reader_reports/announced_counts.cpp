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
// CGAL::IO::internal::read_OFF() (CGAL/IO/OFF.h) resizes the points and polygons to the
// header's counts before it reads anything, and each polygon to the size its face line
// announces: a 20-byte file allocates what it says. Here 999999999 points and polygons: about
// 48 GB, std::bad_alloc (thrown out of a function documented to return false on bad input),
// or the out-of-memory killer, or ASan's "requested allocation size exceeds maximum".
// The address space is limited to 4 GB so that the reproducer fails fast (under ASan, which
// needs a large address space, run it with ASAN_OPTIONS=max_allocation_size_mb=4096 instead).
#include "reproducer.h"

#include <sys/resource.h>

#include <exception>

int main()
{
#if !defined(__SANITIZE_ADDRESS__)
  const rlimit limit{rlim_t(4) << 30, rlim_t(4) << 30};
  setrlimit(RLIMIT_AS, &limit);
#endif
  try
  {
    read_soup("OFF\n999999999 999999999 0\n");
  }
  catch(const std::exception& e)
  {
    std::printf("read_OFF threw %s\n", e.what());
  }
  try
  {
    read_soup("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n60000000000 0 1 2\n");
  }
  catch(const std::exception& e)
  {
    std::printf("read_OFF threw %s\n", e.what());
  }
  return 0;
}
