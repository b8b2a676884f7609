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
# Writes the fuzzer's seed corpus, generated here (nothing downloaded), into DIR:
#   test/fuzz/make_seeds.sh DIR
# Each OFF seed is written with several last bytes, which pick the fuzzer's options
# (see fuzz_pipeline.cpp): 'A' Surface_mesh, 2 rings; 'E' Polyhedron_3, 2 rings;
# 'M' Polyhedron_3, 2 rings, 5 segments wanted; 'Z' Surface_mesh, 3 rings, 6 segments, soup
# repair; 'q' Surface_mesh, 2 rings, repair and triangulation; byte 0xC1 a Surface_mesh with
# removed faces. The OFF variants (COFF, NOFF, STCOFF, 4OFF, nOFF, binary) are seeds too.
set -euo pipefail
dir=${1:?usage: make_seeds.sh DIR}
mkdir -p "$dir"

seed() # name, OFF text on stdin
{
  local text
  text=$(cat)
  for knob in A E M Z q $'\xc1'; do
    printf '%s\n%s' "$text" "$knob" > "$dir/$1_$(printf '%s' "$knob" | od -An -tx1 | tr -d ' \n').off"
  done
}

seed empty <<'END'
OFF
0 0 0
END
seed triangle <<'END'
OFF
3 1 0
0 0 0
1 0 0
0 1 0
3 0 1 2
END
seed tetrahedron <<'END'
OFF
4 4 0
0 0 0
1 0 0
0 1 0
0 0 1
3 0 2 1
3 0 1 3
3 0 3 2
3 1 2 3
END
seed octahedron <<'END'
OFF
6 8 0
1 0 0
-1 0 0
0 1 0
0 -1 0
0 0 1
0 0 -1
3 0 2 4
3 2 1 4
3 1 3 4
3 3 0 4
3 2 0 5
3 1 2 5
3 3 1 5
3 0 3 5
END
seed quads <<'END'
OFF
8 6 0
0 0 0
1 0 0
1 1 0
0 1 0
0 0 1
1 0 1
1 1 1
0 1 1
4 0 3 2 1
4 4 5 6 7
4 0 1 5 4
4 1 2 6 5
4 2 3 7 6
4 3 0 4 7
END
seed bowtie <<'END'
OFF
5 2 0
0 0 0
1 0 0
1 1 0
-1 0 0
-1 -1 0
3 0 1 2
3 0 3 4
END
seed nonmanifold_edge <<'END'
OFF
5 3 0
0 0 0
1 0 0
0 1 0
0 -1 0
0 0 1
3 0 1 2
3 1 0 3
3 0 1 4
END
seed collinear <<'END'
OFF
4 2 0
0 0 0
1 0 0
2 0 0
3 0 0
3 0 1 2
3 0 2 3
END
seed nan <<'END'
OFF
4 4 0
0 0 0
1 nan 0
0 1 0
0 0 inf
3 0 2 1
3 0 1 3
3 0 3 2
3 1 2 3
END
seed huge <<'END'
OFF
4 4 0
0 0 0
1e200 0 0
0 1e200 0
0 0 1e200
3 0 2 1
3 0 1 3
3 0 3 2
3 1 2 3
END
seed tiny <<'END'
OFF
4 4 0
0 0 0
1e-200 0 0
0 1e-200 0
0 0 1e-200
3 0 2 1
3 0 1 3
3 0 3 2
3 1 2 3
END

# A disc of 3 rings of 8 sectors, with a bump: open, one border.
awk 'BEGIN {
  R = 3; S = 8; pi = atan2(0, -1);
  printf "OFF\n%d %d 0\n0 0 1\n", 1 + R * S, S + 2 * (R - 1) * S;
  for(r = 1; r <= R; ++r) for(t = 0; t < S; ++t)
    printf "%.6g %.6g %.6g\n", r * cos(2 * pi * t / S), r * sin(2 * pi * t / S), 1 / (1 + r * r);
  for(t = 0; t < S; ++t) printf "3 0 %d %d\n", 1 + t, 1 + (t + 1) % S;
  for(r = 1; r < R; ++r) for(t = 0; t < S; ++t) {
    a = 1 + (r - 1) * S + t; b = 1 + (r - 1) * S + (t + 1) % S; c = a + S; d = b + S;
    printf "3 %d %d %d\n3 %d %d %d\n", a, c, d, a, d, b;
  }
}' | seed disc

