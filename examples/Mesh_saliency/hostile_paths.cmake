# Copyright (c) 2026 The Mesh_saliency authors.
#
# This file is part of CGAL (www.cgal.org).
#
# $URL$
# $Id$
# SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
#
# Author(s)     : The Mesh_saliency authors
#
# The shipped programs on hostile inputs and output paths (issue 25): each refusal is a
# message and a non-zero exit, and no input file or non-regular file is changed.
#   cmake -DSEGMENTATION=... -DSALIENCY=... -DHIERARCHY=... [-DPSB=...] -DWORK=dir -P hostile_paths.cmake
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}/folder.off")
set(tetrahedron "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n")
file(WRITE "${WORK}/in.off" "${tetrahedron}")
file(WRITE "${WORK}/oor.ply" "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 1000000\n")
file(WRITE "${WORK}/rel.obj" "v 0 0 0\nf -3 -2 -1\nv 1 0 0\nv 0 1 0\n")
file(WRITE "${WORK}/spin.ply" "ply\nformat ascii 1.0\nelement junk 9223372036854775807\nend_header\n")
file(CREATE_LINK "/dev/null" "${WORK}/null.seg" SYMBOLIC)

# expect(<message regex> <command...>): a non-zero exit whose output matches.
function(expect pattern)
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE status
                  OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
  if(status EQUAL 0 OR NOT "${out}${err}" MATCHES "${pattern}")
    message(FATAL_ERROR "expected a failure matching '${pattern}' from ${ARGN}\nstatus ${status}\n${out}${err}")
  endif()
  message(STATUS "refused as expected: ${ARGN}\n   ${err}")
endfunction()

expect("in.off: is the input file" "${SEGMENTATION}" in.off a.ply in.off s.ply)
expect("in.off: is the input file" "${SALIENCY}" in.off ./in.off)
expect("a.ply: is also the output" "${SEGMENTATION}" in.off a.ply a.seg ./a.ply)
expect("no folder" "${SEGMENTATION}" in.off b.ply nodir/b.seg bs.ply)
expect("null.seg: not a regular file" "${SEGMENTATION}" in.off c.ply null.seg cs.ply)
expect("oor.ply: face 0 refers to vertex 1000000, but there are 3 vertices" "${SEGMENTATION}" oor.ply)
expect("rel.obj: line 2: the relative index -3" "${SALIENCY}" rel.obj)
expect("spin.ply: no vertex element" "${SALIENCY}" spin.ply)
expect("folder.off: not a regular file" "${SALIENCY}" folder.off)
expect("'abc' is not a number of segments" "${HIERARCHY}" abc)
if(PSB)
  expect("in.off: is the input file" "${PSB}" segment in.off in.off)
  expect("null.seg: not a regular file" "${PSB}" segment in.off null.seg --method none)
endif()

# Extreme scales: a result, no NaN in what the programs print.
file(WRITE "${WORK}/huge.off" "OFF\n4 4 0\n0 0 0\n1e300 0 0\n0 1e300 0\n0 0 1e300\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n")
file(WRITE "${WORK}/tiny.off" "OFF\n4 4 0\n0 0 0\n1e-300 0 0\n0 1e-300 0\n0 0 1e-300\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n")
foreach(mesh huge.off tiny.off)
  foreach(program "${SEGMENTATION}" "${SALIENCY}")
    execute_process(COMMAND "${program}" ${mesh} x.ply WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE status
                    OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
    if(NOT status EQUAL 0 OR "${out}${err}" MATCHES "nan|inf")
      message(FATAL_ERROR "${program} ${mesh}: status ${status}\n${out}${err}")
    endif()
  endforeach()
endforeach()

file(READ "${WORK}/in.off" after)
if(NOT after STREQUAL tetrahedron)
  message(FATAL_ERROR "in.off was changed")
endif()
if(NOT IS_SYMLINK "${WORK}/null.seg" OR NOT EXISTS /dev/null)
  message(FATAL_ERROR "null.seg or /dev/null was replaced")
endif()
execute_process(COMMAND test -c /dev/null RESULT_VARIABLE char_device)
if(NOT char_device EQUAL 0)
  message(FATAL_ERROR "/dev/null is no longer a character device")
endif()
file(REMOVE_RECURSE "${WORK}")
message(STATUS "hostile paths: every refusal as expected, no input changed")
