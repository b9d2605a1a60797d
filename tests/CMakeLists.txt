find_package(GTest REQUIRED)
include(GoogleTest)

# colorscan_test(NAME SOURCES... [LIBS ...]): one GoogleTest executable, its tests in ctest.
function(colorscan_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  colorscan_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${ARG_LABELS}")
endfunction()

add_subdirectory(core)
add_subdirectory(hardware)
add_subdirectory(app)
if(COLORSCAN_BUILD_GUI)
  add_subdirectory(ui)
endif()
