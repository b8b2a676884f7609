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
# What a pull request to CGAL/cgal would contain, and CGAL's checks of it:
#   OUT/Mesh_saliency/          the package folder in CGAL's repository layout
#                               (.ci/upstream_layout.sh, the same as .ci/upstream_tree.sh's)
#   OUT/other_packages.patch    a unified diff (git apply / patch -p1 at the top of a CGAL
#                               checkout) of the files of other packages it touches, written
#                               against CGAL/cgal at the commit $ms_cgal_commit
#   OUT/other_packages.unbased/ what the patch would add to the files it could not be based on
#                               (no copy of them at hand), with where it goes
# The base files: $MESH_SALIENCY_CGAL_BASE_DIR/<path> when set (e.g. a CGAL checkout at that
# commit), else raw.githubusercontent.com at the commit when there is network (not with
# MESH_SALIENCY_OFFLINE=1), else the CGAL 6.1.1 release's copy where the release has the file
# (parameters_interface.h, gpl_package_list.txt; not CHANGES.md, packages.txt, cgal_manual.bib);
# the patch's header says which file came from where, and the script which it could not base.
#
# Then, without network, on OUT:
#  1. the checks of CGAL's Scripts/developer_scripts/test_merge_of_branch that need neither git
#     history nor network: permissions; licenses (the SPDX line of every header against
#     package_info/Mesh_saliency/license.txt, as detect_packages_licenses with licensecheck);
#     CMakeLists.txt in every examples/*/ and test/*/; every .cpp there named in it; project
#     names (its regex); cmake_minimum_required first; SPDX, $Id$ and $URL$ in every header;
#     the license include in every GPL header; UTF-8 (and no BOM); no tabs, trailing white
#     space or CRLF in .txt/.h/.cpp/.hpp files; the headers of the manual exist; the documented
#     named parameters exist (compiled against the tree's patched parameters_interface.h);
#  2. every header compiled on its own against the tree (.ci/header_check.sh);
#  3. the dependency check: package_info/Mesh_saliency/dependencies generated as CGAL's
#     cgal_check_dependencies.sh does, the CGAL packages of every file the package's headers
#     include, transitively (from step 2's -MD lists), and compared with the committed file.
#     A release has one include/ folder: the package of each of its headers is read from the
#     header's $URL$ line, expanded by the release (".../blob/v6.1.1/<Package>/include/...");
#  4. the examples and tests built through create_single_source_cgal_program() and run in
#     CGAL's tree: .ci/upstream_tree.sh's build, reused when TREE_FOLDER/upstream_tree.ok says
#     it built this very package folder, else run here;
#  5. the manual with CGAL's doc system: not done; its files (Documentation/doc: BaseDoxyfile,
#     scripts, resources) are in neither the release tarball nor this repository.
#   .ci/upstream_branch.sh [--no-build] [--tree TREE_FOLDER] [OUT]
#   (defaults: TREE_FOLDER build-upstream, OUT build-branch; --no-build: no step 4)
# The CGAL tarball: $MESH_SALIENCY_CGAL_TARBALL, else ../shared/cgal/CGAL-6.1.1.tar.gz.
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$PWD
build=1
tree=build-upstream
while [ $# -gt 0 ]; do
  case "$1" in
    --no-build) build=0; shift ;;
    --tree) tree=$2; shift 2 ;;
    *) break ;;
  esac
done
out=${1:-build-branch}
start=$(date +%s)
. .ci/upstream_layout.sh
mkdir -p "$out"
out=$(cd "$out" && pwd)
pkg=$out/$ms_package
echo "+ laying the package into $pkg"
ms_layout_package "$repo" "$pkg"

# The tree: .ci/upstream_tree.sh's when it holds this package folder, else made here.
cgal=$(ls -d "$tree"/CGAL-* 2>/dev/null | head -1 || true)
if [ -n "$cgal" ] && [ -f "$tree/upstream_tree.ok" ] &&
   [ "$(cat "$tree/upstream_tree.ok")" = "$(ms_package_digest "$pkg")" ]; then
  echo "+ reusing $tree: .ci/upstream_tree.sh built and tested this package folder there"
elif [ -n "$cgal" ] && [ "$build" = 0 ] && [ -d "$cgal/$ms_package" ] &&
     [ "$(ms_package_digest "$cgal/$ms_package")" = "$(ms_package_digest "$pkg")" ]; then
  echo "+ reusing the layout of $tree (not built: --no-build)"
