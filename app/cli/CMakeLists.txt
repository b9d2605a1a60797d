find_package(CLI11 REQUIRED)
add_executable(colorscan-cli
  main.cc
  calibrate_command.cc
  calibrate_color_command.cc
  opencv_yaml_command.cc
  planar_calibrate.cc
  demo_command.cc
  export_command.cc
  devices_command.cc
  capture_command.cc
  rig_check_command.cc
  info_command.cc
  reprocess_command.cc
  merge_command.cc
  scan_command.cc
  session_log_cli.cc
  support_bundle_command.cc
  terminal_progress.cc)
target_link_libraries(colorscan-cli PRIVATE colorscan_app CLI11::CLI11)
colorscan_warnings(colorscan-cli)
install(TARGETS colorscan-cli RUNTIME DESTINATION bin)
# `colorscan-cli check` (the calibration check on an artifact, docs/calibration.md).
target_sources(colorscan-cli PRIVATE check_command.cc)
# `colorscan-cli calibrate turntable` (issue 3 item 8, docs/calibration.md).
target_sources(colorscan-cli PRIVATE calibrate_turntable_command.cc)
