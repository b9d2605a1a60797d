#include "app/rigcheck/rig_check.h"

#include <functional>
#include <optional>

#include "core/common/errors.h"
#include "hardware/laser_off_guard.h"

namespace colorscan::app {
namespace {

double MeanLevel(const core::Image8& image) {
  if (image.pixels.empty()) return 0;
  double sum = 0;
  for (std::uint8_t v : image.pixels) sum += v;
  return sum / double(image.pixels.size());
}

DeviceCheck Run(const std::string& device, const std::function<std::string()>& exercise) {
  DeviceCheck check;
  check.device = device;
  try {
    check.message = exercise();
    check.status = DeviceCheck::Status::kOk;
  } catch (const std::exception& e) {
    check.status = DeviceCheck::Status::kFailed;
    check.message = e.what();
  }
  return check;
}

DeviceCheck Skipped(const std::string& device, const std::string& why) {
  return {device, DeviceCheck::Status::kSkipped, why};
}

}  // namespace

std::vector<DeviceCheck> CheckRig(hw::Rig& rig, const RigCheckOptions& options, core::Progress& progress) {
  std::vector<DeviceCheck> checks;
  std::optional<hw::LaserOffGuard> off;  // on every way out of the check
  if (rig.laser) {
    off.emplace(*rig.laser);
    rig.laser->SetOn(false);
  }

  if (!rig.camera) checks.push_back(Skipped("camera", "the rig has none"));
  else
    checks.push_back(Run("camera", [&] {
      const hw::Picture p = rig.camera->Grab(rig.grab_timeout);
      return rig.camera->Id() + ": " + std::to_string(p.image.width) + "x" + std::to_string(p.image.height) +
             " picture, mean level " + std::to_string(int(MeanLevel(p.image) + 0.5)) + " DN, exposure " +
             std::to_string(int(p.exposure_us)) + " us";
    }));
  progress.Report("rig check", 1, 4);

  if (!rig.filter) checks.push_back(Skipped("filter", "the rig has none"));
  else
    checks.push_back(Run("filter", [&] {
      rig.filter->MoveTo(hw::Filter::Position::kClosed);
      rig.filter->MoveTo(hw::Filter::Position::kOpen);
      return std::string("closed and opened");
    }));
  progress.Report("rig check", 2, 4);

  if (!rig.laser_stepper) checks.push_back(Skipped("stepper", "the rig has none"));
  else
    checks.push_back(Run("stepper", [&] {
      const int first = rig.sweep.first_step, last = rig.sweep.first_step + std::max(0, rig.sweep.step_count - 1);
      rig.laser_stepper->MoveTo(first);
      rig.laser_stepper->MoveTo(last);
      rig.laser_stepper->MoveTo(first);
      return "moved to steps " + std::to_string(first) + ", " + std::to_string(last) + " and back, now at " +
             std::to_string(rig.laser_stepper->CurrentStep());
    }));
  progress.Report("rig check", 3, 4);

  if (!rig.laser) checks.push_back(Skipped("laser", "the rig has none"));
  else if (!options.laser_confirmed) checks.push_back(Skipped("laser", "not turned on (give --confirm-laser)"));
  else
    checks.push_back(Run("laser", [&] {
      if (rig.filter) rig.filter->MoveTo(hw::Filter::Position::kClosed);
      rig.laser->SetOn(true);
      std::string seen = "on and off";
      if (rig.camera) seen = "laser picture mean level " + std::to_string(int(MeanLevel(rig.camera->Grab(rig.grab_timeout).image) + 0.5)) + " DN";
      rig.laser->SetOn(false);
      if (rig.filter) rig.filter->MoveTo(hw::Filter::Position::kOpen);
      return seen + "; the laser is off again";
    }));
  progress.Report("rig check", 4, 4);
  return checks;
}

}  // namespace colorscan::app