else
  echo "+ .ci/upstream_tree.sh $([ "$build" = 1 ] || echo '--no-build ')$tree"
  if [ "$build" = 1 ]; then .ci/upstream_tree.sh "$tree"; else .ci/upstream_tree.sh --no-build "$tree"; fi
  cgal=$(ls -d "$tree"/CGAL-* | head -1)
fi
cgal=$(cd "$cgal" && pwd)
release=$(basename "$cgal")
tarball=$(realpath "${MESH_SALIENCY_CGAL_TARBALL:-../shared/cgal/CGAL-6.1.1.tar.gz}")

failures=()
fail() { echo "FAILED: $*" >&2; failures+=("$1"); }

# ---- other_packages.patch ------------------------------------------------------------------
echo "+ writing $out/other_packages.patch (CGAL/cgal at $ms_cgal_commit)"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
rm -rf "$out/other_packages.unbased"
release_copy() {  # the path in the release of a file of CGAL/cgal, if the release has it
  case "$1" in
    */include/*) echo "include/${1#*/include/}" ;;
    *) echo "" ;;
  esac
}
network=0
if [ "${MESH_SALIENCY_OFFLINE:-0}" != 1 ] && command -v curl >/dev/null &&
   curl -fsS --max-time 15 -o /dev/null "https://raw.githubusercontent.com/CGAL/cgal/$ms_cgal_commit/LICENSE.md" 2>/dev/null; then
  network=1
fi
sources=()
unbased=()
for path in "${ms_other_files[@]}"; do
  base=$work/a/$path
  mkdir -p "$(dirname "$base")"
  source=""
  if [ -n "${MESH_SALIENCY_CGAL_BASE_DIR:-}" ] && [ -f "$MESH_SALIENCY_CGAL_BASE_DIR/$path" ]; then
    cp "$MESH_SALIENCY_CGAL_BASE_DIR/$path" "$base"
    source="$MESH_SALIENCY_CGAL_BASE_DIR/$path (given as CGAL/cgal at $ms_cgal_commit)"
  elif [ "$network" = 1 ] &&
       curl -fsS --max-time 60 -o "$base" "https://raw.githubusercontent.com/CGAL/cgal/$ms_cgal_commit/$path"; then
    source="CGAL/cgal at $ms_cgal_commit (raw.githubusercontent.com)"
  elif copy=$(release_copy "$path") && [ -n "$copy" ] &&
       tar -xzf "$tarball" -C "$work" "$release/$copy" 2>/dev/null; then
    # the release's copy, not the tree's, which .ci/upstream_tree.sh changed
    cp "$work/$release/$copy" "$base"
    source="the $release release's $copy (NOT CGAL/cgal at $ms_cgal_commit: offline)"
  fi
  if [ -z "$source" ]; then
    rm -f "$base"
    unbased+=("$path")
    continue
  fi
  sources+=("$path: $source")
  mkdir -p "$work/b/$(dirname "$path")"
  cp "$base" "$work/b/$path"
done
edit() {  # edit PATH FILE: the package's change to the file of CGAL/cgal at PATH
  case "$1" in
    */parameters_interface.h) ms_edit_parameters_interface "$2" "$repo" ;;
    */gpl_package_list.txt) ms_edit_gpl_package_list "$2" ;;
    */packages.txt) ms_edit_packages_txt "$2" ;;
    */cgal_manual.bib) ms_edit_manual_bib "$2" "$repo" ;;
    */CHANGES.md) ms_edit_changes "$2" ;;
  esac
}
{
  echo "Changes of the Mesh_saliency package to the files of other CGAL packages, a unified diff"
  echo "to apply at the top of a CGAL/cgal checkout (git apply, or patch -p1)."
  echo "Written against CGAL/cgal commit $ms_cgal_commit"
  echo "(https://github.com/CGAL/cgal/tree/$ms_cgal_commit); the base of each file:"
  for s in "${sources[@]}"; do echo "  $s"; done
  echo "  $ms_license_header: new file (the form generate_files.cmake gives a GPL package)"
  for u in "${unbased[@]}"; do echo "  $u: NOT IN THIS PATCH, no copy at hand (see other_packages.unbased/)"; done
  echo
} > "$out/other_packages.patch"
for path in "${ms_other_files[@]}"; do
  if [ -f "$work/b/$path" ]; then
    edit "$path" "$work/b/$path"
    diff -u --label "a/$path" --label "b/$path" "$work/a/$path" "$work/b/$path" >> "$out/other_packages.patch" || true
  fi
