# The 'doc' target: the package's manual and reference, built with Doxygen into
# <build>/doc/Mesh_saliency/html/index.html. Any Doxygen warning fails the build
# (WARN_AS_ERROR = FAIL_ON_WARNINGS, Doxygen >= 1.9.0). The bibliography needs bibtex
# (Debian: texlive-binaries); without it the target fails with a message.

# The helper of make_figures.sh (colours a mesh from a .seg file, writes generated
# shapes); built only on demand: `cmake --build <build> --target figure_tool`.
mesh_saliency_program(figure_tool tools/figure_tool.cpp)
set_target_properties(figure_tool PROPERTIES EXCLUDE_FROM_ALL TRUE)

find_package(Doxygen 1.9 QUIET)
if(NOT DOXYGEN_FOUND)
  message(STATUS "Doxygen (>= 1.9) not found: no 'doc' target (Debian: apt-get install doxygen)")
  return()
endif()

set(MESH_SALIENCY_DOC_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
set(MESH_SALIENCY_DOC_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}")
set(MESH_SALIENCY_TOP_SOURCE_DIR "${PROJECT_SOURCE_DIR}")
set(MESH_SALIENCY_DOC_VERSION "${PROJECT_VERSION}")

# Formulas: MathJax 2. Offline from a local copy when there is one (Debian: libjs-mathjax), linked
# into the html folder as html/mathjax so that the pages work opened from disk; else from the web.
set(MESH_SALIENCY_MATHJAX_DIR "/usr/share/javascript/mathjax" CACHE PATH
    "Folder of a local MathJax 2 (with MathJax.js) for the manual's formulas; empty or missing: the web")
set(_mathjax_link "")
if(MESH_SALIENCY_MATHJAX_DIR AND EXISTS "${MESH_SALIENCY_MATHJAX_DIR}/MathJax.js")
  set(MESH_SALIENCY_MATHJAX_RELPATH "mathjax")
  set(_mathjax_link COMMAND ${CMAKE_COMMAND} -E create_symlink "${MESH_SALIENCY_MATHJAX_DIR}"
                            "${CMAKE_CURRENT_BINARY_DIR}/html/mathjax")
  message(STATUS "Mesh_saliency manual: formulas by the local MathJax in ${MESH_SALIENCY_MATHJAX_DIR}")
else()
  set(MESH_SALIENCY_MATHJAX_RELPATH "https://cdn.jsdelivr.net/npm/mathjax@2")
  message(STATUS "Mesh_saliency manual: formulas by MathJax from the web (for offline formulas: apt-get install libjs-mathjax)")
endif()
configure_file(Doxyfile.in "${CMAKE_CURRENT_BINARY_DIR}/Doxyfile" @ONLY)

find_program(MESH_SALIENCY_BIBTEX bibtex)
if(MESH_SALIENCY_BIBTEX)
  set(_bibtex_check "")
else()
  set(_bibtex_check COMMAND ${CMAKE_COMMAND} -E echo
      "error: the 'doc' target needs bibtex for the bibliography (Debian: apt-get install texlive-binaries)"
      COMMAND ${CMAKE_COMMAND} -E false)
endif()

file(GLOB _doc_inputs CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/*.txt" "${CMAKE_CURRENT_SOURCE_DIR}/*.bib"
     "${CMAKE_CURRENT_SOURCE_DIR}/fig/*.png" "${PROJECT_SOURCE_DIR}/include/CGAL/*.h"
     "${PROJECT_SOURCE_DIR}/include/CGAL/Mesh_saliency/*.h"
     "${PROJECT_SOURCE_DIR}/examples/Mesh_saliency/*.cpp")
add_custom_target(doc
  ${_bibtex_check}
  COMMAND ${CMAKE_COMMAND} -E remove_directory "${CMAKE_CURRENT_BINARY_DIR}/html"
  # bibtex (through Doxygen's bib2xhtml.pl) must find the .bib and .bst files that Doxygen
  # copies next to it; without TeX Live's texmf.cnf (texlive-base) it would not look there.
  COMMAND ${CMAKE_COMMAND} -E env BIBINPUTS=.: BSTINPUTS=.: ${DOXYGEN_EXECUTABLE} "${CMAKE_CURRENT_BINARY_DIR}/Doxyfile"
  ${_mathjax_link}
  COMMAND ${CMAKE_COMMAND} -E echo "Documentation: ${CMAKE_CURRENT_BINARY_DIR}/html/index.html"
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
  SOURCES ${_doc_inputs}
  COMMENT "Building the Mesh_saliency documentation with Doxygen (warnings are errors)"
  VERBATIM)
