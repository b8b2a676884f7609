# psb_benchmark: the Princeton Segmentation Benchmark driver (see benchmark/README.md).
mesh_saliency_program(psb_benchmark psb_benchmark.cpp)
find_package(Threads REQUIRED)
target_link_libraries(psb_benchmark PRIVATE Threads::Threads)

# Smoke test, no benchmark data needed: segment a generated tetrahedron with
# every available cheap method, then evaluate the result against itself.
if(MESH_SALIENCY_BUILD_TESTS OR MESH_SALIENCY_BUILD_EXAMPLES)
  set(_psb_smoke_dir "${CMAKE_CURRENT_BINARY_DIR}/psb_smoke")
  file(MAKE_DIRECTORY "${_psb_smoke_dir}")
  file(WRITE "${_psb_smoke_dir}/tetrahedron.off"
       "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")
  file(WRITE "${_psb_smoke_dir}/two.seg" "0\n0\n1\n1\n")
  add_test(NAME psb_benchmark_segment_none
           COMMAND psb_benchmark segment "${_psb_smoke_dir}/tetrahedron.off" "${_psb_smoke_dir}/none.seg" --method none)
  set_tests_properties(psb_benchmark_segment_none PROPERTIES
                       PASS_REGULAR_EXPRESSION "\"segments\": 1, \"phases\": {\"none\": {")
  add_test(NAME psb_benchmark_evaluate
           COMMAND psb_benchmark evaluate "${_psb_smoke_dir}/tetrahedron.off" "${_psb_smoke_dir}/none.seg" "${_psb_smoke_dir}/two.seg")
  # One segment against two halves of 2 faces each: CD undefined, 1-RI = 4/6 pairs.
  set_tests_properties(psb_benchmark_evaluate PROPERTIES DEPENDS psb_benchmark_segment_none
                       PASS_REGULAR_EXPRESSION "^{\"cd\": null, .*\"ri\": 0.666666667, \"gce\": 0, ")
  add_test(NAME psb_benchmark_segment_saliency
           COMMAND psb_benchmark segment "${_psb_smoke_dir}/tetrahedron.off" "${_psb_smoke_dir}/s.seg" --method saliency)
  set_tests_properties(psb_benchmark_segment_saliency PROPERTIES
                       PASS_REGULAR_EXPRESSION "\"method\": \"saliency\", \"faces\": 4, \"segments\": [1-4], \"phases\": {\"saliency\": {")
endif()

# Speed of the vertex saliency (see benchmark/README.md); CI runs it once on small meshes.
mesh_saliency_program(vertex_saliency_speed vertex_saliency_speed.cpp)
add_test(NAME vertex_saliency_speed_smoke COMMAND vertex_saliency_speed --max-level 5)

# How the saliency defaults were measured (needs a benchmark data folder; not run by CTest).
mesh_saliency_program(saliency_tuning saliency_tuning.cpp)
