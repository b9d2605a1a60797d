# app: the workflows, as a plain C++ library without Qt, and the entry points.
colorscan_library(colorscan_app
  calibration/calibration_capture.cc
  calibration/calibration_report.cc
  calibration/camera_wizard.cc
  calibration/filter_shift.cc
  calibration/color_calibration.cc
  calibration/color_wizard.cc
  calibration/laser_wizard.cc
  calibration/sim_calibration.cc
  calibration/sim_target_views.cc
  project/project.cc
  project/raw_frame_file.cc
  project/recovery.cc
  project/reprocess.cc
  scan/scan_session.cc
  capture/capture_session.cc
  rigcheck/rig_check.cc
  demo/demo.cc
  evaluation/ground_truth.cc)
target_link_libraries(colorscan_app PUBLIC colorscan_hardware colorscan_core PRIVATE nlohmann_json::nlohmann_json)

add_subdirectory(cli)
if(COLORSCAN_BUILD_GUI)
  add_subdirectory(gui)
endif()
# The merge job and its evaluation (issue 5).
target_sources(colorscan_app PRIVATE merge/merge_accuracy.cc merge/merge_job.cc)
target_sources(colorscan_app PRIVATE merge/mesh_accuracy.cc)
target_sources(colorscan_app PRIVATE merge/manual_alignment.cc)  # placing a frame by hand (issue 7)
# The merge's evaluation (app/merge/merge_accuracy.cc) runs its nearest-point queries in parallel.
find_package(OpenMP REQUIRED COMPONENTS CXX)
target_link_libraries(colorscan_app PRIVATE OpenMP::OpenMP_CXX)
# `colorscan-cli support-bundle` (docs/reliability.md).
target_sources(colorscan_app PRIVATE support/support_bundle.cc)
set_source_files_properties(support/support_bundle.cc PROPERTIES COMPILE_DEFINITIONS COLORSCAN_VERSION="${PROJECT_VERSION}")
# Laser exposure control in a scan (issue 4).
target_sources(colorscan_app PRIVATE scan/laser_exposure_control.cc)
# The calibration check on a sphere bar or a flat plate (VDI/VDE 2634 part 2, issue 3 item 9).
target_sources(colorscan_app PRIVATE calibration/artifact_check.cc)
# Camera calibration on a planar board on the simulated rig (issue 3).
target_sources(colorscan_app PRIVATE calibration/sim_planar_views.cc)
# The turntable: its axis calibrated, its angles seeding the merge (issues 3 and 5).
target_sources(colorscan_app PRIVATE calibration/turntable_calibration.cc merge/turntable_project_seed.cc)
