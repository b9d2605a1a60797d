colorscan_test(test_core
  SOURCES
    test_calibration_file.cc
    test_calibration_math.cc
    test_microstep_model.cc
    test_camera_model.cc
    test_color_mapping.cc
    test_color_correction.cc
    test_frame_geometry.cc
    test_frame_pipeline.cc
    test_laser_exposure.cc
    test_laser_line.cc
    test_laser_line_reference.cc
    test_laser_albedo.cc
    test_laser_line_smoothing.cc
    test_line_triangulator.cc
    test_mesh_distance.cc
    test_ply.cc
    test_triangulate.cc
    test_formats.cc
    test_bad_model_files.cc
    test_atomic_writer.cc
    test_model_frame.cc
    test_evenly_spaced.cc
  LIBS colorscan_core
  LABELS core)
# Inputs the fuzzers found (tests/core/fuzz_regressions/) are replayed by test_bad_model_files.
target_compile_definitions(test_core PRIVATE COLORSCAN_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
# Registration and fusion on synthetic views of the simulator's figurine (known transforms).
colorscan_test(test_registration
  SOURCES test_registration.cc test_fusion.cc test_sparse_tsdf.cc test_mesh_topology.cc test_self_depth_noise.cc
          test_support_removal.cc
  LIBS colorscan_hardware colorscan_core
  LABELS core)
# ICP's chromaticity term on a painted plane whose sliding geometry cannot see (known motion).
colorscan_test(test_registration_chromaticity SOURCES test_registration_chromaticity.cc LIBS colorscan_core LABELS core)
# The session log alone (it links only colorscan_log), so it also builds quickly under ThreadSanitizer.
colorscan_test(test_session_log SOURCES test_session_log.cc LIBS colorscan_log LABELS core)
target_link_libraries(test_session_log PRIVATE Threads::Threads)
# The calibration check's figures (VDI/VDE 2634 part 2) and artifact files, on synthetic points.
colorscan_test(test_vdi2634 SOURCES test_vdi2634.cc LIBS colorscan_core LABELS core)
# The camera as OpenCV FileStorage YAML against cv::FileStorage itself (issue 3).
colorscan_test(test_opencv_yaml SOURCES test_opencv_yaml.cc LIBS colorscan_core opencv_core LABELS core)
# The turntable axis fit on synthetic views with a known axis, and its calibration-file block.
colorscan_test(test_turntable_axis SOURCES test_turntable_axis.cc LIBS colorscan_core LABELS core)
# Fusion's projection onto robust local planes, on noisy planes and spheres (known answers).
colorscan_test(test_surface_projection SOURCES test_surface_projection.cc LIBS colorscan_core LABELS core)
