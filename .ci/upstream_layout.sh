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
# Sourced by .ci/upstream_tree.sh and .ci/upstream_branch.sh: what a pull request to CGAL/cgal
# contains, in one place.
# - ms_layout_package REPO PKG: the package folder PKG (.../Mesh_saliency) in CGAL's repository
#   layout: include/CGAL (without license/, which is Installation's), examples/Mesh_saliency,
#   test/Mesh_saliency, benchmark/Mesh_saliency with CGAL's standalone CMakeLists.txt
#   (.ci/upstream/*.CMakeLists.txt), doc/Mesh_saliency with a Doxyfile.in for CGAL's doc system
#   (.ci/upstream/Doxyfile.in), package_info/Mesh_saliency; parameters.h switched to the named
#   parameters registered in parameters_interface.h.
# - ms_edit_<file> FILE: the change the package makes to a file of another package, made in
#   place on a copy of that file (the CGAL/cgal file at $ms_cgal_commit, or the release's copy).
#   The paths in CGAL/cgal are in ms_other_files.
#
# The commit of CGAL/cgal the patch for the other packages is written against (master during
# the development of 6.2; its Installation/CHANGES.md has the 6.2 section on top).
ms_cgal_commit=0024a6fe1096b2285c59bef138dc409334a9f989
ms_package=Mesh_saliency
ms_package_name="Mesh Saliency"
ms_other_files=(
  STL_Extension/include/CGAL/STL_Extension/internal/parameters_interface.h
  Installation/include/CGAL/license/gpl_package_list.txt
  Documentation/doc/Documentation/packages.txt
  Documentation/doc/biblio/cgal_manual.bib
  Installation/CHANGES.md
)
# The package's license header, a new file of Installation (generated from gpl_package_list.txt
# by Installation/include/CGAL/license/generate_files.cmake; shipped by the repository too).
ms_license_header=Installation/include/CGAL/license/Mesh_saliency.h

# The named parameters of the package: the CGAL_MESH_SALIENCY_NAMED_PARAMETER(...) lines.
ms_named_parameters() {
  sed -n 's/^CGAL_MESH_SALIENCY_NAMED_PARAMETER(\([a-z_]*\))$/\1/p' "$1/include/CGAL/Mesh_saliency/parameters.h"
}

