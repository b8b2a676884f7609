# cmake -DBUILD_DIR=... -DPREFIX=... -DSOURCE_DIR=... -DCGAL_DIR=... -DBUILD_TYPE=...
#       -P run_install_test.cmake
# Installs the package from BUILD_DIR into the empty folder PREFIX, then configures, builds
# and runs the outside project SOURCE_DIR against that installation only.
foreach(var BUILD_DIR PREFIX SOURCE_DIR CGAL_DIR BUILD_TYPE)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_install_test.cmake: ${var} is not set")
  endif()
endforeach()

function(run)
  string(REPLACE ";" " " _shown "${ARGN}")
  message(STATUS "+ ${_shown}")
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE _rc)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "failed (${_rc}): ${_shown}")
  endif()
endfunction()

file(REMOVE_RECURSE "${PREFIX}")
run(${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${PREFIX}/usr")
foreach(file include/CGAL/mesh_saliency.h share/cmake/Mesh_saliency/Mesh_saliencyConfig.cmake
             share/cmake/Mesh_saliency/Mesh_saliencyConfigVersion.cmake)
  if(NOT EXISTS "${PREFIX}/usr/${file}")
    message(FATAL_ERROR "not installed: ${file}")
  endif()
endforeach()
# Optimised at -O1 rather than Release's -O3: the test is about finding, compiling and linking,
# and its program, compiled with no precompiled header, was the longest test of the suite.
run(${CMAKE_COMMAND} -S "${SOURCE_DIR}" -B "${PREFIX}/build" "-DCMAKE_BUILD_TYPE=${BUILD_TYPE}"
    "-DCMAKE_CXX_FLAGS_RELEASE=-O1 -DNDEBUG"
    "-DCMAKE_PREFIX_PATH=${PREFIX}/usr" "-DCGAL_DIR=${CGAL_DIR}")
run(${CMAKE_COMMAND} --build "${PREFIX}/build")
run("${PREFIX}/build/use_mesh_saliency")
