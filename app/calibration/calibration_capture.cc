#include "app/calibration/calibration_capture.h"

#include <algorithm>

#include "core/calibration/target_laser_line.h"
#include "hardware/laser_off_guard.h"

namespace colorscan::app {
hw::Picture CaptureTargetPicture(hw::Rig& rig, std::chrono::milliseconds timeout) {
  rig.laser->SetOn(false);
  rig.filter->MoveTo(hw::Filter::Position::kOpen);
  return rig.camera->Grab(timeout);
}

std::vector<core::TargetLaserPoints> SweepOverTarget(hw::Rig& rig, const core::Calibration& camera,
                                                     const core::TwoPlaneTarget& target, const TargetPose& pose,
                                                     const LaserSweepOptions& options, core::Progress& progress,
                                                     bool* cancelled) {
  hw::LaserOffGuard off(*rig.laser);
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
      hw::LaserOffGuard off_after_picture(*rig.laser);
      picture = rig.camera->Grab(options.grab_timeout);
    }
    const auto samples = core::ExtractTargetLaserLine(picture.image, picture.format, options.line);
    steps.push_back(core::LaserPointsOnTarget(camera, pose.world_from_target, target, step, samples, options.planes));
    steps.back().placement = pose.placement;
    progress.Report("laser sweep over the target", std::size_t(i + 1), std::size_t(total));
  }
  rig.filter->MoveTo(hw::Filter::Position::kOpen);
  return steps;
}

}  // namespace colorscan::app