# A closed cylinder with a finger on top: caps are fans around their centres.
awk 'BEGIN {
  S = 8; H = 4; pi = atan2(0, -1);
  nv = 2 + (H + 1) * S; nf = 2 * S + 2 * H * S;
  printf "OFF\n%d %d 0\n0 0 0\n0 0 %d\n", nv, nf, H + 3;
  for(h = 0; h <= H; ++h) for(t = 0; t < S; ++t) {
    r = (h == H) ? 0.4 : 1;
    printf "%.6g %.6g %d\n", r * cos(2 * pi * t / S), r * sin(2 * pi * t / S), h;
  }
  for(t = 0; t < S; ++t) printf "3 0 %d %d\n", 2 + (t + 1) % S, 2 + t;
  for(t = 0; t < S; ++t) printf "3 1 %d %d\n", 2 + H * S + t, 2 + H * S + (t + 1) % S;
  for(h = 0; h < H; ++h) for(t = 0; t < S; ++t) {
    a = 2 + h * S + t; b = 2 + h * S + (t + 1) % S; c = a + S; d = b + S;
    printf "3 %d %d %d\n3 %d %d %d\n", a, b, d, a, d, c;
  }
}' | seed finger

# Two tetrahedra apart: two components.
awk 'BEGIN {
  printf "OFF\n8 8 0\n";
  for(k = 0; k < 2; ++k) printf "%d 0 0\n%d 0 0\n%d 1 0\n%d 0 1\n", 3 * k, 3 * k + 1, 3 * k, 3 * k;
  for(k = 0; k < 2; ++k) { o = 4 * k; printf "3 %d %d %d\n3 %d %d %d\n3 %d %d %d\n3 %d %d %d\n", o, o+2, o+1, o, o+1, o+3, o, o+3, o+2, o+1, o+2, o+3; }
}' | seed two_components

# The OFF variants, ASCII: colours (RGB integers, RGBA fractions, colour-map indices, on
# vertices and faces), normals, texture coordinates with colours, homogeneous coordinates,
# a dimension, comments.
tetrahedron_faces='3 0 2 1
3 0 1 3
3 0 3 2
3 1 2 3'
seed coff <<END
COFF
4 4 0
0 0 0 255 0 0
1 0 0 0 255 0
0 1 0 0 0 255
0 0 1 9 9 9
$tetrahedron_faces
END
seed coff_rgba_faces <<'END'
COFF
4 4 0
0 0 0 1 0 0 1
1 0 0 0 0.5 0 1
0 1 0 0 0 1 1
0 0 1 .1 .2 .3 1
3 0 2 1 7
3 0 1 3 8
3 0 3 2 9
3 1 2 3 148
END
seed noff <<END
NOFF
4 4 0
0 0 0 0 0 -1
1 0 0 0 0 -1
0 1 0 0 0 -1
0 0 1 1 1 1
$tetrahedron_faces
END
seed stcoff <<END
STCOFF
4 4 0
0 0 0 255 0 0 0 0
1 0 0 0 255 0 1 0
0 1 0 0 0 255 0 1
0 0 1 9 9 9 1 1
$tetrahedron_faces
END
seed stcnoff <<END
STCNOFF
4 4 0
0 0 0 0 0 -1 1 0 0 0 0
1 0 0 0 0 -1 0 1 0 1 0
0 1 0 0 0 -1 0 0 1 0 1
0 0 1 1 1 1 1 1 1 1 1
$tetrahedron_faces
END
seed stoff <<END
STOFF
4 4 0
0 0 0 0 0
1 0 0 1 0
0 1 0 0 1
0 0 1 1 1
$tetrahedron_faces
END
seed 4off <<END
4OFF
4 4 0
0 0 0 2
2 0 0 2
0 2 0 2
0 0 2 2
$tetrahedron_faces
END
seed noff_dimension <<END
# a comment
nOFF # after the keyword
3 4 4 6
0 0 0 # a point
1 0 0

0 1 0
0 0 1
$tetrahedron_faces
END

# Binary OFF as CGAL 5.5's reader takes it: big-endian int32 counts, float32 coordinates,
# per face its size and indices. Written with printf: NUL bytes do not survive $(cat).
bseed() # name, header keyword, printf format of the counts and data
{
  for knob in A E Z q; do
    { printf '%s BINARY\n' "$2"; printf "$3"; printf '%s' "$knob"; } > "$dir/$1_$(printf '%s' "$knob" | od -An -tx1 | tr -d ' \n').off"
  done
}
zero='\0\0\0\0'; one='\77\200\0\0'; two='\100\0\0\0'; three='\0\0\0\3'; four='\0\0\0\4'
faces="$three$zero\0\0\0\2\0\0\0\1$three$zero\0\0\0\1$three$three$zero$three\0\0\0\2$three\0\0\0\1\0\0\0\2$three"
bseed binary OFF "$four$four$zero$zero$zero$zero$one$zero$zero$zero$one$zero$zero$zero$one$faces"
bseed binary_noff NOFF "$four$four$zero$zero$zero$zero$zero$zero$one$one$zero$zero$zero$zero$one$zero$one$zero$zero$zero$one$zero$zero$one$one$one$one$faces"
bseed binary_4off 4OFF "$four$four$zero$zero$zero$zero$two$two$zero$zero$two$zero$two$zero$two$zero$zero$two$two$faces"
bseed binary_ndim nOFF "$three$four$four$zero$zero$zero$zero$one$zero$zero$zero$one$zero$zero$zero$one$faces"

