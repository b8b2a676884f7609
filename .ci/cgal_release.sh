# Copyright (c) 2026 The Mesh_saliency authors.
#
# This file is part of the Mesh_saliency package for CGAL (www.cgal.org).
#
# $URL$
# $Id$
# SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
#
# Author(s)     : The Mesh_saliency authors
#
# Sourced by .ci/cgal6.sh and .ci/upstream_tree.sh. unpack_cgal_release FOLDER unpacks CGAL's
# release tarball into FOLDER and sets cgal_root to the absolute path of the CGAL-x.y.z folder.
# The tarball: $MESH_SALIENCY_CGAL_TARBALL, else ../shared/cgal/CGAL-6.1.1.tar.gz (relative to
# the repository's top folder, the current folder of both scripts).
unpack_cgal_release() {
  local tarball=${MESH_SALIENCY_CGAL_TARBALL:-../shared/cgal/CGAL-6.1.1.tar.gz}
  if [ ! -f "$tarball" ]; then
    echo "error: no CGAL release tarball at $tarball (set MESH_SALIENCY_CGAL_TARBALL to one)" >&2
    return 1
  fi
  local name
  name=$(tar -tzf "$tarball" 2>/dev/null | head -1 | cut -d/ -f1 || true) # head closes the pipe early
  mkdir -p "$1"
  rm -rf "${1:?}/$name"
  tar -xzf "$tarball" -C "$1"
  if [ -z "$name" ] || [ ! -f "$1/$name/lib/cmake/CGAL/CGALConfig.cmake" ]; then
    echo "error: $tarball does not hold a CGAL release (no CGAL-*/lib/cmake/CGAL/CGALConfig.cmake)" >&2
    return 1
  fi
  cgal_root=$(cd "$1/$name" && pwd)
}
