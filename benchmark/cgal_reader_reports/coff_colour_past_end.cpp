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
// COFF: File_scanner_OFF::scan_color() reads entries[first_color_index + 2] without checking
// how many values the vertex line has. Vertex 0 has an RGB colour, which sets has_vcolors()
// for good; vertex 1 has none, so its line has 3 values and scan_color() reads entries[3..5].
// With -D_GLIBCXX_ASSERTIONS: "__n < this->size()" fails; with ASan and
// -D_GLIBCXX_SANITIZE_VECTOR: container-overflow; else garbage colours, silently.
#include "reproducer.h"

int main()
{
  read_soup("COFF\n3 1 0\n0 0 0 255 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  // A face colour of two values (neither 1, 3 nor 4) reads entries[size + 3] in the same way.
  read_soup("COFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 255 0\n");
  return 0;
}
