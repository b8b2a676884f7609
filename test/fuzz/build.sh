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
# Builds the libFuzzer target with clang and AddressSanitizer + UBSan:
#   test/fuzz/build.sh [BUILD_DIR]      (default: build-fuzz at the top of the repository)
# Needs clang-14 (or $CXX) and libclang-rt-14-dev (Debian), plus the package's dependencies.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
out=${1:-${MESH_SALIENCY_FUZZ_DIR:-$repo/build-fuzz}}
cxx=${CXX_FUZZ:-$(command -v clang++-14 || command -v clang++)}
mkdir -p "$out"
if [ "$out/fuzz_pipeline" -nt "$here/fuzz_pipeline.cpp" ] && [ "$out/fuzz_pipeline" -nt "$here/ubsan_ignorelist.txt" ] && \
   [ -z "$(find "$repo/include" -newer "$out/fuzz_pipeline" -name '*.h' -print -quit)" ]; then
  echo "fuzz_pipeline is up to date in $out"
  exit 0
fi
echo "+ $cxx ... -o $out/fuzz_pipeline"
# -O1 as libFuzzer recommends; CGAL's own assertions on (no NDEBUG), so that a precondition
# of CGAL that the package relies on fails loudly instead of running on.
"$cxx" -std=c++17 -O1 -g -fno-omit-frame-pointer \
  -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
  -fsanitize-ignorelist="$here/ubsan_ignorelist.txt" \
  -Wall -Wextra -Wpedantic -Wshadow -Werror \
  -I "$repo/include" \
  "$here/fuzz_pipeline.cpp" -o "$out/fuzz_pipeline" -lgmp -lmpfr
