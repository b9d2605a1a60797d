#include "hardware/gpio/gpio_stepper.h"

#include "core/common/errors.h"

namespace colorscan::hw::gpio {

void GpioStepperOptions::Validate() const {
  auto fail = [&](const std::string& field, const std::string& expected) {
    throw core::InputError(name + "." + field + ": expected " + expected);
  };
  if (!step.configured()) fail("step", "a line {\"chip\": ..., \"line\": N}");
  if (!dir.configured()) fail("dir", "a line {\"chip\": ..., \"line\": N}");
  if (microstep_code < 0 || microstep_code >= (1 << microstep_lines.size()))
    fail("microstep_code", "0 to " + std::to_string((1 << microstep_lines.size()) - 1) +
                               " (one bit per microstep line)");
  ramp.Validate(name);
  if (pulse_us < 1 || pulse_us > 10000) fail("pulse_us", "1 to 10000");
  if (dir_setup_us < 0 || dir_setup_us > 100000) fail("dir_setup_us", "0 to 100000");
  if (settle_ms < 0 || settle_ms > 10000) fail("settle_ms", "0 to 10000");
  if (min_step > max_step) fail("min_step", "at most max_step");
  if (home_max_steps < 1) fail("home_max_steps", "at least 1");
  if (home_backoff_steps < 0) fail("home_backoff_steps", "0 or more");
  if (home_check_tolerance_steps < 0) fail("home_check_tolerance_steps", "0 or more");
  // A pulse must fit in the fastest interval, or the driver sees one long high level.
  if (pulse_us * 2 > 1e6 / ramp.max_rate_hz) fail("max_rate_hz", "low enough that 2 x pulse_us fits in one step");
}

GpioStepper::GpioStepper(GpioStepperOptions options, LineProvider& lines, std::shared_ptr<Clock> clock)
    : options_(std::move(options)), clock_(std::move(clock)) {
  options_.Validate();
  auto role = [&](LineSpec spec, const std::string& what) {
    spec.role = options_.name + "." + what;
    return spec;
  };
  step_ = lines.Output(role(options_.step, "step"), false);
  dir_ = lines.Output(role(options_.dir, "dir"), false);
  if (options_.enable.configured()) enable_ = lines.Output(role(options_.enable, "enable"), false);
  if (options_.home.configured()) home_ = lines.Input(role(options_.home, "home"));
  for (std::size_t i = 0; i < options_.microstep_lines.size(); ++i) {
    const bool bit = (options_.microstep_code >> i) & 1;
    microstep_.push_back(lines.Output(role(options_.microstep_lines[i], "microstep_lines[" + std::to_string(i) + "]"), bit));
  }
  if (!options_.disable_when_idle) Energize(true);
}

GpioStepper::~GpioStepper() {
  try {
    Energize(false);
  } catch (...) {
    // The lines are released next; nothing else can be done here.
  }
}

void GpioStepper::Energize(bool on) {
  if (enable_) enable_->Set(on);
}

void GpioStepper::Pulses(int count, bool positive) {
  if (count <= 0) return;
  dir_->Set(positive == options_.dir_positive_active);
  clock_->SleepUs(options_.dir_setup_us);
  for (std::int64_t interval : StepIntervalsUs(count, options_.ramp)) {
    step_->Set(true);
    clock_->SleepUs(options_.pulse_us);
    step_->Set(false);
    clock_->SleepUs(interval - options_.pulse_us);
    position_ += positive ? 1 : -1;
  }
}

void GpioStepper::MoveTo(int step) {
  if (step < options_.min_step || step > options_.max_step)
    throw core::InputError(options_.name + ": step " + std::to_string(step) + " is outside the soft travel limit " +
                           std::to_string(options_.min_step) + " to " + std::to_string(options_.max_step));
  if (home_ && !homed_) Home();
  if (step == position_) return;
  if (options_.disable_when_idle) Energize(true);
  Pulses(std::abs(step - position_), step > position_);
  clock_->SleepUs(std::int64_t(options_.settle_ms) * 1000);
  if (options_.disable_when_idle) Energize(false);
}

void GpioStepper::Home() { HomeCountingSteps(); }

int GpioStepper::HomeCountingSteps() {
  if (!home_) throw core::InputError(options_.name + ": homing needs a home switch (" + options_.name + ".home)");
  if (options_.disable_when_idle) Energize(true);
  homed_ = false;
  const int taken = StepsToHomeSwitch();
  position_ = 0;
  if (options_.home_backoff_steps > 0) Pulses(options_.home_backoff_steps, options_.home_toward_min);
  position_ = 0;
  homed_ = true;
  clock_->SleepUs(std::int64_t(options_.settle_ms) * 1000);
  if (options_.disable_when_idle) Energize(false);
  return taken;
}

void GpioStepper::CheckHome() {
  if (!homed_) return Home();
  // Home lies home_backoff_steps off the switch, on the side away from it.
  const int expected = options_.home_toward_min ? position_ + options_.home_backoff_steps
                                                : options_.home_backoff_steps - position_;
  const int told = position_;
  const int taken = HomeCountingSteps();
  if (std::abs(taken - expected) > options_.home_check_tolerance_steps)
    throw core::RuntimeError(options_.name + ": missed " + std::to_string(std::abs(expected - taken)) +
                             " step(s): homing from step " + std::to_string(told) + " reached the switch after " +
                             std::to_string(taken) + " steps, expected " + std::to_string(expected) +
                             " (check the motor current, the load and " + options_.name +
                             ".max_rate_hz); it is homed again");
}

int GpioStepper::StepsToHomeSwitch() {
  const bool positive = !options_.home_toward_min;
  // Slowly, one step at a time at the start rate: a switch must not be overrun.
  RampOptions slow = options_.ramp;
  slow.max_rate_hz = slow.start_rate_hz;
  int taken = 0;
  dir_->Set(positive == options_.dir_positive_active);
  clock_->SleepUs(options_.dir_setup_us);
  const auto interval = std::int64_t(1e6 / slow.start_rate_hz);
  while (!home_->Get()) {
    if (taken++ >= options_.home_max_steps)
      throw core::RuntimeError(options_.name + ": the home switch did not close within " +
                               std::to_string(options_.home_max_steps) + " steps (check its wiring and " +
                               options_.name + ".home)");
    step_->Set(true);
    clock_->SleepUs(options_.pulse_us);
    step_->Set(false);
    clock_->SleepUs(interval - options_.pulse_us);
  }
  return taken;
}

}  // namespace colorscan::hw::gpio