done
diff -u --label /dev/null --label "b/$ms_license_header" /dev/null "include/CGAL/license/$ms_package.h" >> "$out/other_packages.patch" || true
# The unbased files: the change made to an empty file shows what goes where.
for path in "${unbased[@]}"; do
  note=$out/other_packages.unbased/$path.add
  mkdir -p "$(dirname "$note")"
  case "$path" in
    */packages.txt) printf '%s\n' "Add after the line \\package_listing{Surface_mesh_segmentation}:" "\\package_listing{$ms_package}" > "$note" ;;
    */CHANGES.md) { echo "Add on top of the first release section (the next release), before its first '### ' entry:"; echo;
                    printf '## [Release x.y]\n\n### first\n' > "$work/changes"; ms_edit_changes "$work/changes"
                    sed -n '/^### \[/,/^### first$/p' "$work/changes" | sed '$d'; } > "$note" ;;
    *) { echo "Add at the end:"; : > "$work/empty"; edit "$path" "$work/empty"; cat "$work/empty"; } > "$note" ;;
  esac
  echo "NOTE: other_packages.patch is not based on $path (no copy offline, none in the $release release): what it adds is in $note" >&2
done
# The patch applies to its bases, and gives the files the tree was built with.
mkdir -p "$work/apply"
cp -r "$work/a/." "$work/apply/" 2>/dev/null || true
if (cd "$work/apply" && patch -p1 --quiet --dry-run < "$out/other_packages.patch" >/dev/null &&
    patch -p1 --quiet < "$out/other_packages.patch" >/dev/null); then
  cmp -s "$work/apply/$ms_license_header" "include/CGAL/license/$ms_package.h" ||
    fail "other_packages.patch: the license header it creates is not include/CGAL/license/$ms_package.h"
  interface=STL_Extension/include/CGAL/STL_Extension/internal/parameters_interface.h
  if [ -f "$work/apply/$interface" ] && [ "$(grep -c "CGAL_add_named_parameter" "$work/apply/$interface")" != \
       "$(grep -c "CGAL_add_named_parameter" "$cgal/include/CGAL/STL_Extension/internal/parameters_interface.h")" ]; then
    echo "NOTE: parameters_interface.h at $ms_cgal_commit and in the $release tree differ; the tree has the package's lines too"
  fi
else
  fail "other_packages.patch does not apply to its base files"
fi
# The license header: the form CGAL generates for a GPL package.
tar -xzf "$tarball" -C "$work" "$release/include/CGAL/license/Surface_mesh_segmentation.h"
if ! ms_generate_license_header "$work/$release/include" | cmp -s - "include/CGAL/license/$ms_package.h"; then
  fail "include/CGAL/license/$ms_package.h is not the header CGAL's template generates for the package"
fi
grep -qx "$ms_package $ms_package_name" "$cgal/include/CGAL/license/gpl_package_list.txt" 2>/dev/null ||
  grep -q "^+$ms_package $ms_package_name\$" "$out/other_packages.patch" ||
  fail "other_packages.patch: no '$ms_package $ms_package_name' line for gpl_package_list.txt"

# ---- 1. test_merge_of_branch's checks --------------------------------------------------------
echo "+ test_merge_of_branch's checks on $pkg"
cd "$out"
p=$ms_package
# permissions (detect_wrong_permissions): no executable file but scripts
bad=$(find "$p" -type f -perm /111 ! -iname '*.py' ! -iname '*.sh' ! -iname '*.run' ! -iname '*.csh' ! -iname '*.pl')
[ -z "$bad" ] || fail "permissions: executable files: $bad"
# licenses (detect_packages_licenses: licensecheck of include/, written to license.txt): every
# header is GPL-3.0-or-later OR LicenseRef-Commercial, licensecheck's "GPL (v3 or later)"
lic=$(cat "$p/package_info/$p/license.txt")
[ "$lic" = "GPL (v3 or later)" ] || fail "licenses: package_info/$p/license.txt is '$lic', not 'GPL (v3 or later)'"
bad=$(find "$p/include" -name '*.h' -exec grep -L '^// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial$' {} +)
[ -z "$bad" ] || fail "licenses: headers without 'SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial': $bad"
# all CMakeLists.txt are present
for d in "$p"/examples/*/ "$p"/test/*/; do
  [ -f "$d/CMakeLists.txt" ] || fail "CMakeLists: $d/CMakeLists.txt does not exist"
