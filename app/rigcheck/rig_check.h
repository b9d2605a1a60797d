#pragma once
// `rig check`: after the rig config has been validated (OpenRig), exercise each device once and
// report what happened: a picture from the camera, the filter closed and opened, the stepper
// across the sweep and back (homing first where it has a switch), and, only with explicit
// confirmation, the laser on for one laser picture.

#include <string>
#include <vector>

#include "core/common/progress.h"
#include "hardware/rig.h"

namespace colorscan::app {

struct RigCheckOptions {
  bool laser_confirmed = false;  // without it the laser is not turned on
};

struct DeviceCheck {
  std::string device;  // "camera", "filter", "stepper", "laser"
  enum class Status { kOk, kFailed, kSkipped } status = Status::kSkipped;
  std::string message;  // what was seen, or what failed
};

// Never throws for a device failure: each is reported in its DeviceCheck. The laser is off
// when it returns.
std::vector<DeviceCheck> CheckRig(hw::Rig& rig, const RigCheckOptions& options, core::Progress& progress);

}  // namespace colorscan::app
