# hardware: device interfaces and backends. Links core (and device libraries); never Qt.
find_package(OpenMP REQUIRED COMPONENTS CXX)
# Real devices: Aravis (GigE Vision / USB3 Vision cameras) and libgpiod 1.6 (GPIO lines).
find_package(PkgConfig REQUIRED)
pkg_check_modules(ARAVIS REQUIRED IMPORTED_TARGET aravis-0.8)
pkg_check_modules(GPIOD REQUIRED IMPORTED_TARGET libgpiod)

# The default simulated rig, compiled in from its documented JSON.
set(SIM_DEFAULT_RIG_INC ${CMAKE_CURRENT_BINARY_DIR}/generated/sim_default_rig.inc)
add_custom_command(
  OUTPUT ${SIM_DEFAULT_RIG_INC}
  COMMAND ${CMAKE_COMMAND} -DIN=${COLORSCAN_RESOURCE_DIR}/rigs/sim-default.json -DOUT=${SIM_DEFAULT_RIG_INC}
          -P ${COLORSCAN_SOURCE_ROOT}/cmake/embed_text.cmake
  DEPENDS ${COLORSCAN_RESOURCE_DIR}/rigs/sim-default.json ${COLORSCAN_SOURCE_ROOT}/cmake/embed_text.cmake
  COMMENT "Embedding resources/rigs/sim-default.json")

colorscan_library(colorscan_hardware
  rig.cc
  rig_config.cc
  rig_builder.cc
  aravis/aravis_camera.cc
  aravis/aravis_discovery.cc
  aravis/fake_gv_camera.cc
  gpio/gpio_filter.cc
  gpio/gpio_laser.cc
  gpio/gpio_stepper.cc
  gpio/libgpiod_lines.cc
  gpio/stepper_ramp.cc
  safety/alignment_mode.cc
  safety/laser_watchdog.cc
  sim/builtin_objects.cc
  sim/builtin_artifacts.cc
  sim/builtin_objects_hard.cc
  sim/line_truth.cc
  sim/ray_scene.cc
  sim/sim_devices.cc
  sim/sim_faults.cc
  sim/speckle.cc
  sim/sim_renderer.cc
  sim/sim_gloss.cc
  sim/sim_rig_config.cc
  sim/sim_targets.cc
  sim/sim_world.cc
  sim/sim_color_chart.cc
  sim/sim_color_response.cc
  ${SIM_DEFAULT_RIG_INC})
target_include_directories(colorscan_hardware PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(colorscan_hardware
  PUBLIC colorscan_core
  PRIVATE embree OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json)
# Aravis and libgpiod stay private: their headers are included only from .cc files.
target_link_libraries(colorscan_hardware PRIVATE PkgConfig::ARAVIS PkgConfig::GPIOD)

# A GigE Vision camera on loopback (libaravis's fake camera), for trying and testing the rig.
add_executable(colorscan-fake-camera aravis/fake_camera_main.cc)
target_link_libraries(colorscan-fake-camera PRIVATE colorscan_hardware)
colorscan_warnings(colorscan-fake-camera)
install(TARGETS colorscan-fake-camera RUNTIME DESTINATION bin)
# Every rig's device actions in the session log; the device libraries' versions (support bundle).
target_sources(colorscan_hardware PRIVATE logging_devices.cc library_versions.cc)
# Planar calibration boards in the simulated rig (issue 3).
target_sources(colorscan_hardware PRIVATE sim/sim_planar_target.cc)
# The simulated turntable (issues 3 and 5: its axis calibrated, its angles seeding the merge).
target_sources(colorscan_hardware PRIVATE sim/sim_turntable.cc)