done
# all .cpp files in examples/test are compiled
for cml in "$p"/examples/*/CMakeLists.txt "$p"/test/*/CMakeLists.txt; do
  grep -q "GLOB cppfiles" "$cml" && continue
  for f in "$(dirname "$cml")"/*.cpp; do
    grep -q "$(basename "$f" .cpp)" "$cml" || fail "CMakeLists: $f is not tested"
  done
done
# project names
for cml in "$p"/test/*/CMakeLists.txt; do grep -Eq "${p}_Tests\s*\)" "$cml" || fail "project name: $cml"; done
for cml in "$p"/examples/*/CMakeLists.txt; do grep -Eq "${p}_Examples\s*\)" "$cml" || fail "project name: $cml"; done
# cmake_minimum_required is the first instruction
for cml in "$p"/test/*/CMakeLists.txt "$p"/examples/*/CMakeLists.txt; do
  first=$(grep -Ev '^\s*#' "$cml" | grep -v '^\s*$' | head -n 1)
  case "$first" in cmake_minimum_required*) ;; *) fail "cmake_minimum_required is not first in $cml" ;; esac
done
# SPDX, $Id$, $URL$ in every header
for tag in 'SPDX-License-Identifier' '\$Id\$' '\$URL\$'; do
  bad=$(find "$p/include" -type f \( -name '*.h' -o -name '*.hpp' \) -exec grep -L "$tag" {} +)
  [ -z "$bad" ] || fail "headers without $tag: $bad"
done
# the license include in every GPL header (with a CGAL_..._H guard)
bad=$(find "$p/include" -type f -name '*.h' -exec grep -E -l '^#\s*define\s+CGAL_.*_H\s*$' {} + |
      xargs -r grep -E -l 'SPDX-License-Identifier.*[ (]GPL' | xargs -r grep -L '#include <CGAL/license')
[ -z "$bad" ] || fail "headers without the license include: $bad"
# ... and, as CGAL's README of the license headers asks, it is the package's, first
for h in $(find "$p/include" -name '*.h'); do
  first=$(grep -m1 -E '^#\s*include' "$h")
  [ "$first" = "#include <CGAL/license/$p.h>" ] || fail "first include of $h is not <CGAL/license/$p.h>: $first"
done
# UTF-8 (file -N, as the script), no byte order mark
bad=$(find "$p" -type f -print0 | xargs -0 file -N | grep "text" | grep -E -v "UTF-8|ASCII|CSV|XML|EPS|FIG|assembler source|Perl script|from flex" || true)
[ -z "$bad" ] || fail "not UTF-8: $bad"
bad=$(find "$p" -type f -print0 | xargs -0 grep -l $'^\xEF\xBB\xBF' 2>/dev/null || true)
[ -z "$bad" ] || fail "byte order mark: $bad"
# no tabs, trailing white space or CRLF in .txt, .h, .cpp, .hpp files
text_files=$(find "$p" -type f | grep -E '\.txt|\.h$|\.cpp|\.hpp' || true)
bad=$(echo "$text_files" | xargs -r grep -P -l '\t' || true)
[ -z "$bad" ] || fail "tabs: $bad"
bad=$(echo "$text_files" | xargs -r grep -P -l '\s+$' || true)
[ -z "$bad" ] || fail "trailing white space (or CRLF): $bad"
# the headers of the manual exist (check_headers.sh: doc/<Pkg>/CGAL/**/*.h)
if [ -d "$p/doc/$p/CGAL" ]; then
  for h in $(cd "$p/doc/$p/CGAL" && find . -name '*.h'); do
    [ -f "$p/include/CGAL/$h" ] || [ -f "$cgal/include/CGAL/$h" ] || fail "documented header does not exist: $h"
  done
fi
# the documented named parameters exist: CGAL::parameters::x(a).x(a) for each, compiled against
# STL_Extension's Named_function_parameters.h with the patched parameters_interface.h
nps=$(grep -rhoE 'cgalParamNBegin\{[^}]+\}' "$p/include" | sed 's/cgalParamNBegin{\(.*\)}/\1/' | sort -u)
{
  echo '#include <CGAL/Named_function_parameters.h>'
  echo 'struct A{};'
  echo 'int main(){'
  echo 'A a;'
  for np in $nps; do echo "  CGAL::parameters::${np}(a).${np}(a);"; done
  echo '}'
} > "$work/np.cpp"
if g++ -std=c++17 -DCGAL_NO_STATIC_ASSERTION_TESTS -isystem "$cgal/include" -fsyntax-only "$work/np.cpp" 2> "$work/np.log"; then
  echo "documented named parameters: $(echo "$nps" | wc -w) exist"
