# The programs, the longest to compile first (make starts them in this order):
# psb_benchmark, the Princeton Segmentation Benchmark driver (see benchmark/README.md);
# pipeline_scaling, the scaling of the whole pipeline, time and memory per face, and
# vertex_saliency_speed, the speed of the vertex saliency (see benchmark/README.md; CI runs
# both once on small meshes); saliency_tuning, how the saliency defaults were measured (needs
# a benchmark data folder; not run by CTest); make_test_model, a generated model for the tests.
mesh_saliency_program(psb_benchmark psb_benchmark.cpp)
find_package(Threads REQUIRED)
target_link_libraries(psb_benchmark PRIVATE Threads::Threads)
mesh_saliency_program(pipeline_scaling pipeline_scaling.cpp)
mesh_saliency_program(vertex_saliency_speed vertex_saliency_speed.cpp)
mesh_saliency_program(saliency_tuning saliency_tuning.cpp)
mesh_saliency_program(make_test_model STANDALONE make_test_model.cpp)
mesh_saliency_program(worst_case_scaling worst_case_scaling.cpp)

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

# `run` over a tiny generated data folder with broken models: model 2 is not an OFF file,
# model 3 is made of quads, one of the two human segmentations of model 4 has the wrong
# number of lines, model 5 has no file. Each is reported and counted, the run goes on, and
# results.csv has one row per model and method, the failures with their reason.
if(MESH_SALIENCY_BUILD_TESTS OR MESH_SALIENCY_BUILD_EXAMPLES)
  set(_psb_broken "${CMAKE_CURRENT_BINARY_DIR}/psb_broken")
  set(_octahedron "OFF\n6 8 0\n1 0 0\n-1 0 0\n0 1 0\n0 -1 0\n0 0 1\n0 0 -1\n3 0 2 4\n3 2 1 4\n3 1 3 4\n3 3 0 4\n3 2 0 5\n3 1 2 5\n3 3 1 5\n3 0 3 5\n")
  file(REMOVE_RECURSE "${_psb_broken}")
  file(WRITE "${_psb_broken}/data/off/1.off" "${_octahedron}")
  file(WRITE "${_psb_broken}/data/off/2.off" "this is not an OFF file\n")
  file(WRITE "${_psb_broken}/data/off/3.off"
       "OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n")
  file(WRITE "${_psb_broken}/data/off/4.off" "${_octahedron}")
  foreach(_model 1 2 3 4)
    file(WRITE "${_psb_broken}/data/seg/${_model}/${_model}_0.seg" "0\n0\n0\n0\n1\n1\n1\n1\n")
  endforeach()
  file(WRITE "${_psb_broken}/data/seg/1/1_1.seg" "0\n1\n0\n1\n0\n1\n0\n1\n")
  file(WRITE "${_psb_broken}/data/seg/4/4_1.seg" "0\n1\n2\n")
  file(WRITE "${_psb_broken}/data/nseg_by_model.txt" "2\n2\n2\n2\n2\n")
  add_test(NAME psb_benchmark_run_broken_models
           COMMAND psb_benchmark run --data "${_psb_broken}/data" --ids 1-5 --methods none,saliency
                   --out "${_psb_broken}/out")
  set_tests_properties(psb_benchmark_run_broken_models PROPERTIES
                       PASS_REGULAR_EXPRESSION "Problems: 4 in 4 of 5 models\\.")
  add_test(NAME psb_benchmark_run_broken_models_csv
           COMMAND ${CMAKE_COMMAND} -E cat "${_psb_broken}/out/results.csv")
  set_tests_properties(psb_benchmark_run_broken_models_csv PROPERTIES DEPENDS psb_benchmark_run_broken_models
    PASS_REGULAR_EXPRESSION "\n1,Human,none,ok,8,2,0,1,[^\n]*\n1,Human,saliency,ok,8,2,0,[1-8],[^\n]*\n2,Human,none,error,0,0,[^\n]*model not loaded: [^\n]*cannot read the mesh[^\n]*\n2,Human,saliency,error[^\n]*\n3,Human,none,error,[^\n]*not a triangle mesh[^\n]*\n3,Human,saliency,error[^\n]*\n4,Human,none,ok,8,1,[^\n]*\n4,Human,saliency,ok,8,1,[^\n]*\n5,Human,none,error,[^\n]*no such file[^\n]*\n5,Human,saliency,error[^\n]*\n$")
endif()

