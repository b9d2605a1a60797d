#pragma once
// A rig: the devices of one scanner and the sweep they make. OpenRig() builds one from a
// --rig argument (docs CLI.md): "sim", "sim:ideal" or a rig JSON file.

#include <memory>
#include <optional>
#include <string>

#include "core/calibration/calibration.h"
#include "hardware/devices.h"

namespace colorscan::hw {

namespace sim {
class SimWorld;
}

// The laser sweep of one frame: stepper steps first_step, first_step + 1, ...
struct SweepPlan {
  int first_step = 0;
  int step_count = 0;
};

struct Rig {
  std::string name;
  std::unique_ptr<Camera> camera;
  std::unique_ptr<Laser> laser;
  std::unique_ptr<Filter> filter;
  std::unique_ptr<Stepper> laser_stepper;
  std::unique_ptr<ObjectPositioner> positioner;
  SweepPlan sweep;
  // Set for simulated rigs only: the world behind the devices, for ground truth. Processing
  // code never reads it.
  std::shared_ptr<sim::SimWorld> simulation;
};

struct RigOptions {
  std::string object_path;  // sim only: a mesh (PLY/OBJ) instead of the built-in object
  unsigned seed = 1;        // sim only: noise and object placement
};

// Throws core::InputError naming the bad argument, file or field.
Rig OpenRig(const std::string& rig_spec, const RigOptions& options = {});

}  // namespace colorscan::hw
