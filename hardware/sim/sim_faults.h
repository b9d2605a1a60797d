#pragma once
// Faults the simulated rig can be told to have (docs/reliability.md, "Faults injected"), so the
// scan's handling of each can be provoked from a test or the command line:
//
//   --rig sim:faults=KIND@FRAME[/STEP][xCOUNT],...      (also sim:ideal:faults=...)
//
// A fault fires once, at the first device call of its kind in frame FRAME (the object's
// placement, 0-based) at a laser step >= STEP; COUNT says how many times in a row (pictures that
// time out, failed reopenings of a vanished camera, steps the stepper misses).
//   frame_timeout   no picture within the timeout            (hw::CameraTimeoutError)
//   incomplete      a picture arrives with packets missing    (hw::CameraTimeoutError)
//   camera_lost     the camera vanishes; it answers again after COUNT - 1 failed reopenings
//   missed_steps    the stepper loses COUNT steps; found when it is homed after the sweep
//   filter_stuck    the filter does not reach its closed position
//   gpio_error      writing the laser's enable line fails
//   pipeline_error  the camera hands over a picture of the wrong size: the frame pipeline throws
// Also sim:laser_log=PATH: every switch of the laser appended to PATH as "on" or "off" lines
// (the GUI's signal test reads it from outside the process).
// And sim:watchdog_ms=N (100 to 600000): the laser watchdog's timeout instead of the rig's
// safety.watchdog_ms, for runs under a sanitizer (docs/reliability.md, "Sanitizers").

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "hardware/devices.h"

namespace colorscan::hw::sim {

class SimWorld;

enum class FaultKind { kFrameTimeout, kIncomplete, kCameraLost, kMissedSteps, kFilterStuck, kGpioError, kPipelineError };

struct SimFault {
  FaultKind kind = FaultKind::kFrameTimeout;
  int frame = 0;
  int step = 0;
  int count = 1;
};

// A "sim" rig spec split into the rig's name (sim, sim:ideal) and its one-off options.
struct SimRigSpec {
  std::string base;  // sim or sim:ideal, with its object if not the figurine (sim:pebble)
  std::vector<SimFault> faults;
  std::string laser_log;
  std::optional<int> watchdog_ms;  // else the rig's safety.watchdog_ms
};

// Throws core::InputError naming the bad part of the spec.
SimRigSpec ParseSimRigSpec(const std::string& spec);

// What the sim devices ask before acting; thread-safe. Each method throws the fault's error
// when one fires (after counting it), else returns.
class FaultInjector {
 public:
  FaultInjector(std::shared_ptr<SimWorld> world, std::vector<SimFault> faults);

  void BeforeGrab(const std::string& camera_id);
  // True when this laser picture must be handed over at the wrong size.
  bool WrongSizePicture();
  void BeforeReopenCamera();
  // The step the motor really reaches when `step` is commanded.
  int StepReached(int step);
  // After a sweep: throws core::RuntimeError naming the steps missed, then is homed again.
  void CheckHome(int commanded_step);
  void BeforeFilterMove(Filter::Position position);
  void BeforeLaserSwitch(bool on);

 private:
  // The fault of `kind` due now (frame and step reached, not yet spent), or null.
  SimFault* Due(FaultKind kind);

  std::shared_ptr<SimWorld> world_;
  std::mutex mutex_;
  std::vector<SimFault> faults_;  // count is decremented as the fault fires
  int steps_lost_ = 0;
  int reopen_failures_left_ = 0;
};

}  // namespace colorscan::hw::sim
