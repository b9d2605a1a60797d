#include "hardware/logging_devices.h"

#include <exception>
#include <memory>
#include <string>
#include <utility>

#include "core/log/session_log.h"

namespace colorscan::hw {
namespace {

namespace log = core::log;

// Runs `action`; a device error is logged with the device's name, then propagates unchanged.
template <typename Action>
auto Logged(const std::string& what, Action&& action) -> decltype(action()) {
  try {
    return action();
  } catch (const CameraTimeoutError& e) {
    log::Warn(what + " failed (retryable): " + e.what());
    throw;
  } catch (const std::exception& e) {
    log::Error(what + " failed: " + e.what());
    throw;
  }
}

class LoggingCamera final : public Camera {
 public:
  explicit LoggingCamera(std::unique_ptr<Camera> camera) : camera_(std::move(camera)) {}
  std::string Id() const override { return camera_->Id(); }
  int WidthPx() const override { return camera_->WidthPx(); }
  int HeightPx() const override { return camera_->HeightPx(); }
  double ExposureUs() const override { return camera_->ExposureUs(); }
  void SetExposureUs(double exposure_us) override {
    Logged("camera: set exposure", [&] { camera_->SetExposureUs(exposure_us); });
    log::Info("camera: exposure " + std::to_string(exposure_us) + " us");
  }
  Picture Grab(std::chrono::milliseconds timeout) override {
    Picture picture = Logged("camera: grab", [&] { return camera_->Grab(timeout); });
    log::Debug("camera: picture " + std::to_string(picture.frame_id) + " " + std::to_string(picture.image.width) +
               "x" + std::to_string(picture.image.height));
    return picture;
  }

 private:
  std::unique_ptr<Camera> camera_;
};

// Logs changes only: the scan turns an off laser off again on every way out of a scope.
class LoggingLaser final : public Laser {
 public:
  explicit LoggingLaser(std::unique_ptr<Laser> laser) : laser_(std::move(laser)) {}
  void SetOn(bool on) override {
    bool was_on = !on;  // unknown: log the request
    try {
      was_on = laser_->IsOn();
    } catch (...) {
      // SetOn is tried all the same: turning the laser off must never wait on a query.
    }
    Logged(on ? "laser: on" : "laser: off", [&] { laser_->SetOn(on); });
    if (on != was_on) log::Info(on ? "laser on" : "laser off");
  }
  bool IsOn() const override { return laser_->IsOn(); }

 private:
  std::unique_ptr<Laser> laser_;
};

class LoggingFilter final : public Filter {
 public:
  explicit LoggingFilter(std::unique_ptr<Filter> filter) : filter_(std::move(filter)) {}
  void MoveTo(Position position) override {
    const char* name = position == Position::kOpen ? "open" : "closed";
    Logged(std::string("filter: move to ") + name, [&] { filter_->MoveTo(position); });
    log::Debug(std::string("filter ") + name);
  }
  Position CurrentPosition() const override { return filter_->CurrentPosition(); }

 private:
  std::unique_ptr<Filter> filter_;
};

class LoggingStepper final : public Stepper {
 public:
  explicit LoggingStepper(std::unique_ptr<Stepper> stepper) : stepper_(std::move(stepper)) {}
  void MoveTo(int step) override {
    Logged("stepper: move to step " + std::to_string(step), [&] { stepper_->MoveTo(step); });
    log::Debug("stepper at step " + std::to_string(step));
  }
  int CurrentStep() const override { return stepper_->CurrentStep(); }

 private:
  std::unique_ptr<Stepper> stepper_;
};

class LoggingPositioner final : public ObjectPositioner {
 public:
  explicit LoggingPositioner(std::unique_ptr<ObjectPositioner> positioner) : positioner_(std::move(positioner)) {}
  void PlaceForFrame(int frame_index) override {
    Logged("object positioner: frame " + std::to_string(frame_index), [&] { positioner_->PlaceForFrame(frame_index); });
    log::Info("object placed for frame " + std::to_string(frame_index));
  }
  std::optional<int> TurntableStep() const override { return positioner_->TurntableStep(); }
  int TurntableStepsPerFrame() const override { return positioner_->TurntableStepsPerFrame(); }
  bool TurnTo(int step) override {
    const bool turned = Logged("turntable: to step " + std::to_string(step), [&] { return positioner_->TurnTo(step); });
    if (turned) log::Info("turntable at step " + std::to_string(step));
    return turned;
  }

 private:
  std::unique_ptr<ObjectPositioner> positioner_;
};

template <typename Wrapper, typename Device>
void Wrap(std::unique_ptr<Device>& device) {
  if (device) device = std::make_unique<Wrapper>(std::move(device));
}

}  // namespace

void LogRigActions(Rig& rig) {
  Wrap<LoggingCamera>(rig.camera);
  Wrap<LoggingLaser>(rig.laser);
  Wrap<LoggingFilter>(rig.filter);
  Wrap<LoggingStepper>(rig.laser_stepper);
  Wrap<LoggingPositioner>(rig.positioner);
  if (rig.reopen_camera)
    rig.reopen_camera = [reopen = std::move(rig.reopen_camera)]() -> std::unique_ptr<Camera> {
      log::Warn("camera: reconnecting");
      auto camera = Logged("camera: reconnect", [&] { return reopen(); });
      log::Info("camera reconnected: " + camera->Id());
      return std::make_unique<LoggingCamera>(std::move(camera));
    };
  std::string devices;
  if (rig.camera)
    devices += " camera " + rig.camera->Id() + " " + std::to_string(rig.camera->WidthPx()) + "x" +
               std::to_string(rig.camera->HeightPx()) + ";";
  for (const auto& [present, name] : {std::pair{bool(rig.laser), " laser;"}, std::pair{bool(rig.filter), " filter;"},
                                      std::pair{bool(rig.laser_stepper), " stepper;"}})
    if (present) devices += name;
  log::Info("rig " + rig.name + " opened:" + devices + " sweep of " + std::to_string(rig.sweep.step_count) +
            " steps from " + std::to_string(rig.sweep.first_step));
}

}  // namespace colorscan::hw
