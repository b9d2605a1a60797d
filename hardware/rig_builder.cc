#include "core/common/errors.h"
#include "hardware/gpio/gpio_filter.h"
#include "hardware/gpio/gpio_laser.h"
#include "hardware/rig_config.h"

namespace colorscan::hw {
namespace {

// Between frames on a rig without a turntable: the operator turns the object.
class OperatorPositioner final : public ObjectPositioner {
 public:
  explicit OperatorPositioner(std::function<void(int)> wait) : wait_(std::move(wait)) {}
  void PlaceForFrame(int frame_index) override {
    if (wait_) wait_(frame_index);
  }

 private:
  std::function<void(int)> wait_;
};

class TurntablePositioner final : public ObjectPositioner {
 public:
  TurntablePositioner(std::unique_ptr<gpio::GpioStepper> stepper, int steps_per_frame)
      : stepper_(std::move(stepper)), steps_per_frame_(steps_per_frame) {}
  void PlaceForFrame(int frame_index) override { stepper_->MoveTo(frame_index * steps_per_frame_); }
  std::optional<int> TurntableStep() const override { return stepper_->CurrentStep(); }
  int TurntableStepsPerFrame() const override { return steps_per_frame_; }
  bool TurnTo(int step) override {
    stepper_->MoveTo(step);
    return true;
  }

 private:
  std::unique_ptr<gpio::GpioStepper> stepper_;
  int steps_per_frame_;
};

}  // namespace

Rig BuildHardwareRig(const HardwareRigConfig& config, gpio::LineProvider& lines, std::shared_ptr<gpio::Clock> clock,
                     std::function<void(int)> wait_for_operator) {
  Rig rig;
  rig.name = config.name;
  rig.grab_timeout = config.grab_timeout;
  rig.watchdog_timeout = config.watchdog_timeout;
  rig.check_limits = config.check_limits;
  // The laser first, so its line is driven off before anything else moves.
  if (config.laser_enable) {
    auto laser = std::make_unique<gpio::GpioLaser>(gpio::GpioLaserOptions{*config.laser_enable, config.laser_interlock},
                                                   lines);
    gpio::GpioLaser* raw = laser.get();
    rig.interlock_closed = [raw] { return raw->InterlockClosed(); };
    rig.laser = std::move(laser);
  }
  if (config.stepper) {
    auto stepper = std::make_unique<gpio::GpioStepper>(*config.stepper, lines, clock);
    if (stepper->has_home_switch()) rig.check_stepper_home = [raw = stepper.get()] { raw->CheckHome(); };
    rig.laser_stepper = std::move(stepper);
  }
  rig.sweep = config.sweep;
  if (config.filter) {
    const FilterConfig& fc = *config.filter;
    if (fc.mode == FilterConfig::Mode::kActuator)
      rig.filter = std::make_unique<gpio::ActuatorFilter>(fc.line, fc.settle_ms, lines, clock, fc.sensor);
    else
      rig.filter = std::make_unique<gpio::StepperFilter>(std::make_unique<gpio::GpioStepper>(fc.stepper, lines, clock),
                                                         fc.open_step, fc.closed_step);
  }
  if (config.turntable)
    rig.positioner = std::make_unique<TurntablePositioner>(
        std::make_unique<gpio::GpioStepper>(config.turntable->stepper, lines, clock), config.turntable->steps_per_frame);
  else
    rig.positioner = std::make_unique<OperatorPositioner>(std::move(wait_for_operator));
  if (config.camera) {
    auto camera = std::make_unique<aravis::AravisCamera>(*config.camera);
    // A reopened camera has no trigger pulse: a rig with a trigger line does not reconnect.
    if (!config.camera_trigger_line.configured())
      rig.reopen_camera = [options = *config.camera] { return std::make_unique<aravis::AravisCamera>(options); };
    if (config.camera_trigger_line.configured()) {
      gpio::LineSpec spec = config.camera_trigger_line;
      spec.role = "camera.trigger_line";
      std::shared_ptr<gpio::OutputLine> line = lines.Output(spec, false);
      const int pulse_us = config.camera_trigger_pulse_us;
      camera->SetTriggerPulse([line, clock, pulse_us] {
        line->Set(true);
        clock->SleepUs(pulse_us);
        line->Set(false);
      });
    }
    rig.camera = std::move(camera);
  }
  return rig;
}

}  // namespace colorscan::hw
