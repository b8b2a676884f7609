# An outside project using the installed package, as a CGAL user's would: run by the CTest
# test install_find_package (top-level CMakeLists.txt) against a temporary installation.
cmake_minimum_required(VERSION 3.16)
project(Mesh_saliency_find_package_test CXX)

find_package(Mesh_saliency 0.1 REQUIRED)
if(NOT Mesh_saliency_USES_TBB STREQUAL "TRUE" AND NOT Mesh_saliency_USES_TBB STREQUAL "FALSE")
  message(FATAL_ERROR "Mesh_saliencyConfig.cmake did not set Mesh_saliency_USES_TBB")
endif()

add_executable(use_mesh_saliency use_mesh_saliency.cpp)
target_link_libraries(use_mesh_saliency PRIVATE CGAL::Mesh_saliency)
target_compile_definitions(use_mesh_saliency PRIVATE
  EXPECT_TBB=$<BOOL:${Mesh_saliency_USES_TBB}>)
