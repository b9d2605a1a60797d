colorscan_test(test_project SOURCES test_project.cc LIBS colorscan_app LABELS app)
# Scans once in its fixture, then checks the result several ways.
colorscan_test(test_scan_end_to_end SOURCES test_scan_end_to_end.cc LIBS colorscan_app LABELS app ONE_PROCESS)

# The command line as users and scripts meet it: exit codes, messages, nothing overwritten.
colorscan_test(test_cli
  SOURCES test_cli.cc
  LIBS colorscan_core
  LABELS cli)
target_compile_definitions(test_cli PRIVATE COLORSCAN_CLI="$<TARGET_FILE:colorscan-cli>")
add_dependencies(test_cli colorscan-cli)
# Scans a small project once in its fixture, merges it without its ground truth, then checks it.
colorscan_test(test_merge_end_to_end SOURCES test_merge_end_to_end.cc LIBS colorscan_app LABELS app ONE_PROCESS)
target_link_libraries(test_merge_end_to_end PRIVATE nlohmann_json::nlohmann_json)
# `colorscan-cli merge` on bad input: exit codes and messages.
colorscan_test(test_merge_cli SOURCES test_merge_cli.cc LIBS colorscan_core LABELS cli)
target_compile_definitions(test_merge_cli PRIVATE COLORSCAN_CLI="$<TARGET_FILE:colorscan-cli>")
add_dependencies(test_merge_cli colorscan-cli)
