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
# What every build of the package's programs needs: the dependencies, the header-only target
# CGAL::Mesh_saliency, the warning flags and mesh_saliency_program(). Included by the top-level
# CMakeLists.txt, and by examples/Mesh_saliency/ and test/Mesh_saliency/ when they are
# configured on their own, as in CGAL's tree (Mesh_saliency/cmake/ there: .ci/upstream_tree.sh).
include_guard(GLOBAL)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
option(MESH_SALIENCY_WERROR   "Treat warnings in this project's code as errors" OFF)
option(MESH_SALIENCY_SANITIZE "Build with AddressSanitizer and UBSan" OFF)

# The dependencies: CGAL (its BGL, Surface_mesh, Polyhedron_3 and Polygon_mesh_processing
# headers), Boost.Graph (the graph cut, BFS) and, optionally, TBB for the parallel code paths.
find_package(CGAL 5.5 REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS graph)
find_package(TBB QUIET)
include(CGAL_TBB_support)
if(TARGET CGAL::TBB_support)
  message(STATUS "Mesh_saliency: TBB found, CGAL::Parallel_if_available_tag runs in parallel")
else()
  message(STATUS "Mesh_saliency: TBB not found, everything runs sequentially (Debian: libtbb-dev)")
endif()

# The package itself: header-only. TBB is linked here for the build tree only; the installed
# Mesh_saliencyConfig.cmake links it when the using project has it.
add_library(Mesh_saliency INTERFACE)
add_library(CGAL::Mesh_saliency ALIAS Mesh_saliency)
get_filename_component(_mesh_saliency_include "${CMAKE_CURRENT_LIST_DIR}/../include" ABSOLUTE)
target_include_directories(Mesh_saliency INTERFACE
  $<BUILD_INTERFACE:${_mesh_saliency_include}>
  $<INSTALL_INTERFACE:include>)
target_compile_features(Mesh_saliency INTERFACE cxx_std_17)
target_link_libraries(Mesh_saliency INTERFACE CGAL::CGAL Boost::graph)
if(TARGET CGAL::TBB_support)
  target_link_libraries(Mesh_saliency INTERFACE $<BUILD_INTERFACE:CGAL::TBB_support>)
endif()

# Warnings for the project's own code only: CGAL and Boost come from /usr/include (or are
# marked SYSTEM by CGAL's targets), which the compiler treats as system headers. Each compiler
# gets its own flags: GCC's and Clang's (MESH_SALIENCY_GNU_LIKE, also Apple's Clang and
# clang-cl's GNU driver), MSVC's /W4 (and clang-cl's, which takes MSVC's), none for others.
if(CMAKE_CXX_COMPILER_ID MATCHES "^(GNU|Clang|AppleClang)$" AND NOT CMAKE_CXX_SIMULATE_ID STREQUAL "MSVC")
  set(MESH_SALIENCY_GNU_LIKE TRUE)
else()
  set(MESH_SALIENCY_GNU_LIKE FALSE)
endif()
add_library(mesh_saliency_warnings INTERFACE)
if(MESH_SALIENCY_GNU_LIKE)
  target_compile_options(mesh_saliency_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow)
  if(MESH_SALIENCY_WERROR)
    target_compile_options(mesh_saliency_warnings INTERFACE -Werror)
  endif()
elseif(MSVC)
  # /permissive-: standard conformance, as GCC and Clang have it; /bigobj: CGAL's objects.
  target_compile_options(mesh_saliency_warnings INTERFACE /W4 /permissive- /bigobj)
  if(MESH_SALIENCY_WERROR)
    target_compile_options(mesh_saliency_warnings INTERFACE /WX)
  endif()
elseif(MESH_SALIENCY_WERROR)
  message(WARNING "Mesh_saliency: no warning flags for ${CMAKE_CXX_COMPILER_ID}; MESH_SALIENCY_WERROR has no effect")
