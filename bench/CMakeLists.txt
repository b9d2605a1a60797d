# colorscan-bench: Google Benchmark micro-benchmarks, built with the shipped program's flags
# (the project's default: baseline x86-64, no -march=native). Results: docs/BENCHMARKS.md.
find_package(benchmark REQUIRED)
add_executable(colorscan-bench bench_main.cc bench_image.cc bench_laser_line.cc bench_triangulate.cc
                               bench_frame.cc)
target_link_libraries(colorscan-bench PRIVATE colorscan_hardware colorscan_core benchmark::benchmark)
colorscan_warnings(colorscan-bench)
target_sources(colorscan-bench PRIVATE bench_model_io.cc)  # model files, raw pictures (issue 8)

# colorscan-bench-viewport: the 3D viewport with 5 million points (needs an X server: run it
# under xvfb-run). A separate program so that colorscan-bench links no Qt and needs no display.
if(COLORSCAN_BUILD_GUI)
  add_executable(colorscan-bench-viewport bench_viewport.cc)
  target_link_libraries(colorscan-bench-viewport PRIVATE colorscan_ui benchmark::benchmark)
  colorscan_warnings(colorscan-bench-viewport)
endif()
# colorscan-merge-eval: a merged simulated project against its ground truth (docs/merging.md).
add_executable(colorscan-merge-eval merge_eval_main.cc)
target_link_libraries(colorscan-merge-eval PRIVATE colorscan_app nlohmann_json::nlohmann_json)
colorscan_warnings(colorscan-merge-eval)
# colorscan-merge-pairs: pairwise ICP started from the true poses of a simulated project.
add_executable(colorscan-merge-pairs merge_pairs_main.cc exact_truth.cc)
target_link_libraries(colorscan-merge-pairs PRIVATE colorscan_app)
colorscan_warnings(colorscan-merge-pairs)
# colorscan-fusion-breakdown: a merged project's model error broken down (docs/merging.md, "Speckle").
add_executable(colorscan-fusion-breakdown fusion_breakdown_main.cc)
target_link_libraries(colorscan-fusion-breakdown PRIVATE colorscan_app nlohmann_json::nlohmann_json)
colorscan_warnings(colorscan-fusion-breakdown)
# colorscan-line-offsets: a simulated frame's laser lines against the exact surface, step by step (docs/merging.md).
add_executable(colorscan-line-offsets line_offsets_main.cc)
target_link_libraries(colorscan-line-offsets PRIVATE colorscan_hardware colorscan_core)
colorscan_warnings(colorscan-line-offsets)
# colorscan-frame-accuracy: each frame of a simulated project against its true surface (docs/accuracy.md).
add_executable(colorscan-frame-accuracy frame_accuracy_main.cc)
target_link_libraries(colorscan-frame-accuracy PRIVATE colorscan_app)
colorscan_warnings(colorscan-frame-accuracy)
