cmake_minimum_required(VERSION 3.16)
project(Mesh_saliency VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MESH_SALIENCY_BUILD_EXAMPLES  "Build the examples"                 ON)
option(MESH_SALIENCY_BUILD_TESTS     "Build the tests (Boost.Test)"       ON)
option(MESH_SALIENCY_BUILD_BENCHMARK "Build the benchmark programs"       ON)
option(MESH_SALIENCY_BUILD_DOC       "Add the 'doc' target (Doxygen)"     ON)
option(MESH_SALIENCY_WERROR          "Treat warnings in this project's code as errors" OFF)
option(MESH_SALIENCY_SANITIZE        "Build with AddressSanitizer and UBSan" OFF)

find_package(CGAL 5.5 REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS graph)
find_package(Eigen3 3.3 REQUIRED)
include(CGAL_Eigen3_support)
if(NOT TARGET CGAL::Eigen3_support)
  message(FATAL_ERROR "Eigen3 is required (Debian: libeigen3-dev)")
endif()
find_package(TBB QUIET)
include(CGAL_TBB_support)

# The package itself: header-only.
add_library(Mesh_saliency INTERFACE)
add_library(CGAL::Mesh_saliency ALIAS Mesh_saliency)
target_include_directories(Mesh_saliency INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(Mesh_saliency INTERFACE CGAL::CGAL CGAL::Eigen3_support Boost::graph)
if(TARGET CGAL::TBB_support)
  target_link_libraries(Mesh_saliency INTERFACE CGAL::TBB_support)
endif()

# Warnings for the project's own code only: CGAL, Boost and Eigen come from
# /usr/include, which the compiler treats as system headers.
add_library(mesh_saliency_warnings INTERFACE)
target_compile_options(mesh_saliency_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow)
if(MESH_SALIENCY_WERROR)
  target_compile_options(mesh_saliency_warnings INTERFACE -Werror)
endif()
if(MESH_SALIENCY_SANITIZE)
  target_compile_options(mesh_saliency_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(mesh_saliency_warnings INTERFACE -fsanitize=address,undefined)
endif()

# mesh_saliency_program(<name> <source>): an executable of this project.
function(mesh_saliency_program name source)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE CGAL::Mesh_saliency mesh_saliency_warnings)
endfunction()

if(MESH_SALIENCY_BUILD_TESTS OR MESH_SALIENCY_BUILD_EXAMPLES)
  enable_testing()
endif()
if(MESH_SALIENCY_BUILD_EXAMPLES)
  add_subdirectory(examples/Mesh_saliency)
endif()
if(MESH_SALIENCY_BUILD_TESTS)
  add_subdirectory(test/Mesh_saliency)
endif()
if(MESH_SALIENCY_BUILD_BENCHMARK)
  add_subdirectory(benchmark/Mesh_saliency)
endif()
if(MESH_SALIENCY_BUILD_DOC)
  add_subdirectory(doc/Mesh_saliency)
endif()

install(DIRECTORY include/CGAL DESTINATION include)
