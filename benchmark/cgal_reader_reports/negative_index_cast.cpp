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
// File_scanner_OFF::scan_facet() and scan_facet_vertex_index() read a face's size and indices
// as doubles and convert them with static_cast<std::size_t>(entries[k]): a negative value (or
// one beyond 2^64) is undefined behaviour. UBSan (-fsanitize=float-cast-overflow, part of
// clang's -fsanitize=undefined, explicit with g++): "-1 is outside the range of
// representable values of type 'unsigned long'". A negative size that wraps to a huge
// std::size_t then makes read_OFF() resize the polygon to it.
#include "reproducer.h"

#include <exception>

int main()
{
  read_soup("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n");
  try
  {
    read_soup("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n-3 0 1 2\n");
  }
  catch(const std::exception& e)
  {
    std::printf("read_OFF threw %s\n", e.what());
  }
  return 0;
}