# `run --perturb`: the octahedron subdivided once (32 faces, its two human segmentations carried
# along) and roughened, the same with the same seed (the two perturbed meshes are compared).
if(MESH_SALIENCY_BUILD_TESTS OR MESH_SALIENCY_BUILD_EXAMPLES)
  foreach(_run a b)
    add_test(NAME psb_benchmark_perturb_${_run}
             COMMAND psb_benchmark run --data "${_psb_broken}/data" --ids 1 --methods none,saliency
                     --perturb loop=1,noise=0.1 --seed 7 --out "${_psb_broken}/perturb_${_run}")
    set_tests_properties(psb_benchmark_perturb_${_run} PROPERTIES FIXTURES_SETUP psb_perturb
                         PASS_REGULAR_EXPRESSION "Problems: 0 in 0 of 1 models\\.")
  endforeach()
  add_test(NAME psb_benchmark_perturb_csv COMMAND ${CMAKE_COMMAND} -E cat "${_psb_broken}/perturb_a/results.csv")
  set_tests_properties(psb_benchmark_perturb_csv PROPERTIES FIXTURES_REQUIRED psb_perturb
                       PASS_REGULAR_EXPRESSION "\n1,Human,none,ok,32,2,0,1,[^\n]*\n1,Human,saliency,ok,32,2,")
  add_test(NAME psb_benchmark_perturb_reproducible
           COMMAND ${CMAKE_COMMAND} -E compare_files "${_psb_broken}/perturb_a/perturbed/1.off"
                   "${_psb_broken}/perturb_b/perturbed/1.off")
  set_tests_properties(psb_benchmark_perturb_reproducible PROPERTIES FIXTURES_REQUIRED psb_perturb)
endif()

# `run --perturb` with a remeshing: `segment` on the written OUT/perturbed/1.off gives the run's
# .seg, byte for byte. The limbed sphere of 1,280 faces, roughened and remeshed: before the
# perturbed mesh was read back from its OFF text, the run segmented the remeshed mesh as the
# remeshing left it (its vertices' halfedges elsewhere), and this model came out different.
if(MESH_SALIENCY_BUILD_TESTS OR MESH_SALIENCY_BUILD_EXAMPLES)
  set(_psb_remesh "${CMAKE_CURRENT_BINARY_DIR}/psb_remesh")
  file(REMOVE_RECURSE "${_psb_remesh}")
  file(WRITE "${_psb_remesh}/data/nseg_by_model.txt" "6\n")
  file(MAKE_DIRECTORY "${_psb_remesh}/data/off" "${_psb_remesh}/data/seg/1")
  add_test(NAME psb_benchmark_remesh_data
           COMMAND make_test_model 3 "${_psb_remesh}/data/off/1.off" "${_psb_remesh}/data/seg/1/1_0.seg")
  add_test(NAME psb_benchmark_remesh_run
           COMMAND psb_benchmark run --data "${_psb_remesh}/data" --ids 1 --methods saliency
                   --perturb noise=0.4,remesh=1.1 --seed 1 --out "${_psb_remesh}/out")
  add_test(NAME psb_benchmark_remesh_segment
           COMMAND psb_benchmark segment "${_psb_remesh}/out/perturbed/1.off" "${_psb_remesh}/segment.seg")
  add_test(NAME psb_benchmark_remesh_reproducible
           COMMAND ${CMAKE_COMMAND} -E compare_files "${_psb_remesh}/out/seg/saliency/1.seg" "${_psb_remesh}/segment.seg")
  set_tests_properties(psb_benchmark_remesh_data PROPERTIES FIXTURES_SETUP psb_remesh_data)
  set_tests_properties(psb_benchmark_remesh_run PROPERTIES FIXTURES_REQUIRED psb_remesh_data FIXTURES_SETUP psb_remesh_run
                       PASS_REGULAR_EXPRESSION "Problems: 0 in 0 of 1 models\\.")
  set_tests_properties(psb_benchmark_remesh_segment PROPERTIES FIXTURES_REQUIRED psb_remesh_run FIXTURES_SETUP psb_remesh_segment)
  set_tests_properties(psb_benchmark_remesh_reproducible PROPERTIES FIXTURES_REQUIRED "psb_remesh_run;psb_remesh_segment")
endif()

