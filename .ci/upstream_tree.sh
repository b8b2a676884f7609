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
# The package in CGAL's own form: unpacks CGAL 6.1.1 and lays the package into the tree as a
# pull request to CGAL/cgal would (.ci/upstream_layout.sh, shared with .ci/upstream_branch.sh),
#   CGAL-6.1.1/Mesh_saliency/{include,examples/Mesh_saliency,test/Mesh_saliency,
#                             doc/Mesh_saliency,benchmark/Mesh_saliency,package_info/Mesh_saliency}
# with CGAL's standalone CMakeLists.txt in examples/, test/ and benchmark/; makes the pull
# request's changes to the other packages that the release has (the package's named parameters,
# a CGAL_add_named_parameter() line each in CGAL/STL_Extension/internal/parameters_interface.h;
# the package's license header CGAL/license/Mesh_saliency.h), so that parameters.h uses CGAL's
# tags and '.'-chaining (CGAL_MESH_SALIENCY_REGISTERED_NAMED_PARAMETERS 1). Then, unless told
# not to, configures, builds (warnings are errors) and runs the examples and the tests there
# through CGAL's create_single_source_cgal_program() and CTest, each folder configured on its
# own as CGAL's testsuite does, and configures the benchmark folder (not built: the README's
# build builds and runs the benchmark programs); test_named_parameters_chained checks the
# '.'-chained form. On success it writes TREE_FOLDER/upstream_tree.ok, the digest of the
# package folder it built, which .ci/upstream_branch.sh compares with its branch's instead of
# building again.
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
. .ci/upstream_layout.sh
unpack_cgal_release "$root"
cgal=$cgal_root
pkg=$cgal/$ms_package
echo "+ laying the package into $pkg"
ms_layout_package "$repo" "$pkg"

# The other packages' files, as the pull request changes them (other_packages.patch of
# .ci/upstream_branch.sh); the release has parameters_interface.h and the license headers.
interface=$cgal/include/CGAL/STL_Extension/internal/parameters_interface.h
ms_edit_parameters_interface "$interface" "$repo"
cp include/CGAL/license/$ms_package.h "$cgal/include/CGAL/license/"
echo "registered $(ms_named_parameters "$repo" | wc -l) named parameters in $interface"
[ "$build" = 1 ] || exit 0

# Examples and tests, each folder configured on its own as CGAL's testsuite does, with CGAL from
# the tree. A release's CGALConfig.cmake knows the headers of its include/ only: the package's
# are given with -I (not as CGAL's, which are system headers, so that its warnings are seen).
# The tests at -Og, as the repository's build compiles them (most of their compile time went to
# -O3; the suites run in seconds either way).
warnings="-Wall -Wextra -Wpedantic -Wshadow -Werror"
for part in examples test; do
  dir=$root/build-$part
  flags="-I$pkg/include $warnings"
  release_flags=
  [ "$part" = test ] && release_flags="-DCMAKE_CXX_FLAGS_RELEASE=-Og -DNDEBUG -Wno-maybe-uninitialized"
  echo "+ cmake -S $pkg/$part/$ms_package -B $dir -DCMAKE_BUILD_TYPE=Release -DCGAL_DIR=$cgal/lib/cmake/CGAL -DCGAL_ENABLE_TESTING=ON -DCMAKE_CXX_FLAGS='$flags' ${release_flags:+'$release_flags'}"
  cmake -S "$pkg/$part/$ms_package" -B "$dir" -DCMAKE_BUILD_TYPE=Release -DCGAL_DIR="$cgal/lib/cmake/CGAL" \
    -DCGAL_ENABLE_TESTING=ON -DCMAKE_CXX_FLAGS="$flags" ${release_flags:+"$release_flags"} >/dev/null
  echo "+ cmake --build $dir -j2"
  cmake --build "$dir" -j2
  echo "+ ctest --test-dir $dir -j2 --output-on-failure"
  ctest --test-dir "$dir" -j2 --output-on-failure
done
# The benchmark folder configures on its own (its programs are built by the README's build).
echo "+ cmake -S $pkg/benchmark/$ms_package -B $root/build-benchmark -DCGAL_DIR=$cgal/lib/cmake/CGAL"
cmake -S "$pkg/benchmark/$ms_package" -B "$root/build-benchmark" -DCMAKE_BUILD_TYPE=Release \
  -DCGAL_DIR="$cgal/lib/cmake/CGAL" >/dev/null
ms_package_digest "$pkg" > "$root/upstream_tree.ok"
echo "upstream tree: $(( $(date +%s) - start )) s"
