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
// STOFF (texture coordinates, no colours): File_scanner_OFF::scan_texture() reads
// entries[first_color_index + color_entries], but both members are set only in scan_vertex()
// when has_colors(), and the constructors leave them uninitialised. The stack is painted
// first so that the scanner's garbage is a large index, as it may be in any program.
#include "reproducer.h"

#include <cstring>

__attribute__((noinline)) void paint_stack()
{
  volatile unsigned char junk[1 << 16];
  for(std::size_t i = 0; i < sizeof junk; ++i)
    junk[i] = 0x7f;
}

int main()
{
  paint_stack();
  read_soup("STOFF\n3 1 0\n0 0 0 0 0\n1 0 0 1 0\n0 1 0 0 1\n3 0 1 2\n");
  return 0;
}
