#include "hardware/gpio/gpio_filter.h"

#include "core/common/errors.h"

namespace colorscan::hw::gpio {

ActuatorFilter::ActuatorFilter(LineSpec line, int settle_ms, LineProvider& lines, std::shared_ptr<Clock> clock,
                               LineSpec sensor)
    : settle_ms_(settle_ms), clock_(std::move(clock)) {
  if (!line.configured()) throw core::InputError("filter.line: expected a line {\"chip\": ..., \"line\": N}");
  if (settle_ms < 0 || settle_ms > 10000) throw core::InputError("filter.settle_ms: expected 0 to 10000");
  line.role = "filter.line";
  line_ = lines.Output(line, false);
  if (sensor.configured()) {
    sensor.role = "filter.sensor";
    sensor_ = lines.Input(sensor);
  }
}

void ActuatorFilter::MoveTo(Position position) {
  if (known_ && position == position_) return;
  line_->Set(position == Position::kClosed);
  clock_->SleepUs(std::int64_t(settle_ms_) * 1000);  // the travel time
  const bool closed = position == Position::kClosed;
  if (sensor_ && sensor_->Get() != closed) {
    known_ = false;  // somewhere between: the next MoveTo drives the line again
    throw core::RuntimeError(std::string("filter: did not reach the ") + (closed ? "closed" : "open") +
                             " position within filter.settle_ms = " + std::to_string(settle_ms_) +
                             " ms (filter.sensor reads " + (closed ? "open" : "closed") + ")");
  }
  position_ = position;
  known_ = true;
}

StepperFilter::StepperFilter(std::unique_ptr<GpioStepper> stepper, int open_step, int closed_step)
    : stepper_(std::move(stepper)), open_step_(open_step), closed_step_(closed_step) {
  if (open_step == closed_step) throw core::InputError("filter.closed_step: expected a position other than open_step");
}

void StepperFilter::MoveTo(Position position) {
  stepper_->MoveTo(position == Position::kClosed ? closed_step_ : open_step_);
  position_ = position;
}

}  // namespace colorscan::hw::gpio
