#include "app/calibration/calibration_capture.h"

#include <algorithm>

#include "core/calibration/target_laser_line.h"

namespace colorscan::app {
namespace {

// Turns the laser off when the scope ends, whichever way it ends.
class LaserOff {
 public:
  explicit LaserOff(hw::Laser& laser) : laser_(laser) {}
  ~LaserOff() {
    try {
      laser_.SetOn(false);
    } catch (...) {
      // Nothing more can be done from a destructor; the hardware watchdog is the last guard.
    }
  }
  LaserOff(const LaserOff&) = delete;
  LaserOff& operator=(const LaserOff&) = delete;

 private:
  hw::Laser& laser_;
};

}  // namespace

hw::Picture CaptureTargetPicture(hw::Rig& rig, std::chrono::milliseconds timeout) {
  rig.laser->SetOn(false);
  rig.filter->MoveTo(hw::Filter::Position::kOpen);
  return rig.camera->Grab(timeout);
}

std::vector<core::TargetLaserPoints> SweepOverTarget(hw::Rig& rig, const core::Calibration& camera,
                                                     const core::TwoPlaneTarget& target,
                                                     const LaserSweepOptions& options, core::Progress& progress,
                                                     bool* cancelled) {
  LaserOff off(*rig.laser);
  *cancelled = false;
  std::vector<core::TargetLaserPoints> steps;
  rig.laser->SetOn(false);
  rig.filter->MoveTo(hw::Filter::Position::kClosed);
  const int stride = std::max(1, options.step_stride);
  const int total = (rig.sweep.step_count + stride - 1) / stride;
  for (int i = 0; i < total; ++i) {
    if (progress.IsCancelRequested()) {
      *cancelled = true;
      break;
    }
    const int step = rig.sweep.first_step + i * stride;
    rig.laser_stepper->MoveTo(step);
    hw::Picture picture;
    {
      rig.laser->SetOn(true);
      LaserOff off_after_picture(*rig.laser);
      picture = rig.camera->Grab(options.grab_timeout);
    }
    const auto samples = core::ExtractTargetLaserLine(picture.image, picture.format, options.line);
    steps.push_back(core::LaserPointsOnTarget(camera, target, step, samples, options.planes));
    progress.Report("laser sweep over the target", std::size_t(i + 1), std::size_t(total));
  }
  rig.filter->MoveTo(hw::Filter::Position::kOpen);
  return steps;
}

}  // namespace colorscan::app
