#pragma once
// The motor-driven filter in front of the lens (the paper's rotary filter): either a single
// actuator line (active = closed) with a settle time, or a stepper with two named positions.
// An actuator filter may have a position sensor; without one, reaching the position is assumed.

#include <memory>

#include "hardware/devices.h"
#include "hardware/gpio/gpio_lines.h"
#include "hardware/gpio/gpio_stepper.h"

namespace colorscan::hw::gpio {

class ActuatorFilter final : public Filter {
 public:
  // The line is requested inactive (open); the first MoveTo waits the settle time. With a
  // `sensor` (active = closed), a MoveTo that has not arrived after the settle time is a
  // core::RuntimeError naming the position.
  ActuatorFilter(LineSpec line, int settle_ms, LineProvider& lines, std::shared_ptr<Clock> clock,
                 LineSpec sensor = {});
  void MoveTo(Position position) override;
  Position CurrentPosition() const override { return position_; }

 private:
  std::unique_ptr<OutputLine> line_;
  std::unique_ptr<InputLine> sensor_;
  int settle_ms_;
  std::shared_ptr<Clock> clock_;
  Position position_ = Position::kOpen;
  bool known_ = false;  // after start the actuator may still be moving
};

class StepperFilter final : public Filter {
 public:
  StepperFilter(std::unique_ptr<GpioStepper> stepper, int open_step, int closed_step);
  void MoveTo(Position position) override;
  Position CurrentPosition() const override { return position_; }

 private:
  std::unique_ptr<GpioStepper> stepper_;
  int open_step_, closed_step_;
  Position position_ = Position::kOpen;
};

}  // namespace colorscan::hw::gpio
