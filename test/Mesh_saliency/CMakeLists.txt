# Configured by the top-level CMakeLists.txt, or on its own as in CGAL's tree
# (cmake -S Mesh_saliency/test/Mesh_saliency, .ci/upstream_tree.sh).
if(NOT COMMAND mesh_saliency_program)
  cmake_minimum_required(VERSION 3.16)
  project(Mesh_saliency_Tests CXX)
  include("${CMAKE_CURRENT_SOURCE_DIR}/../../cmake/Mesh_saliency_common.cmake")
  enable_testing()
endif()

find_package(Boost 1.74 REQUIRED COMPONENTS unit_test_framework)

# Folder of the Princeton benchmark's development split, used by the tests that
# compare with the benchmark's own evaluator; they skip themselves when it is absent.
set(MESH_SALIENCY_PSB_DIR "${PROJECT_SOURCE_DIR}/../shared/psb" CACHE PATH
    "Princeton Segmentation Benchmark data folder (optional, for reference-value tests)")

# The test suites: one Boost.Test program, test_mesh_saliency, in which each test_<name>.cpp is
# the suite test_<name>, and one CTest test per suite (test_mesh_saliency --run_test=test_<name>).
# One program rather than one per file: each program instantiated CGAL's meshes, readers and the
# package's pipeline again, and their compilation was most of the test command's time. The files
# are compiled in MESH_SALIENCY_TEST_UNITS translation units (CMake's unity build): one by
# default, the least compilation, which the other programs' compilation runs beside; more where
# nothing else is built (.ci/sanitizers.sh uses 2); 0 compiles each file on its own, e.g. to
# check that every file includes what it uses. The order balances two units (test_robustness and
# test_read_mesh are the heaviest files).
set(MESH_SALIENCY_TEST_SUITES
  test_robustness test_rings test_part_saliency test_vertex_saliency
  test_read_mesh test_segmentation test_seg_io test_write_file test_evaluation)
set(MESH_SALIENCY_TEST_UNITS 1 CACHE STRING
    "Translation units the test suites are compiled in (0: one per file)")

set(_sources test_main.cpp)
foreach(suite IN LISTS MESH_SALIENCY_TEST_SUITES)
  list(APPEND _sources ${suite}.cpp)
endforeach()
mesh_saliency_program(test_mesh_saliency ${_sources})
target_link_libraries(test_mesh_saliency PRIVATE Boost::unit_test_framework)
target_compile_definitions(test_mesh_saliency PRIVATE BOOST_TEST_DYN_LINK
    MESH_SALIENCY_PSB_DIR="${MESH_SALIENCY_PSB_DIR}")
if(MESH_SALIENCY_TEST_UNITS GREATER 0)
  list(LENGTH _sources _count)
  math(EXPR _batch "(${_count} + ${MESH_SALIENCY_TEST_UNITS} - 1) / ${MESH_SALIENCY_TEST_UNITS}")
  set_target_properties(test_mesh_saliency PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${_batch})
  # A file of a unity build is an included file, so GCC takes the helpers in its anonymous
  # namespace for a header's, which every includer would get a copy of; here each is included once.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(test_mesh_saliency PRIVATE -Wno-subobject-linkage)
  endif()
endif()
# Optimised at -Og in the optimised configurations: most of the program's compile time went
# to -O3's optimisations (82% of it, measured with -ftime-report), which the suites, a few
# seconds of run time, do not need. -Og compiles it in 41 s where -O1 took 56 s, and the suites
# run in 4.9 s (-O1: 5.6 s); like -O1 it keeps the precompiled header valid (it defines
# __OPTIMIZE__, as -O3 does), unlike -O0, with which the suites ran 7 times slower. Its
# -Wmaybe-uninitialized warns of CGAL's own property maps (property_map.h), so it is off. The
# examples and the benchmark programs keep the configuration's flags.
option(MESH_SALIENCY_TESTS_AT_OG "Compile the test suites at -Og in Release and RelWithDebInfo" ON)
# (GCC's and Clang's -Og; -Wno-maybe-uninitialized is GCC's warning.)
if(MESH_SALIENCY_TESTS_AT_OG AND MESH_SALIENCY_GNU_LIKE)
  target_compile_options(test_mesh_saliency PRIVATE $<$<OR:$<CONFIG:Release>,$<CONFIG:RelWithDebInfo>>:-Og>)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(test_mesh_saliency PRIVATE $<$<OR:$<CONFIG:Release>,$<CONFIG:RelWithDebInfo>>:-Wno-maybe-uninitialized>)
  endif()
endif()
foreach(suite IN LISTS MESH_SALIENCY_TEST_SUITES)
  add_test(NAME ${suite} COMMAND test_mesh_saliency --run_test=${suite} --log_level=test_suite)
endforeach()

# mesh_saliency_test(<name>): test/<name>.cpp as a Boost.Test program of its own, one CTest test.
function(mesh_saliency_test name)
  mesh_saliency_program(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE Boost::unit_test_framework)
  target_compile_definitions(${name} PRIVATE BOOST_TEST_DYN_LINK)
  add_test(NAME ${name} COMMAND ${name} --log_level=test_suite)
endfunction()

# The '.'-chained named parameters, in CGAL's own tree only, where parameters.h uses the tags
# registered in CGAL/STL_Extension/internal/parameters_interface.h (.ci/upstream_tree.sh).
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/../../include/CGAL/Mesh_saliency/parameters.h" _registered
     REGEX "^#define CGAL_MESH_SALIENCY_REGISTERED_NAMED_PARAMETERS 1$")
if(_registered)
  mesh_saliency_test(test_named_parameters_chained)
endif()
