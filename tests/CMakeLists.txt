find_package(GTest REQUIRED)
include(GoogleTest)

# Sanitizer builds run several times slower (docs/reliability.md): there a test's own TIMEOUT,
# which wins over the test preset's, and the test discovery's are scaled by this factor.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=")
  set(COLORSCAN_TEST_TIMEOUT_SCALE 5)
else()
  set(COLORSCAN_TEST_TIMEOUT_SCALE 1)
endif()

# colorscan_test_timeout(SECONDS TEST...): the release timeout of these tests, scaled.
function(colorscan_test_timeout seconds)
  math(EXPR scaled "${seconds} * ${COLORSCAN_TEST_TIMEOUT_SCALE}")
  set_tests_properties(${ARGN} PROPERTIES TIMEOUT ${scaled})
endfunction()

# colorscan_test(NAME SOURCES ... LIBS ... LABELS ... [ONE_PROCESS]): one GoogleTest
# executable. Each test becomes its own ctest entry, unless ONE_PROCESS: then the executable
# runs once as one entry (for suites whose fixture does expensive work once, like a scan).
function(colorscan_test name)
  cmake_parse_arguments(ARG "ONE_PROCESS" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  colorscan_warnings(${name})
  if(ARG_ONE_PROCESS)
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}")
  else()
    math(EXPR discovery_timeout "60 * ${COLORSCAN_TEST_TIMEOUT_SCALE}")
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT ${discovery_timeout} PROPERTIES LABELS "${ARG_LABELS}")
  endif()
endfunction()

add_subdirectory(core)
add_subdirectory(hardware)
add_subdirectory(app)
if(COLORSCAN_BUILD_GUI)
  add_subdirectory(ui)
endif()
add_subdirectory(interop)  # peers read our files (issue 8)
