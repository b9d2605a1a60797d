# hardware: device interfaces and backends. Links core (and device libraries); never Qt.
find_package(OpenMP REQUIRED COMPONENTS CXX)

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
  sim/builtin_objects.cc
  sim/ray_scene.cc
  sim/sim_devices.cc
  sim/sim_renderer.cc
  sim/sim_rig_config.cc
  sim/sim_targets.cc
  sim/sim_world.cc
  ${SIM_DEFAULT_RIG_INC})
target_include_directories(colorscan_hardware PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(colorscan_hardware
  PUBLIC colorscan_core
  PRIVATE embree OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json)