endif()
if(MESH_SALIENCY_SANITIZE)
  if(NOT MESH_SALIENCY_GNU_LIKE)
    message(FATAL_ERROR "Mesh_saliency: MESH_SALIENCY_SANITIZE needs GCC or Clang (${CMAKE_CXX_COMPILER_ID} here)")
  endif()
  target_compile_options(mesh_saliency_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(mesh_saliency_warnings INTERFACE -fsanitize=address,undefined)
endif()

# A precompiled header for all the programs: parsing CGAL's kernel, meshes and I/O and the
# package's headers took about half of every program's compile time, again in each of them.
# It is compiled once (target mesh_saliency_pch) and reused by every mesh_saliency_program();
# GCC checks it matches each program's flags (-Winvalid-pch, an error with
# MESH_SALIENCY_WERROR; GCC only). Measured on test_segmentation.cpp: 50 s of CPU instead of 68; the
# header itself takes about 50 s, once. Off: each program parses the headers it includes, and
# nothing else (how to check that a program includes what it uses), and the package is
# header-only in them, as in users' programs.
# The order matters: CGAL's readers behave differently on a Polyhedron_3 whether its header
# comes before Surface_mesh.h (whose I/O declares the generic BGL readers) or after;
# test_robustness (non_manifold_off_files) pins the behaviour of test/Mesh_saliency/test_meshes.h's
# order, Polyhedron_3 first.
# With it, what every program would compile again is compiled once, in the header's owner, and
# linked into every program:
# - the pipeline's core (the vertex saliency and the segmentation on Mesh_arrays, not
#   templates): cmake/Mesh_saliency_core.cpp, the precompiled header's user in its owner; the
#   programs define CGAL_MESH_SALIENCY_COMPILED_CORE and see only its declarations
#   (CGAL/Mesh_saliency/internal/compiled_core.h). It took about 5 s of each program's compile
#   (10 s of the tests').
# - the function templates most programs instantiate alike (reading a mesh file):
#   cmake/Mesh_saliency_instances.h, part of the header, declares them extern;
#   cmake/Mesh_saliency_instances.cpp instantiates them. It includes its headers itself rather
#   than the precompiled one, so that it compiles beside the header instead of after it (every
#   program waits for both).
option(MESH_SALIENCY_PRECOMPILED_HEADERS
       "Compile the headers shared by the programs, the pipeline's core and the templates they instantiate alike, once" ON)
if(MESH_SALIENCY_PRECOMPILED_HEADERS AND NOT TARGET mesh_saliency_pch)
  # EXCLUDE_FROM_ALL: built for the programs that use it only, not for a project that takes the
  # package with add_subdirectory() and the four MESH_SALIENCY_BUILD_* options off.
  add_library(mesh_saliency_pch OBJECT EXCLUDE_FROM_ALL "${CMAKE_CURRENT_LIST_DIR}/Mesh_saliency_core.cpp"
                                       "${CMAKE_CURRENT_LIST_DIR}/Mesh_saliency_instances.cpp")
  target_link_libraries(mesh_saliency_pch PRIVATE CGAL::Mesh_saliency mesh_saliency_warnings)
  target_compile_definitions(mesh_saliency_pch PUBLIC CGAL_MESH_SALIENCY_COMPILED_CORE)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(mesh_saliency_pch PRIVATE -Winvalid-pch)
  endif()
  target_precompile_headers(mesh_saliency_pch PRIVATE
    <CGAL/Exact_predicates_inexact_constructions_kernel.h>
    <CGAL/Polyhedron_3.h>
    <CGAL/Polyhedron_items_with_id_3.h>
    <CGAL/Surface_mesh.h>
    <CGAL/boost/graph/IO/polygon_mesh_io.h>
    <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
    <CGAL/Polygon_mesh_processing/compute_normal.h>
    <CGAL/Polygon_mesh_processing/measure.h>
    <CGAL/Polygon_mesh_processing/triangulate_faces.h>
    <CGAL/mesh_saliency.h>
    <CGAL/saliency_segmentation.h>
    <CGAL/Mesh_saliency/Part_saliency.h>
    <CGAL/Mesh_saliency/evaluation.h>
    <CGAL/Mesh_saliency/seg_io.h>
    <CGAL/Mesh_saliency/shapes.h>
    <CGAL/Mesh_saliency/color.h>
    "${CMAKE_CURRENT_LIST_DIR}/Mesh_saliency_instances.h")
  # Reading is not what the programs measure, and -O3 cost a fifth of this file's compile time.
  set_source_files_properties("${CMAKE_CURRENT_LIST_DIR}/Mesh_saliency_instances.cpp" PROPERTIES
                              SKIP_PRECOMPILE_HEADERS ON
                              COMPILE_OPTIONS "$<$<AND:$<BOOL:${MESH_SALIENCY_GNU_LIKE}>,$<OR:$<CONFIG:Release>,$<CONFIG:RelWithDebInfo>>>:-O1>")
endif()

# mesh_saliency_program(<name> [STANDALONE] <source>...): an executable of this project.
# STANDALONE: without the precompiled header and the objects compiled once, for a program that
# uses neither the pipeline nor the mesh readers; it then compiles while they do.
function(mesh_saliency_program name)
  cmake_parse_arguments(PARSE_ARGV 1 _program "STANDALONE" "" "")
  add_executable(${name} ${_program_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE CGAL::Mesh_saliency mesh_saliency_warnings)
  if(TARGET mesh_saliency_pch AND NOT _program_STANDALONE)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      target_compile_options(${name} PRIVATE -Winvalid-pch)
    endif()
    target_precompile_headers(${name} REUSE_FROM mesh_saliency_pch)
    target_link_libraries(${name} PRIVATE mesh_saliency_pch)
  endif()
endfunction()
