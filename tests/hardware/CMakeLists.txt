colorscan_test(test_hardware
  SOURCES
    test_line_accuracy.cc
    test_sim_geometry.cc
    test_sim_rig.cc
    test_speckle.cc
  LIBS colorscan_hardware colorscan_core
  LABELS hardware)
