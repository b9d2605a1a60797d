#pragma once
// A rig: the devices of one scanner and the sweep they make. OpenRig() builds one from a
// --rig argument (docs CLI.md): "sim", "sim:ideal" or a rig JSON file; a simulated rig may
// carry injected faults ("sim:faults=...", hardware/sim/sim_faults.h).

#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "core/calibration/calibration.h"
#include "core/evaluation/artifact.h"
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
  // Real rigs (rig_config.h): how long a picture may take, how long the controlling thread may
  // go without kicking the laser watchdog, and the interlock the watchdog watches (empty: none).
  // A device a rig lacks (a camera-only rig for capture) is null.
  std::chrono::milliseconds grab_timeout{2000};
  std::chrono::milliseconds watchdog_timeout{2000};
  std::function<bool()> interlock_closed;
  // Opens the camera again after its control was lost (cable re-plugged, camera restarted);
  // empty where that is not possible (simulated rigs). Throws like the first opening.
  std::function<std::unique_ptr<Camera>()> reopen_camera;
  // Homes the laser stepper again and throws core::RuntimeError naming the steps it missed
  // since it was last homed (an open-loop stepper cannot tell otherwise); empty where the
  // stepper has no home switch. The scan calls it after each sweep, before saving the frame.
  std::function<void()> check_stepper_home;
  // The rig's acceptance limits for the calibration check (VDI/VDE 2634 part 2's maximum
  // permissible errors, from its datasheet: the rig file's "check_limits"); unset: none stated.
  core::ArtifactMpe check_limits;
  // Set for simulated rigs only: the world behind the devices, for ground truth. Processing
  // code never reads it.
  std::shared_ptr<sim::SimWorld> simulation;
};

struct RigOptions {
  std::string object_path;  // sim only: a mesh (PLY/OBJ) instead of the built-in object
  unsigned seed = 1;        // sim only: noise and object placement
};

// Also "aravis:ID_OR_ADDRESS": a rig of that one camera (software trigger, BayerRG8) and no
// other device, and rig files naming real backends (rig_config.h), opened through libgpiod.
// Throws core::InputError naming the bad argument, file or field.
Rig OpenRig(const std::string& rig_spec, const RigOptions& options = {});

// The spec a project records: without a simulated rig's one-off options (injected faults, the
// laser log), so `scan --resume` carries on with the rig and not into the same fault again.
std::string PersistentRigSpec(const std::string& rig_spec);

}  // namespace colorscan::hw
