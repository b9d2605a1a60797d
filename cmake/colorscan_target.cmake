# colorscan_library(NAME SOURCES ...): one library target of a layer, with the project's
# warnings and the source root as include directory. Which other targets it may link is
# the layer rule of docs/ARCHITECTURE (core <- hardware <- app <- ui), written in each
# layer's CMakeLists.txt.
function(colorscan_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow=local
                                           -Wno-missing-field-initializers)
endfunction()

function(colorscan_library name)
  add_library(${name} STATIC ${ARGN})
  target_include_directories(${name} PUBLIC ${COLORSCAN_SOURCE_ROOT})
  colorscan_warnings(${name})
endfunction()
