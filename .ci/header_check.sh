#!/usr/bin/env bash
# Copyright (c) 2026 The Mesh_saliency authors.
# This file is part of the Mesh_saliency package for CGAL.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# CI: every header of the package (public and internal) compiles on its own, as CGAL's header
# check requires: a file that includes only it, -fsyntax-only, against the CGAL whose include
# folder is given (default: Debian's, /usr/include).
#   .ci/header_check.sh [CGAL_INCLUDE_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
cgal_include=${1:-/usr/include}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# /usr/include is searched already (as -isystem it would break libstdc++'s #include_next)
cgal_flags=()
[ "$cgal_include" != /usr/include ] && cgal_flags=(-isystem "$cgal_include")
failed=0
count=0
for header in $(cd include && find CGAL -name '*.h' | sort); do
  count=$((count + 1))
  printf '#include <%s>\nint main() { return 0; }\n' "$header" > "$work/check.cpp"
  if ! g++ -std=c++17 -fsyntax-only -Wall -Wextra -Werror -I include "${cgal_flags[@]}" "$work/check.cpp" \
       > "$work/log" 2>&1; then
    echo "FAILED: $header does not compile on its own:" >&2
    head -20 "$work/log" >&2
    failed=$((failed + 1))
  fi
done
echo "header check ($cgal_include): $((count - failed)) of $count headers compile on their own"
[ "$failed" -eq 0 ]
