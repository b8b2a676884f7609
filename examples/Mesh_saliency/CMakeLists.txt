# mesh_saliency_example(<name> [args...]): examples/<name>.cpp, also run by CTest.
function(mesh_saliency_example name)
  mesh_saliency_program(${name} ${name}.cpp)
  add_test(NAME example_${name} COMMAND ${name} ${ARGN}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endfunction()

mesh_saliency_example(vertex_saliency_example)
mesh_saliency_example(segmentation_example)
mesh_saliency_example(segmentation_hierarchy_example 4)
