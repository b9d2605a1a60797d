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
colorscan_test(test_project_versions SOURCES test_project_versions.cc LIBS colorscan_app LABELS app)
# Raw pictures kept, reprocessed with another calibration, against the ground truth.
colorscan_test(test_reprocess SOURCES test_reprocess.cc LIBS colorscan_app LABELS app ONE_PROCESS)
# A real colorscan-cli scan killed with SIGKILL mid-scan, then resumed.
colorscan_test(test_kill_resume SOURCES test_kill_resume.cc LIBS colorscan_app LABELS cli ONE_PROCESS)
target_compile_definitions(test_kill_resume PRIVATE COLORSCAN_CLI="$<TARGET_FILE:colorscan-cli>")
add_dependencies(test_kill_resume colorscan-cli)
colorscan_test(test_cli_formats SOURCES test_cli_formats.cc LIBS colorscan_core LABELS cli)
target_compile_definitions(test_cli_formats PRIVATE COLORSCAN_CLI="$<TARGET_FILE:colorscan-cli>")
add_dependencies(test_cli_formats colorscan-cli)
