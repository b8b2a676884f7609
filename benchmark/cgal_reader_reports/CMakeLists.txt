# Minimal reproducers of the bugs of CGAL's mesh readers (OFF, PLY, OBJ, STL, GOCAD) found by
# this package's fuzzer and by crafted files (see README.md). A project of its own, so that it
# builds against any CGAL:
#   cmake -S benchmark/cgal_reader_reports -B build-reports [-DCGAL_DIR=.../lib/cmake/CGAL]
#   cmake --build build-reports && build-reports/coff_colour_past_end ...
# With -DREPRODUCERS_SANITIZE=ON (default) they are built with ASan, UBSan (with
# float-cast-overflow, which g++ leaves out of -fsanitize=undefined) and libstdc++'s assertions,
# and without -Wmaybe-uninitialized: with the sanitizers at -O1, g++ 12 warns in CGAL's
# property_map.h:502 (Constant_property_map's default value, Generic_facegraph_builder.h:105-108)
# for each reader that read_polygon_mesh() instantiates, false positives of the kind GCC's manual
# (Instrumentation Options) says the sanitizers bring; -O2 and -O0 without them warn nothing.
cmake_minimum_required(VERSION 3.16)
project(cgal_reader_reports CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(CGAL REQUIRED)
option(REPRODUCERS_SANITIZE "ASan + UBSan + _GLIBCXX_ASSERTIONS" ON)
foreach(name coff_colour_past_end stoff_uninitialised_index header_signed_overflow negative_index_cast
             announced_counts
             ply_index_out_of_range gocad_index_out_of_range obj_index_check stl_nan_vertex
             ply_propertyless_element_hang ply_announced_counts triangulate_faces_invalid)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE CGAL::CGAL)
  if(REPRODUCERS_SANITIZE)
    target_compile_options(${name} PRIVATE -g -O1 -fno-omit-frame-pointer -fsanitize=address,undefined,float-cast-overflow
                                           -D_GLIBCXX_ASSERTIONS $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
    target_link_options(${name} PRIVATE -fsanitize=address,undefined,float-cast-overflow)
  endif()
endforeach()
