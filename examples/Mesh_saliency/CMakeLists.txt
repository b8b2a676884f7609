# Configured by the top-level CMakeLists.txt, or on its own as in CGAL's tree
# (cmake -S Mesh_saliency/examples/Mesh_saliency, .ci/upstream_tree.sh).
if(NOT COMMAND mesh_saliency_program)
  cmake_minimum_required(VERSION 3.16)
  project(Mesh_saliency_Examples CXX)
  include("${CMAKE_CURRENT_SOURCE_DIR}/../../cmake/Mesh_saliency_common.cmake")
  enable_testing()
endif()

# mesh_saliency_example(<name> [args...]): examples/<name>.cpp, also run by CTest.
function(mesh_saliency_example name)
  mesh_saliency_program(${name} ${name}.cpp)
  add_test(NAME example_${name} COMMAND ${name} ${ARGN}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

mesh_saliency_example(vertex_saliency_example)
mesh_saliency_example(segmentation_example)
mesh_saliency_example(segmentation_hierarchy_example 4)

# The programs on hostile files and output paths: refused with a message, nothing changed.
if(TARGET psb_benchmark)
  set(_psb "-DPSB=$<TARGET_FILE:psb_benchmark>")
endif()
add_test(NAME examples_refuse_hostile_paths
         COMMAND ${CMAKE_COMMAND} "-DSEGMENTATION=$<TARGET_FILE:segmentation_example>"
                 "-DSALIENCY=$<TARGET_FILE:vertex_saliency_example>" "-DHIERARCHY=$<TARGET_FILE:segmentation_hierarchy_example>"
                 ${_psb} "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/hostile_paths"
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/hostile_paths.cmake")
