#!/usr/bin/env bash
# Copyright (c) 2026 The Mesh_saliency authors.
# This file is part of the Mesh_saliency package for CGAL.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Author(s): The Mesh_saliency authors
#
# The package in CGAL's own form: unpacks CGAL 6.1.1, lays the package into the tree as CGAL's
# packages are laid out,
#   CGAL-6.1.1/Mesh_saliency/{include,examples/Mesh_saliency,test/Mesh_saliency,
#                             doc/Mesh_saliency,benchmark/Mesh_saliency,package_info/Mesh_saliency}
# (plus Mesh_saliency/cmake/, the CMake code its examples and tests share), registers the
# package's named parameters CGAL's way, a CGAL_add_named_parameter() line each in
# CGAL/STL_Extension/internal/parameters_interface.h, and switches the package's parameters.h to
# them (CGAL_MESH_SALIENCY_REGISTERED_NAMED_PARAMETERS 1: CGAL's tags, '.'-chaining). Then,
# unless told not to, configures, builds (warnings are errors) and runs the examples and the
# tests there with CTest; test_named_parameters_chained checks the '.'-chained form.
#   .ci/upstream_tree.sh [--no-build] [TREE_FOLDER]   (default build-upstream)
# The CGAL tarball: $MESH_SALIENCY_CGAL_TARBALL, else ../shared/cgal/CGAL-6.1.1.tar.gz.
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$PWD
build=1
if [ "${1:-}" = "--no-build" ]; then build=0; shift; fi
root=${1:-build-upstream}
start=$(date +%s)

rm -rf "$root"
. .ci/cgal_release.sh
unpack_cgal_release "$root"
cgal=$cgal_root
pkg=$cgal/Mesh_saliency
echo "+ laying the package into $pkg"
mkdir -p "$pkg"/{include,examples,test,doc,benchmark,package_info}
cp -r include/CGAL "$pkg/include/"
for part in examples test doc benchmark package_info; do
  cp -r "$part/Mesh_saliency" "$pkg/$part/"
done
cp -r cmake "$pkg/"

# The named parameters, one line each, as CGAL's packages list theirs.
interface=$cgal/include/CGAL/STL_Extension/internal/parameters_interface.h
names=$(sed -n 's/^CGAL_MESH_SALIENCY_NAMED_PARAMETER(\([a-z_]*\))$/\1/p' include/CGAL/Mesh_saliency/parameters.h)
if [ -z "$names" ]; then
  echo "error: no CGAL_MESH_SALIENCY_NAMED_PARAMETER(...) lines in include/CGAL/Mesh_saliency/parameters.h" >&2
  exit 1
fi
{
  echo
  echo "// List of named parameters used in the package 'Mesh_saliency'"
  for name in $names; do echo "CGAL_add_named_parameter(${name}_t, ${name}, ${name})"; done
} >> "$interface"
header=$pkg/include/CGAL/Mesh_saliency/parameters.h
sed -i 's/^#define CGAL_MESH_SALIENCY_REGISTERED_NAMED_PARAMETERS 0$/#define CGAL_MESH_SALIENCY_REGISTERED_NAMED_PARAMETERS 1/' "$header"
grep -q '^#define CGAL_MESH_SALIENCY_REGISTERED_NAMED_PARAMETERS 1$' "$header" || {
  echo "error: could not switch $header to the registered named parameters" >&2
  exit 1
}
echo "registered $(echo $names | wc -w) named parameters in $interface"
[ "$build" = 1 ] || exit 0

# Examples and tests, each folder configured on its own as CGAL's testsuite does; CGAL from the
# tree (its headers, then the package's: CGALConfig.cmake of a release does not know the package).
# Header-only, as CGAL builds its packages: no precompiled header, no compiled core
# (cmake/Mesh_saliency_common.cmake), so that CI also builds every example and test that way.
for part in examples test; do
  dir=$root/build-$part
  echo "+ cmake -S $pkg/$part/Mesh_saliency -B $dir -DCGAL_DIR=$cgal/lib/cmake/CGAL -DMESH_SALIENCY_WERROR=ON -DMESH_SALIENCY_PRECOMPILED_HEADERS=OFF"
  cmake -S "$pkg/$part/Mesh_saliency" -B "$dir" -DCMAKE_BUILD_TYPE=Release \
    -DCGAL_DIR="$cgal/lib/cmake/CGAL" -DMESH_SALIENCY_WERROR=ON -DMESH_SALIENCY_PRECOMPILED_HEADERS=OFF >/dev/null
  echo "+ cmake --build $dir -j2"
  cmake --build "$dir" -j2
  echo "+ ctest --test-dir $dir -j2 --output-on-failure"
  ctest --test-dir "$dir" -j2 --output-on-failure
done
echo "upstream tree: $(( $(date +%s) - start )) s"