# `run` with a time limit: model 1 is small, model 2 a generated sphere with limbs of 1,310,720
# faces, far too large for one second (reading its file alone takes about 2 s; the 327,680 faces
# of level 7 took about 1 s by stop 42, and the test became a race). Each model and method runs in a child process of its
# own; the child of model 2 is stopped, its rows say timeout and the limit, it is counted with
# the problems, the run goes on and exits with 0.
if(MESH_SALIENCY_BUILD_TESTS OR MESH_SALIENCY_BUILD_EXAMPLES)
  set(_psb_timeout "${CMAKE_CURRENT_BINARY_DIR}/psb_timeout")
  file(REMOVE_RECURSE "${_psb_timeout}")
  file(WRITE "${_psb_timeout}/data/off/1.off" "${_octahedron}")
  file(WRITE "${_psb_timeout}/data/seg/1/1_0.seg" "0\n0\n0\n0\n1\n1\n1\n1\n")
  file(WRITE "${_psb_timeout}/data/nseg_by_model.txt" "2\n6\n")
  file(MAKE_DIRECTORY "${_psb_timeout}/data/seg/2")
  add_test(NAME psb_benchmark_timeout_data
           COMMAND make_test_model 8 "${_psb_timeout}/data/off/2.off" "${_psb_timeout}/data/seg/2/2_0.seg")
  set_tests_properties(psb_benchmark_timeout_data PROPERTIES FIXTURES_SETUP psb_timeout_data)
  add_test(NAME psb_benchmark_run_timeout
           COMMAND psb_benchmark run --data "${_psb_timeout}/data" --ids 1-2 --methods none,saliency --timeout 1
                   --out "${_psb_timeout}/out")
  set_tests_properties(psb_benchmark_run_timeout PROPERTIES FIXTURES_REQUIRED psb_timeout_data
                       FIXTURES_SETUP psb_timeout_out
                       PASS_REGULAR_EXPRESSION "Problems: [12] in 1 of 2 models\\.\n- model 2: [^\n]*timeout: time limit of 1 s exceeded")
  add_test(NAME psb_benchmark_run_timeout_csv COMMAND ${CMAKE_COMMAND} -E cat "${_psb_timeout}/out/results.csv")
  set_tests_properties(psb_benchmark_run_timeout_csv PROPERTIES FIXTURES_REQUIRED psb_timeout_out
    PASS_REGULAR_EXPRESSION "\n1,Human,none,ok,8,1,0,1,[^\n]*\n1,Human,saliency,ok,8,1,0,[1-8],[^\n]*\n2,Human,none,(ok|timeout),[^\n]*\n2,Human,saliency,timeout,[^\n]*,\"time limit of 1 s exceeded, killed \\(--timeout\\)\"\n$")
endif()

# `folds` over the same folder: the valid models (1 and 4, folds 0 and 1) are scored (people on
# model 1 only: model 4 has one valid human segmentation), the broken
# ones are listed with the problems (4 per candidate), and each fold chooses a candidate.
if(MESH_SALIENCY_BUILD_TESTS OR MESH_SALIENCY_BUILD_EXAMPLES)
  add_test(NAME psb_benchmark_folds
           COMMAND psb_benchmark folds --data "${_psb_broken}/data" --ids 1-5 --methods saliency,none
                   --candidates "defaults;sub_part_fraction=0" --out "${_psb_broken}/folds")
  set_tests_properties(psb_benchmark_folds PROPERTIES
    PASS_REGULAR_EXPRESSION "## Choice per fold\n.*\n\\| 0 +\\| +(defaults|sub_part_fraction=0) .*## Out of fold\n.*\\| saliency +\\| +2 \\|.*\\| people \\(human\\) +\\| +1 \\|.*Problems: 8\\.")
  # With two seeds of noise, each valid model is a row per seed (4 rows, people 2), and the
  # problems are counted per candidate and seed (16).
  add_test(NAME psb_benchmark_folds_seeds
           COMMAND psb_benchmark folds --data "${_psb_broken}/data" --ids 1-5 --methods saliency,none
                   --perturb noise=0.1 --seed 1,3 --candidates "defaults;sub_part_fraction=0"
                   --out "${_psb_broken}/folds_seeds")
  set_tests_properties(psb_benchmark_folds_seeds PROPERTIES
    PASS_REGULAR_EXPRESSION "5 models, each perturbed with 2 seeds .*## Out of fold\n.*\\| saliency +\\| +4 \\|.*\\| people \\(human\\) +\\| +2 \\|.*Problems: 16\\.")
endif()

# The speed programs, once on small meshes.
add_test(NAME vertex_saliency_speed_smoke COMMAND vertex_saliency_speed --max-level 5)
add_test(NAME pipeline_scaling_smoke COMMAND pipeline_scaling --levels 3-4)
set_tests_properties(pipeline_scaling_smoke PROPERTIES
  PASS_REGULAR_EXPRESSION "scaling exponents, surface_mesh .*\n  total +-?[0-9]+\\.[0-9][0-9] +-?[0-9]+\\.[0-9][0-9]\n.*peak memory, surface_mesh: .*scaling exponents, polyhedron .*\n  total +-?[0-9]+\\.[0-9][0-9] +-?[0-9]+\\.[0-9][0-9]\n.*peak memory, polyhedron: at most [0-9]+ B/face")
