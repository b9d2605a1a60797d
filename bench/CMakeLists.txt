# colorscan-bench: Google Benchmark micro-benchmarks, built with the shipped program's flags
# (the project's default: baseline x86-64, no -march=native). Results: docs/BENCHMARKS.md.
find_package(benchmark REQUIRED)
add_executable(colorscan-bench bench_main.cc bench_image.cc bench_laser_line.cc bench_triangulate.cc)
target_link_libraries(colorscan-bench PRIVATE colorscan_hardware colorscan_core benchmark::benchmark)
colorscan_warnings(colorscan-bench)
# colorscan-merge-eval: a merged simulated project against its ground truth (docs/merging.md).
add_executable(colorscan-merge-eval merge_eval_main.cc)
target_link_libraries(colorscan-merge-eval PRIVATE colorscan_app nlohmann_json::nlohmann_json)
colorscan_warnings(colorscan-merge-eval)
