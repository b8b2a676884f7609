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
// The header parser computes h.set_halfedges(2 * n_h) with n_h an int read from the file
// (File_header_OFF_impl.h, operator>>(std::istream&, File_header_OFF&)): an edge count of
// 2^30 or more is a signed integer overflow, in binary headers (any int32) and in ASCII ones
// (1500000000 fits in an int). UBSan: "signed integer overflow: 2 * 1500000000".
#include "reproducer.h"

int main()
{
  read_soup("OFF\n3 1 1500000000\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  const char binary[] = "OFF BINARY\n"
                        "\x00\x00\x00\x00" // vertices
                        "\x00\x00\x00\x00" // faces
                        "\x7f\xff\xff\xff"; // edges
  read_soup(std::string(binary, sizeof binary - 1));
  return 0;
}
