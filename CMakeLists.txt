cmake_minimum_required(VERSION 3.16)
project(Mesh_saliency VERSION 0.1.0 LANGUAGES CXX)

option(MESH_SALIENCY_BUILD_EXAMPLES  "Build the examples"                 ON)
option(MESH_SALIENCY_BUILD_TESTS     "Build the tests (Boost.Test)"       ON)
option(MESH_SALIENCY_BUILD_BENCHMARK "Build the benchmark programs"       ON)
option(MESH_SALIENCY_BUILD_DOC       "Add the 'doc' target (Doxygen)"     ON)

# The package, its dependencies, the warnings and mesh_saliency_program(): shared with the
# examples' and tests' own CMakeLists.txt when they are configured on their own (CGAL's layout).
include("${CMAKE_CURRENT_SOURCE_DIR}/cmake/Mesh_saliency_common.cmake")

if(MESH_SALIENCY_BUILD_TESTS OR MESH_SALIENCY_BUILD_EXAMPLES)
  enable_testing()
endif()
# make starts the programs in this order: the longest to compile first (the tests', then the
# benchmark programs), the short examples last, so that the build does not end on one core.
if(MESH_SALIENCY_BUILD_TESTS)
  add_subdirectory(test/Mesh_saliency)
endif()
if(MESH_SALIENCY_BUILD_BENCHMARK)
  add_subdirectory(benchmark/Mesh_saliency)
endif()
if(MESH_SALIENCY_BUILD_EXAMPLES)
  add_subdirectory(examples/Mesh_saliency)
endif()
if(MESH_SALIENCY_BUILD_DOC)
  add_subdirectory(doc/Mesh_saliency)
endif()

# Installation: the headers, and a CMake package configuration so that a project finds the
# package with find_package(Mesh_saliency) and links CGAL::Mesh_saliency.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(MESH_SALIENCY_INSTALL_CMAKEDIR "${CMAKE_INSTALL_DATADIR}/cmake/Mesh_saliency" CACHE STRING
    "Where to install Mesh_saliencyConfig.cmake, relative to the installation prefix")
install(DIRECTORY include/CGAL DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
install(TARGETS Mesh_saliency EXPORT Mesh_saliencyTargets)
install(EXPORT Mesh_saliencyTargets NAMESPACE CGAL:: DESTINATION "${MESH_SALIENCY_INSTALL_CMAKEDIR}")
configure_package_config_file(cmake/Mesh_saliencyConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/Mesh_saliencyConfig.cmake"
  INSTALL_DESTINATION "${MESH_SALIENCY_INSTALL_CMAKEDIR}")
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/Mesh_saliencyConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/Mesh_saliencyConfig.cmake"
              "${CMAKE_CURRENT_BINARY_DIR}/Mesh_saliencyConfigVersion.cmake"
        DESTINATION "${MESH_SALIENCY_INSTALL_CMAKEDIR}")

# The installed package, used by an outside project (test/install): installs into a folder of
# the build tree, then configures, builds and runs test/install/use_mesh_saliency.cpp there
# (not in the sanitized build, which is for the package's own test programs).
if(MESH_SALIENCY_BUILD_TESTS AND NOT MESH_SALIENCY_SANITIZE)
  add_test(NAME install_find_package
           COMMAND ${CMAKE_COMMAND} "-DBUILD_DIR=${CMAKE_BINARY_DIR}"
                   "-DPREFIX=${CMAKE_BINARY_DIR}/install_test" "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}/test/install"
                   "-DCGAL_DIR=${CGAL_DIR}" "-DBUILD_TYPE=${CMAKE_BUILD_TYPE}"
                   -P "${PROJECT_SOURCE_DIR}/test/install/run_install_test.cmake")
  # COST: started first by ctest -j, as the longest test (it compiles a program without the
  # precompiled header), while the others run beside it.
  set_tests_properties(install_find_package PROPERTIES COST 1000
                       PASS_REGULAR_EXPRESSION "Mesh_saliency: TBB (found|not found).*Polyhedron_3: [0-9]+ vertices, [0-9]+ segments"
                       FAIL_REGULAR_EXPRESSION "FAILED: |failed \\(|CMake Error")
endif()