# PLY, OBJ and STL (the fuzzer picks the reader from the first bytes: "ply", "v " or "#obj",
# "solid" or "STLB"), valid and as issue 25's hostile files, which are regression tests in
# test_read_mesh too. Binary ones written with printf (little-endian floats: 1.0 is \0\0\200\77).
fseed() # name, printf format of the whole file
{
  for knob in A E Z q; do
    { printf "$2"; printf '%s' "$knob"; } > "$dir/$1_$(printf '%s' "$knob" | od -An -tx1 | tr -d ' \n')"
  done
}
ply_ascii='ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n'
tet_points='0 0 0\n1 0 0\n0 1 0\n0 0 1\n'
tet_lists='3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n'
fseed ply_tetrahedron "$ply_ascii$tet_points$tet_lists"
fseed ply_index_out_of_range "${ply_ascii}${tet_points}3 0 2 1\n3 0 1 1000000\n3 1 2 3\n3 0 3 2\n"
fseed ply_negative_index "${ply_ascii}${tet_points}3 0 2 1\n3 0 1 -1\n3 1 2 3\n3 0 3 2\n"
fseed ply_propertyless 'ply\nformat ascii 1.0\nelement junk 9223372036854775807\nend_header\n'
fseed ply_announced 'ply\nformat ascii 1.0\nelement vertex 1000000000\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n'
lz='\0\0\0\0'; l1='\0\0\200\77'; li0='\0\0\0\0'; li1='\1\0\0\0'; li2='\2\0\0\0'; li3='\3\0\0\0'
ply_binary='ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n'
bin_points="$lz$lz$lz$l1$lz$lz$lz$l1$lz$lz$lz$l1"
bin_faces="\3$li0$li2$li1\3$li0$li1$li3\3$li1$li2$li3\3$li0$li3$li2"
fseed ply_binary "$ply_binary$bin_points$bin_faces"
fseed ply_binary_nan "$ply_binary$lz$lz$lz$l1\0\0\300\177$lz$lz$l1$lz$lz$lz$l1$bin_faces"
fseed ply_binary_list_count "${ply_binary/uchar/uint}$bin_points\0\341\365\5"
obj_points='v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n'
fseed obj_tetrahedron "${obj_points}f 1 3 2\nf 1 2 4\nf -3/1/1 -2//1 -1\nf 1 4 3\n"
fseed obj_index_zero "${obj_points}f 0 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n"
fseed obj_index_past "${obj_points}f 1 3 2\nf 1 2 5\nf 2 3 4\nf 1 4 3\n"
fseed obj_relative_first 'v 0 0 0\nf -3 -2 -1\nv 1 0 0\nv 0 1 0\n'
fseed obj_quads '#obj\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\nf 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n'
stl_facet() { printf 'facet normal 0 0 1\nouter loop\nvertex %s\nvertex %s\nvertex %s\nendloop\nendfacet\n' "$1" "$2" "$3"; }
fseed stl_ascii "solid t\n$(stl_facet '0 0 0' '0 1 0' '1 0 0')\n$(stl_facet '0 0 0' '1 0 0' '0 0 1')\n$(stl_facet '1 0 0' '0 1 0' '0 0 1')\n$(stl_facet '0 0 0' '0 0 1' '0 1 0')\nendsolid t\n"
stl_header="STLB$(printf '%076d' 0)"
tri() { printf '%s' "$lz$lz$l1$1$2$3\0\0"; }
p0="$lz$lz$lz"; p1="$l1$lz$lz"; p2="$lz$l1$lz"; p3="$lz$lz$l1"
fseed stl_binary "$stl_header\4\0\0\0$(tri "$p0" "$p2" "$p1")$(tri "$p0" "$p1" "$p3")$(tri "$p1" "$p2" "$p3")$(tri "$p0" "$p3" "$p2")"
fseed stl_binary_nan "$stl_header\4\0\0\0$(tri "$p0" "$p2" "$p1")$(tri "$p0" "$p1" "$lz\0\0\300\177$l1")$(tri "$p1" "$p2" "$p3")$(tri "$p0" "$p3" "$p2")"
fseed stl_short 'STLB'

# A .seg-like input: the pipeline also reads the bytes as a .seg file.
printf '0\n1\n1\n0\n' > "$dir/seg_like.off"
echo "$(ls "$dir" | wc -l) seeds in $dir"
