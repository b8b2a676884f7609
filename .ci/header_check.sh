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
# CI: every header of the package (public and internal) compiles on its own, as CGAL's header
# check requires: a file that includes only it, -fsyntax-only, against the CGAL whose include
# folder is given (default: Debian's, /usr/include). The package's headers: the repository's
# include/, or the folder given second (.ci/upstream_branch.sh: the CGAL branch's). With
# MESH_SALIENCY_HEADER_DEPS=DIR, the files each header includes, transitively, are written to
# DIR/<header path with / as _>.d (GCC's -MD), for the dependency check.
#   .ci/header_check.sh [CGAL_INCLUDE_DIR [PACKAGE_INCLUDE_DIR]]
set -euo pipefail
cd "$(dirname "$0")/.."
cgal_include=${1:-/usr/include}
package_include=$(cd "${2:-include}" && pwd)
deps=${MESH_SALIENCY_HEADER_DEPS:-}
[ -z "$deps" ] || mkdir -p "$deps"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# /usr/include is searched already (as -isystem it would break libstdc++'s #include_next)
cgal_flags=()
[ "$cgal_include" != /usr/include ] && cgal_flags=(-isystem "$cgal_include")
failed=0
count=0
for header in $(cd "$package_include" && find CGAL -name '*.h' | sort); do
  count=$((count + 1))
  printf '#include <%s>\nint main() { return 0; }\n' "$header" > "$work/check.cpp"
  dep_flags=()
  [ -z "$deps" ] || dep_flags=(-MD -MF "$deps/$(echo "$header" | tr / _).d")
  if ! g++ -std=c++17 -fsyntax-only -Wall -Wextra -Werror -I "$package_include" "${cgal_flags[@]}" "${dep_flags[@]}" "$work/check.cpp" \
       > "$work/log" 2>&1; then
    echo "FAILED: $header does not compile on its own:" >&2
    head -20 "$work/log" >&2
    failed=$((failed + 1))
  fi
done
echo "header check ($package_include against $cgal_include): $((count - failed)) of $count headers compile on their own"
[ "$failed" -eq 0 ]
