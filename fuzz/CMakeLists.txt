# libFuzzer targets for the model readers (docs/fuzzing.md). Needs clang:
#   cmake -S . -B build/fuzz -G Ninja -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
#     -DCOLORSCAN_FUZZ=ON -DCOLORSCAN_BUILD_GUI=OFF -DCOLORSCAN_BUILD_TESTS=OFF -DCOLORSCAN_BUILD_BENCH=OFF
#   cmake --build build/fuzz --target fuzz_ply fuzz_stl fuzz_xyz fuzz_pcd
# Each target compiles only the reader's own sources, with AddressSanitizer and UBSan.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "COLORSCAN_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()

set(COLORSCAN_IO ${COLORSCAN_SOURCE_ROOT}/core/io)
set(fuzz_common ${COLORSCAN_IO}/mapped_file.cc ${COLORSCAN_IO}/atomic_writer.cc)
set(fuzz_ply_sources ${COLORSCAN_IO}/ply.cc ${COLORSCAN_IO}/ply_body.cc ${COLORSCAN_IO}/ply_header.cc ${COLORSCAN_IO}/ply_write.cc)
set(fuzz_stl_sources ${COLORSCAN_IO}/stl.cc)
set(fuzz_xyz_sources ${COLORSCAN_IO}/xyz.cc)
set(fuzz_pcd_sources ${COLORSCAN_IO}/pcd.cc ${COLORSCAN_IO}/lzf.cc)

foreach(reader ply stl xyz pcd)
  add_executable(fuzz_${reader} fuzz_${reader}.cc ${fuzz_${reader}_sources} ${fuzz_common})
  target_include_directories(fuzz_${reader} PRIVATE ${COLORSCAN_SOURCE_ROOT})
  target_link_libraries(fuzz_${reader} PRIVATE Eigen3::Eigen)
  target_compile_options(fuzz_${reader} PRIVATE -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
  target_link_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
