colorscan_test(test_core
  SOURCES
    test_calibration_file.cc
    test_calibration_math.cc
    test_camera_model.cc
    test_color_mapping.cc
    test_laser_line.cc
    test_mesh_distance.cc
    test_ply.cc
    test_triangulate.cc
  LIBS colorscan_core
  LABELS core)
