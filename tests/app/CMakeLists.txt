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
# Calibration on the simulated rig: targets, detection, camera and laser, both wizards.
colorscan_test(test_calibration_sim SOURCES test_calibration_sim.cc LIBS colorscan_app LABELS app ONE_PROCESS)
colorscan_test(test_calibrate_cli SOURCES test_calibrate_cli.cc LIBS colorscan_app opencv_imgcodecs opencv_imgproc opencv_core LABELS cli)
target_compile_definitions(test_calibrate_cli PRIVATE COLORSCAN_CLI="$<TARGET_FILE:colorscan-cli>")
add_dependencies(test_calibrate_cli colorscan-cli)
