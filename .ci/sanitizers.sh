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
# CI: the whole test suite built with AddressSanitizer + UBSan (g++, a build folder of its
# own), then a one-minute run of the libFuzzer target (clang). Needs the packages of the
# README's test command; installs clang-14 and libclang-rt-14-dev when missing.
#   .ci/sanitizers.sh [FUZZ_SECONDS]   (default 60; 0 skips the fuzzer)
set -euo pipefail
cd "$(dirname "$0")/.."
fuzz_seconds=${1:-60}
build=${MESH_SALIENCY_SANITIZE_DIR:-build-sanitize}
start=$(date +%s)
export DEBIAN_FRONTEND=noninteractive
# Any report fails the test that produced it.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}

# RelWithDebInfo with -O1 -g1 instead of -O2 -g: what the sanitizers recommend, line tables are
# all their reports need, and the CGAL-heavy files then compile in about half the time
# (each takes minutes with ASan at -O2 -g).
flags="-O1 -g1 -DNDEBUG"
# The test programs only: each CGAL-heavy file takes minutes under ASan, and the examples and
# the benchmark programs (SDF) run unsanitized in the README's test command already.
options="-DMESH_SALIENCY_SANITIZE=ON -DMESH_SALIENCY_TEST_UNITS=2 -DMESH_SALIENCY_BUILD_DOC=OFF -DMESH_SALIENCY_BUILD_EXAMPLES=OFF -DMESH_SALIENCY_BUILD_BENCHMARK=OFF"
echo "+ cmake -S . -B $build $options -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO=\"$flags\""
cmake -S . -B "$build" $options -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$flags" >/dev/null
echo "+ cmake --build $build -j2"
cmake --build "$build" -j2
echo "+ ctest --test-dir $build -j2 --output-on-failure"
ctest --test-dir "$build" -j2 --output-on-failure
echo "sanitized test suite: $(( $(date +%s) - start )) s"

if [ "$fuzz_seconds" -gt 0 ]; then
  if ! command -v clang++-14 >/dev/null || [ -z "$(ls /usr/lib/llvm-14/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a 2>/dev/null)" ]; then
    echo "+ apt-get install -y --no-install-recommends clang-14 libclang-rt-14-dev"
    apt-get install -y --no-install-recommends clang-14 libclang-rt-14-dev
  fi
  # A fixed seed: the same minute of fuzzing on every CI run, so that a failure is reproducible
  # rather than luck; longer runs (test/fuzz/run_fuzzer.sh) draw their own.
  MESH_SALIENCY_FUZZ_DIR="$build/fuzz" test/fuzz/run_fuzzer.sh "$fuzz_seconds" -seed=1
fi
echo "sanitizers: $(( $(date +%s) - start )) s in all"
