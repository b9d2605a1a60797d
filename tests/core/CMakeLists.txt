colorscan_test(test_core
  SOURCES
    test_calibration_file.cc
    test_camera_model.cc
    test_color_mapping.cc
    test_laser_line.cc
    test_mesh_distance.cc
    test_ply.cc
    test_triangulate.cc
  LIBS colorscan_core
  LABELS core)
# Registration and fusion on synthetic views of the simulator's figurine (known transforms).
colorscan_test(test_registration
  SOURCES test_registration.cc test_fusion.cc
  LIBS colorscan_hardware colorscan_core
  LABELS core)