else
  head -20 "$work/np.log" >&2
  fail "at least one documented named parameter does not exist"
fi
cd "$repo"
echo "test_merge_of_branch's checks: $([ ${#failures[@]} -eq 0 ] && echo passed || echo "${#failures[@]} failed")"

# ---- 2. every header on its own, 3. the dependencies ------------------------------------------
deps=$work/deps
if ! MESH_SALIENCY_HEADER_DEPS=$deps .ci/header_check.sh "$cgal/include" "$pkg/include"; then
  fail "header check"
fi
generated=$out/dependencies.generated
python3 - "$deps" "$cgal/include" "$pkg/include" "$generated" <<'EOF'
import os, re, sys
deps, cgal_include, pkg_include, out = sys.argv[1:]
cgal_include = os.path.realpath(cgal_include) + '/'
pkg_include = os.path.realpath(pkg_include) + '/'
files = set()
for name in os.listdir(deps):
    text = open(os.path.join(deps, name)).read().replace('\\\n', ' ')
    files.update(text.split(':', 1)[1].split())
packages, unmapped = set(), []
url = re.compile(r'\$URL: https://github\.com/CGAL/cgal/blob/[^/]+/([^/]+)/')
for f in files:
    f = os.path.realpath(f)
    if f.startswith(pkg_include) or not f.startswith(cgal_include):
        continue  # the package itself; the compiler's, Boost's and the system's headers
    with open(f, encoding='utf-8', errors='replace') as h:
        m = url.search(h.read(4000))
    if m:
        packages.add(m.group(1))
    elif f.startswith(cgal_include + 'CGAL/license/'):
        packages.add('Installation')  # the package's license header, a file of Installation
    else:
        # a file without the line (CGAL/CORE/poly/Poly.tcc): the package of the headers beside it
        d = os.path.dirname(f)
        found = set()
        for sibling in os.listdir(d):
            if sibling.endswith('.h'):
                with open(os.path.join(d, sibling), encoding='utf-8', errors='replace') as h:
                    m = url.search(h.read(4000))
                if m:
                    found.add(m.group(1))
        if len(found) == 1:
            packages.update(found)
        else:
            unmapped.append(f)
if unmapped:
    sys.exit('no $URL$ line to tell the package of: ' + ' '.join(sorted(unmapped)))
open(out, 'w').write(''.join(p + '\n' for p in sorted(packages)))
EOF
committed=package_info/$ms_package/dependencies
new=$(grep -Fxv -f "$committed" "$generated" || true)
gone=$(grep -Fxv -f "$generated" "$committed" || true)
if [ -n "$new$gone" ]; then
  [ -z "$new" ] || echo "dependencies: $(echo $new) are new and not committed" >&2
  [ -z "$gone" ] || echo "dependencies: $(echo $gone) have disappeared" >&2
  echo "  (the generated list: $generated; copy it to $committed)" >&2
  fail "dependency check"
else
  echo "dependency check: $committed is up to date ($(wc -l < "$generated") packages)"
fi

# ---- 4. the examples and tests in CGAL's tree, 5. the manual -----------------------------------
if [ "$build" = 1 ]; then
  if [ "$(cat "$tree/upstream_tree.ok" 2>/dev/null)" = "$(ms_package_digest "$pkg")" ]; then
    echo "examples and tests: built and passed in $tree (.ci/upstream_tree.sh) for this package folder"
  else
    fail "examples and tests: $tree has no successful build of this package folder"
  fi
else
  echo "examples and tests: not built (--no-build)"
fi
echo "manual with CGAL's doc system: not checked (Documentation/doc, its BaseDoxyfile, scripts and resources, are not in the $release release tarball; the standalone doc target builds the manual)"

echo "upstream branch: $out ($(( $(date +%s) - start )) s)"
if [ ${#failures[@]} -gt 0 ]; then
  printf 'FAILED: %s\n' "${failures[@]}" >&2
  exit 1
fi
echo "upstream branch: all checks passed"
