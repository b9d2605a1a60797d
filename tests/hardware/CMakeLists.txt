colorscan_test(test_hardware
  SOURCES
    test_line_accuracy.cc
    test_sim_geometry.cc
    test_sim_rig.cc
    test_sim_effects.cc
    test_speckle.cc
    test_sim_gloss.cc
    test_check_limits.cc
    test_line_error_budget.cc
    line_error_budget.cc
  LIBS colorscan_hardware colorscan_core
  LABELS hardware)

# The GPIO backend's logic behind the line seam, and the real rig config.
colorscan_test(test_gpio
  SOURCES
    test_gpio.cc
    test_rig_config.cc
  LIBS colorscan_hardware colorscan_core
  LABELS hardware)
target_compile_definitions(test_gpio PRIVATE COLORSCAN_RESOURCE_DIR="${COLORSCAN_RESOURCE_DIR}")

# Laser safety on every failure path of the scan sequence (simulated rig, observed devices).
colorscan_test(test_laser_safety SOURCES test_laser_safety.cc LIBS colorscan_app LABELS hardware ONE_PROCESS)

# The Aravis backend against a GigE Vision camera on loopback (colorscan-fake-camera), which
# the fixture starts and stops. One camera per UDP port 3956: these tests never run in parallel.
colorscan_test(test_aravis_camera SOURCES test_aravis_camera.cc LIBS colorscan_hardware colorscan_core
               LABELS hardware ONE_PROCESS)
target_compile_definitions(test_aravis_camera PRIVATE COLORSCAN_FAKE_CAMERA="$<TARGET_FILE:colorscan-fake-camera>")
add_dependencies(test_aravis_camera colorscan-fake-camera)
set_tests_properties(test_aravis_camera PROPERTIES RESOURCE_LOCK gige_vision_port_3956)
colorscan_test_timeout(180 test_aravis_camera)

# Faults injected into the simulated rig and at the GPIO line seam (docs/reliability.md).
colorscan_test(test_device_faults SOURCES test_sim_faults.cc test_gpio_faults.cc LIBS colorscan_app LABELS hardware)

# The laser watchdog on its own: trips, is seen tripped before the laser goes off, stays tripped.
colorscan_test(test_laser_watchdog SOURCES test_laser_watchdog.cc LIBS colorscan_hardware colorscan_core LABELS hardware)

# The line extractor's albedo division (rule 10) on a painted plate on sim:ideal (known plane).
colorscan_test(test_line_albedo SOURCES test_line_albedo.cc LIBS colorscan_hardware colorscan_core LABELS hardware)
