#!/usr/bin/env bash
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
# CI: the repository's form of the package against CGAL's current release (6.1.1; Debian 12 has
# 5.5.1): unpacks the release into build-deps/, then builds the examples and the test programs
# against it with warnings as errors and runs them with CTest (the benchmark programs and the
# manual only in the README's build against 5.5.1).
# The CGAL tarball: $MESH_SALIENCY_CGAL_TARBALL, else ../shared/cgal/CGAL-6.1.1.tar.gz.
#   .ci/cgal6.sh [BUILD_FOLDER]   (default build-cgal6)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build-cgal6}
start=$(date +%s)
. .ci/cgal_release.sh
unpack_cgal_release build-deps
name=$(basename "$cgal_root")
config=$cgal_root/lib/cmake/CGAL
options="-DCMAKE_BUILD_TYPE=Release -DMESH_SALIENCY_WERROR=ON -DMESH_SALIENCY_BUILD_BENCHMARK=OFF -DMESH_SALIENCY_BUILD_DOC=OFF"
echo "+ cmake -S . -B $build -DCGAL_DIR=$config $options"
log=$(cmake -S . -B "$build" -DCGAL_DIR="$config" $options 2>&1) || { echo "$log"; exit 1; }
echo "$log" | grep -E "CGAL|Mesh_saliency" || true
grep -q "^CGAL_DIR:[A-Z]*=$config\$" "$build/CMakeCache.txt" || { echo "error: $build does not use $config" >&2; exit 1; }
echo "+ cmake --build $build -j2"
cmake --build "$build" -j2
echo "+ ctest --test-dir $build -j2 --output-on-failure"
ctest --test-dir "$build" -j2 --output-on-failure
echo "CGAL $name: $(( $(date +%s) - start )) s"
