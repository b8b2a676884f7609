# Minimal reproducers of the bugs of CGAL's OFF reader found by this package's fuzzer (see
# README.md). A project of its own, so that it builds against any CGAL:
#   cmake -S benchmark/cgal_reader_reports -B build-reports [-DCGAL_DIR=.../lib/cmake/CGAL]
#   cmake --build build-reports && build-reports/coff_colour_past_end ...
# With -DREPRODUCERS_SANITIZE=ON (default) they are built with ASan, UBSan (with
# float-cast-overflow, which g++ leaves out of -fsanitize=undefined) and libstdc++'s assertions.
cmake_minimum_required(VERSION 3.16)
project(cgal_reader_reports CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(CGAL REQUIRED)
option(REPRODUCERS_SANITIZE "ASan + UBSan + _GLIBCXX_ASSERTIONS" ON)
foreach(name coff_colour_past_end stoff_uninitialised_index header_signed_overflow negative_index_cast
             announced_counts)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE CGAL::CGAL)
  if(REPRODUCERS_SANITIZE)
    target_compile_options(${name} PRIVATE -g -O1 -fno-omit-frame-pointer -fsanitize=address,undefined,float-cast-overflow
                                           -D_GLIBCXX_ASSERTIONS)
    target_link_options(${name} PRIVATE -fsanitize=address,undefined,float-cast-overflow)
  endif()
endforeach()
