cmake_minimum_required(VERSION 3.25)
# C is enabled too: VTK's InteractionStyle component needs MPI::MPI_C at generate time.
project(colorscan VERSION 0.1.0 DESCRIPTION "Color 3D laser scanning workstation" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(COLORSCAN_BUILD_GUI "Build the Qt 6 workstation (ui/, app/gui)" ON)
option(COLORSCAN_BUILD_TESTS "Build the GoogleTest suites" ON)
option(COLORSCAN_BUILD_BENCH "Build colorscan-bench" ON)
option(COLORSCAN_FUZZ "Build the libFuzzer targets of the model readers (clang only; docs/fuzzing.md)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

include(cmake/colorscan_target.cmake)

# Dependencies of the engine (core) and the devices (hardware); ui/ finds Qt and VTK itself.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# Only the modules we use: Debian's highgui links Qt 5, which must never enter our process.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
find_package(nlohmann_json 3 REQUIRED)
find_package(nanoflann REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(embree 3 REQUIRED)
find_package(Threads REQUIRED)

# The source tree root is the include root: #include "core/io/ply.h".
set(COLORSCAN_SOURCE_ROOT ${CMAKE_CURRENT_SOURCE_DIR})
set(COLORSCAN_RESOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/resources)

add_subdirectory(core)
add_subdirectory(hardware)
add_subdirectory(app)
if(COLORSCAN_BUILD_GUI)
  add_subdirectory(ui)
endif()
if(COLORSCAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(COLORSCAN_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(COLORSCAN_FUZZ)
  add_subdirectory(fuzz)
endif()
include(packaging/cpack.cmake)  # the .deb (issue 8)
