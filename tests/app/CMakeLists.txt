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

# A whole scan whose pictures travel from the simulated rig through a GigE Vision camera on
# loopback (libaravis's fake-camera API) and the real Aravis backend. Port 3956: never parallel.
colorscan_test(test_aravis_scan SOURCES test_aravis_scan.cc LIBS colorscan_app LABELS app ONE_PROCESS)
set_tests_properties(test_aravis_scan PROPERTIES RESOURCE_LOCK gige_vision_port_3956)
colorscan_test_timeout(300 test_aravis_scan)

# The hardware commands (devices, capture, rig check) with a GigE Vision camera on loopback,
# and the signal path of a scan. Port 3956: never parallel with the other camera tests.
colorscan_test(test_cli_hardware SOURCES test_cli_hardware.cc LIBS colorscan_core LABELS cli ONE_PROCESS)
target_compile_definitions(test_cli_hardware PRIVATE COLORSCAN_CLI="$<TARGET_FILE:colorscan-cli>"
                           COLORSCAN_FAKE_CAMERA="$<TARGET_FILE:colorscan-fake-camera>"
                           COLORSCAN_RESOURCE_DIR="${COLORSCAN_RESOURCE_DIR}")
add_dependencies(test_cli_hardware colorscan-cli colorscan-fake-camera)
set_tests_properties(test_cli_hardware PROPERTIES RESOURCE_LOCK gige_vision_port_3956)
colorscan_test_timeout(300 test_cli_hardware)
# Calibration on the simulated rig: targets, detection, camera and laser, both wizards.
colorscan_test(test_calibration_sim SOURCES test_calibration_sim.cc LIBS colorscan_app LABELS app ONE_PROCESS)
colorscan_test(test_calibration_ideal SOURCES test_calibration_ideal.cc LIBS colorscan_app LABELS app ONE_PROCESS)
colorscan_test(test_calibrate_cli SOURCES test_calibrate_cli.cc LIBS colorscan_app opencv_imgcodecs opencv_imgproc opencv_core LABELS cli)
target_compile_definitions(test_calibrate_cli PRIVATE COLORSCAN_CLI="$<TARGET_FILE:colorscan-cli>")
add_dependencies(test_calibrate_cli colorscan-cli)
# `calibrate turntable` through colorscan-cli on sim:turntable: the axis against ground_truth/turntable.json, bad input.
colorscan_test(test_calibrate_turntable_cli SOURCES test_calibrate_turntable_cli.cc LIBS colorscan_hardware colorscan_core LABELS cli)
target_link_libraries(test_calibrate_turntable_cli PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(test_calibrate_turntable_cli PRIVATE COLORSCAN_CLI="$<TARGET_FILE:colorscan-cli>")
add_dependencies(test_calibrate_turntable_cli colorscan-cli)
# Scans a small project once in its fixture, merges it without its ground truth, then checks it.
colorscan_test(test_merge_end_to_end SOURCES test_merge_end_to_end.cc LIBS colorscan_app LABELS app ONE_PROCESS)
target_link_libraries(test_merge_end_to_end PRIVATE nlohmann_json::nlohmann_json)
# The merge's mesh on a small scanned project: holes, seams and topology against the truth and Open3D.
colorscan_test(test_merge_mesh SOURCES test_merge_mesh.cc LIBS colorscan_app LABELS app ONE_PROCESS)
# `colorscan-cli merge` on bad input: exit codes and messages.
colorscan_test(test_merge_cli SOURCES test_merge_cli.cc LIBS colorscan_core LABELS cli)
target_compile_definitions(test_merge_cli PRIVATE COLORSCAN_CLI="$<TARGET_FILE:colorscan-cli>")
add_dependencies(test_merge_cli colorscan-cli)

# Every injected fault in a two-frame scan: clean failure or recovery, then resume
# (docs/reliability.md); and the same through colorscan-cli, with a full disk (RLIMIT_FSIZE).
colorscan_test(test_scan_faults SOURCES test_scan_faults.cc LIBS colorscan_app LABELS app)
colorscan_test(test_cli_faults SOURCES test_cli_faults.cc LIBS colorscan_app LABELS cli)
target_compile_definitions(test_cli_faults PRIVATE COLORSCAN_CLI="$<TARGET_FILE:colorscan-cli>")
add_dependencies(test_cli_faults colorscan-cli)
# The laser's ways out of capture and rig check, normal and faulty (docs/reliability.md).
colorscan_test(test_laser_exits SOURCES test_laser_exits.cc LIBS colorscan_app LABELS app)
# The soak test (docs/reliability.md): 120 frames scanned, merged in batches, saved, reopened;
# memory and open files stay flat. Label soak only: `ctest --preset release` excludes it,
# `ctest --preset soak` runs it (15 minutes measured on the shared, loaded 2-core machine).
colorscan_test(test_soak SOURCES test_soak.cc LIBS colorscan_app LABELS soak ONE_PROCESS)
colorscan_test_timeout(7200 test_soak)
# The session log and `colorscan-cli support-bundle`, read back with tar (docs/reliability.md).
colorscan_test(test_support_bundle SOURCES test_support_bundle.cc LIBS colorscan_core LABELS cli ONE_PROCESS)
target_compile_definitions(test_support_bundle PRIVATE COLORSCAN_CLI="$<TARGET_FILE:colorscan-cli>")
add_dependencies(test_support_bundle colorscan-cli)
# Bad input everywhere: every command's options and the rig and calibration files, one table.
colorscan_test(test_bad_input SOURCES test_bad_input.cc LIBS colorscan_core LABELS cli ONE_PROCESS)
target_compile_definitions(test_bad_input PRIVATE COLORSCAN_CLI="$<TARGET_FILE:colorscan-cli>")
add_dependencies(test_bad_input colorscan-cli)
# Laser exposure control in a scan (issue 4): three frames on the simulated rig.
colorscan_test(test_laser_exposure_scan SOURCES test_laser_exposure_scan.cc LIBS colorscan_app LABELS app ONE_PROCESS)
# `scan --resume` keeps the line method and the laser exposure of the scan it carries on.
colorscan_test(test_resume_settings SOURCES test_resume_settings.cc LIBS colorscan_app LABELS cli)
target_compile_definitions(test_resume_settings PRIVATE COLORSCAN_CLI="$<TARGET_FILE:colorscan-cli>")
add_dependencies(test_resume_settings colorscan-cli)
# The calibration check on the simulated sphere bar and flat plate (VDI/VDE 2634 part 2).
colorscan_test(test_artifact_check SOURCES test_artifact_check.cc LIBS colorscan_app LABELS app)
colorscan_test(test_check_cli SOURCES test_check_cli.cc LIBS nlohmann_json::nlohmann_json LABELS cli)
target_compile_definitions(test_check_cli PRIVATE COLORSCAN_CLI="$<TARGET_FILE:colorscan-cli>")
add_dependencies(test_check_cli colorscan-cli)
# Planar boards and Zhang's method (issue 3): the simulated rig's truth, OpenCV's calibrateCamera
# on OpenCV's sample photographs (opencv-doc), and the OpenCV YAML files.
colorscan_test(test_planar_calibration SOURCES test_planar_calibration.cc
  LIBS colorscan_app opencv_calib3d opencv_imgcodecs opencv_core LABELS app)
# Placing a frame by hand from picked point pairs: the solve and its bad picks (issue 7).
colorscan_test(test_manual_alignment SOURCES test_manual_alignment.cc LIBS colorscan_app colorscan_core LABELS app)
target_link_libraries(test_manual_alignment PRIVATE nlohmann_json::nlohmann_json)
# Color calibration on the simulated chart: detection, the chart's figure, a scan's colors.
colorscan_test(test_color_calibration SOURCES test_color_calibration.cc LIBS colorscan_app LABELS app)
colorscan_test(test_calibrate_color_cli SOURCES test_calibrate_color_cli.cc LIBS colorscan_app LABELS cli)
target_compile_definitions(test_calibrate_color_cli PRIVATE COLORSCAN_CLI="$<TARGET_FILE:colorscan-cli>")
add_dependencies(test_calibrate_color_cli colorscan-cli)
target_link_libraries(test_color_calibration PRIVATE nlohmann_json::nlohmann_json)
colorscan_test(test_planar_cli SOURCES test_planar_cli.cc
  LIBS colorscan_app opencv_imgcodecs opencv_core LABELS cli)
target_compile_definitions(test_planar_cli PRIVATE COLORSCAN_CLI="$<TARGET_FILE:colorscan-cli>")
add_dependencies(test_planar_cli colorscan-cli)
# The color chart wizard's engine on the simulated rig: a refused capture retaken, the saved matrix.
colorscan_test(test_color_wizard SOURCES test_color_wizard.cc LIBS colorscan_app LABELS app)
# The turntable: the simulated one, its axis calibrated, a scan merged from its seeds, a wrong axis.
colorscan_test(test_turntable SOURCES test_turntable.cc LIBS colorscan_app LABELS app ONE_PROCESS)
# Support removal against the simulator's truth: a vase flipped onto its lip keeps its walls' foot.
colorscan_test(test_support_removal_sim SOURCES test_support_removal_sim.cc LIBS colorscan_app LABELS app ONE_PROCESS)
target_link_libraries(test_turntable PRIVATE nlohmann_json::nlohmann_json)
# Issue 5's model figure on `sim` with speckle: a small project merged, the model against 1.2x the speckle limit.
colorscan_test(test_merge_speckle SOURCES test_merge_speckle.cc LIBS colorscan_app LABELS app ONE_PROCESS)
target_link_libraries(test_merge_speckle PRIVATE nlohmann_json::nlohmann_json)
