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

# mesh_saliency_test(<name>): test/<name>.cpp, one Boost.Test executable, one CTest test.
function(mesh_saliency_test name)
  mesh_saliency_program(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE Boost::unit_test_framework)
  target_compile_definitions(${name} PRIVATE BOOST_TEST_DYN_LINK
      MESH_SALIENCY_PSB_DIR="${MESH_SALIENCY_PSB_DIR}")
  add_test(NAME ${name} COMMAND ${name} --log_level=test_suite)
endfunction()

mesh_saliency_test(test_rings)
mesh_saliency_test(test_vertex_saliency)
mesh_saliency_test(test_part_saliency)
mesh_saliency_test(test_evaluation)
mesh_saliency_test(test_seg_io)
mesh_saliency_test(test_segmentation)
mesh_saliency_test(test_robustness)
mesh_saliency_test(test_read_mesh)

# The '.'-chained named parameters, in CGAL's own tree only, where parameters.h uses the tags
# registered in CGAL/STL_Extension/internal/parameters_interface.h (.ci/upstream_tree.sh).
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/../../include/CGAL/Mesh_saliency/parameters.h" _registered
     REGEX "^#define CGAL_MESH_SALIENCY_REGISTERED_NAMED_PARAMETERS 1$")
if(_registered)
  mesh_saliency_test(test_named_parameters_chained)
endif()