ms_layout_package() {
  local repo=$1 pkg=$2
  rm -rf "$pkg"
  mkdir -p "$pkg"/{include,examples/$ms_package,test/$ms_package,benchmark/$ms_package,doc/$ms_package,package_info}
  cp -r "$repo/include/CGAL" "$pkg/include/"
  rm -rf "$pkg/include/CGAL/license"
  # examples: the programs, CGAL's CMakeLists.txt, the arguments of the one that takes some
  cp "$repo"/examples/$ms_package/*.cpp "$pkg/examples/$ms_package/"
  cp "$repo/.ci/upstream/examples.CMakeLists.txt" "$pkg/examples/$ms_package/CMakeLists.txt"
  echo 4 > "$pkg/examples/$ms_package/segmentation_hierarchy_example.cmd"
  cp "$repo"/test/$ms_package/*.cpp "$repo"/test/$ms_package/*.h "$pkg/test/$ms_package/"
  cp "$repo/.ci/upstream/test.CMakeLists.txt" "$pkg/test/$ms_package/CMakeLists.txt"
  cp "$repo"/benchmark/$ms_package/*.cpp "$repo"/benchmark/$ms_package/*.h "$pkg/benchmark/$ms_package/"
  cp "$repo/.ci/upstream/benchmark.CMakeLists.txt" "$pkg/benchmark/$ms_package/CMakeLists.txt"
  # the manual, without the standalone build (CMakeLists.txt, its Doxyfile.in and style sheet,
  # the figure tools, cgal_manual_links.txt: the standalone targets of \ref PkgBGL and the
  # like) and without references.bib, whose entries go to cgal_manual.bib
  local doc=$repo/doc/$ms_package
  cp "$doc"/*.txt "$pkg/doc/$ms_package/"
  rm -f "$pkg/doc/$ms_package/CMakeLists.txt" "$pkg/doc/$ms_package/cgal_manual_links.txt"
  cp "$doc/dependencies" "$pkg/doc/$ms_package/"
  cp -r "$doc/fig" "$pkg/doc/$ms_package/"
  cp "$repo/.ci/upstream/Doxyfile.in" "$pkg/doc/$ms_package/Doxyfile.in"
  cp -r "$repo/package_info/$ms_package" "$pkg/package_info/"
  # the named parameters registered in CGAL/STL_Extension/internal/parameters_interface.h
  local header=$pkg/include/CGAL/Mesh_saliency/parameters.h
  sed -i 's/^#define CGAL_MESH_SALIENCY_REGISTERED_NAMED_PARAMETERS 0$/#define CGAL_MESH_SALIENCY_REGISTERED_NAMED_PARAMETERS 1/' "$header"
  if ! grep -q '^#define CGAL_MESH_SALIENCY_REGISTERED_NAMED_PARAMETERS 1$' "$header"; then
    echo "error: could not switch $header to the registered named parameters" >&2
    return 1
  fi
}

# A digest of a laid-out package folder: the same for two layouts of the same sources.
ms_package_digest() {
  (cd "$1" && find . -type f -print0 | LC_ALL=C sort -z | xargs -0 sha256sum | sha256sum | cut -d' ' -f1)
}

# One CGAL_add_named_parameter() line per parameter, as CGAL's packages list theirs, at the end.
ms_edit_parameters_interface() {
  local file=$1 repo=$2 names
  names=$(ms_named_parameters "$repo")
  if [ -z "$names" ]; then
    echo "error: no CGAL_MESH_SALIENCY_NAMED_PARAMETER(...) lines in $repo/include/CGAL/Mesh_saliency/parameters.h" >&2
    return 1
  fi
  {
    echo
    echo "// List of named parameters used in the package 'Mesh_saliency'"
    for name in $names; do echo "CGAL_add_named_parameter(${name}_t, ${name}, ${name})"; done
  } >> "$file"
}

# "Mesh_saliency Mesh Saliency", before the first package that sorts after it (case ignored,
# as the list is sorted).
ms_edit_gpl_package_list() {
  awk -v entry="$ms_package $ms_package_name" -v key="$(echo "$ms_package" | tr 'A-Z' 'a-z')" '
    !done && tolower($1) > key { print entry; done = 1 }
    { print }
    END { if(!done) print entry }' "$1" > "$1.new" && mv "$1.new" "$1"
}

# \package_listing{Mesh_saliency} in "Geometry Processing", after Surface_mesh_segmentation.
ms_edit_packages_txt() {
  grep -q '^\\package_listing{Surface_mesh_segmentation}$' "$1" || {
    echo "error: no \\package_listing{Surface_mesh_segmentation} in $1" >&2; return 1; }
  sed -i "s/^\\\\package_listing{Surface_mesh_segmentation}\$/&\n\\\\package_listing{$ms_package}/" "$1"
}

# The entries of doc/Mesh_saliency/references.bib that the file does not have (by key), at
# the end; the citation of CGAL's own Surface_mesh_segmentation manual is not one (CGAL cites
# its packages with \ref).
ms_edit_manual_bib() {
  local file=$1 repo=$2
  python3 - "$file" "$repo/doc/$ms_package/references.bib" <<'EOF'
import re, sys
target, source = sys.argv[1], sys.argv[2]
have = set(k.lower() for k in re.findall(r'^\s*@\w+\s*\{\s*([^,\s]+)\s*,', open(target, encoding='utf-8').read(), re.M))
text = open(source, encoding='utf-8').read()
entries = re.findall(r'^(@\w+\s*\{\s*([^,\s]+)\s*,.*?^\})', text, re.M | re.S)
added = [body for body, key in entries
         if key.lower() not in have and not key.startswith('cgal:y-smsimpl')]
if added:
    with open(target, 'a', encoding='utf-8') as out:
        out.write('\n% Mesh_saliency\n\n' + '\n\n'.join(added) + '\n')
EOF
}

# A "(new package)" entry on top of the first release section, the next release.
ms_edit_changes() {
  local file=$1 version
  version=$(sed -n 's/^## \[Release \([^]]*\)\].*/\1/p' "$file" | head -1)
  if [ -z "$version" ]; then echo "error: no '## [Release x.y]' section in $file" >&2; return 1; fi
  local entry
  entry=$(cat <<EOF
### [$ms_package_name](https://doc.cgal.org/$version/Manual/packages.html#PkgMeshSaliency) (new package)

-   This package computes the saliency of the vertices of a triangle mesh, and of any set of its
    faces, from the three factors of part salience of Hoffman and Singh: the degree of protrusion,
    the strength of the part's boundary and the part's relative size. It segments a mesh into
    parts by saliency-optimised region growing from salient feature points, with a minimum-cut
    smoothing of the boundaries, and provides the four metrics of the Princeton Segmentation
    Benchmark to compare a segmentation with a human one.
EOF
)
  ENTRY=$entry awk '
    /^## \[Release / { section++ }
    section == 1 && !done && /^### / { print ENVIRON["ENTRY"]; print ""; done = 1 }
    { print }' "$file" > "$file.new" && mv "$file.new" "$file"
}

# The license header CGAL generates for a GPL package (Installation/include/CGAL/license/gpl.h.in
# through generate_files.cmake), made from the release's header of another GPL package with the
# same template: a check that the repository's copy has that form.
ms_generate_license_header() {
  local release_include=$1
  sed -e 's/SURFACE_MESH_SEGMENTATION/MESH_SALIENCY/g' \
      -e "s/Triangulated Surface Mesh Segmentation/$ms_package_name/g" \
      -e 's|^// \$URL:.*\$$|// $URL$|' -e 's|^// \$Id:.*\$$|// $Id$|' \
      "$release_include/CGAL/license/Surface_mesh_segmentation.h"
}
