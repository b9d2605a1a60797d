#pragma once
// A stepper behind a step/dir/enable driver (A4988, DRV8825, TMC2208 in step/dir mode) on GPIO
// lines: ramped moves, a microstep setting on the driver's mode lines, homing on a switch, and
// a soft travel limit. Positions are (micro)steps from home.

#include <memory>
#include <vector>

#include "hardware/devices.h"
#include "hardware/gpio/gpio_lines.h"
#include "hardware/gpio/stepper_ramp.h"

namespace colorscan::hw::gpio {

struct GpioStepperOptions {
  std::string name = "stepper";   // the config section, in messages
  LineSpec step, dir;             // required
  LineSpec enable;                // optional; most drivers' EN is active low
  LineSpec home;                  // optional home switch (active = pressed)
  std::vector<LineSpec> microstep_lines;  // optional MS1, MS2, ... of the driver
  int microstep_code = 0;         // bit i drives microstep_lines[i] (the driver's table, e.g. 1/16)
  RampOptions ramp;
  int pulse_us = 5;               // step pulse width (drivers want >= 1-2 us)
  int dir_setup_us = 5;           // direction set this long before the first pulse
  int settle_ms = 20;             // after a move, before MoveTo returns (vibration dies down)
  int min_step = 0, max_step = 100000;  // soft travel limit, inclusive
  bool dir_positive_active = true;      // dir line active when moving toward larger steps
  bool home_toward_min = true;          // homing moves toward smaller steps
  int home_max_steps = 20000;           // give up homing after this many steps
  int home_backoff_steps = 0;           // steps off the switch after it closes; that point is home
  int home_check_tolerance_steps = 2;   // CheckHome: the switch's repeatability
  bool disable_when_idle = false;       // de-energize between moves (the position may then drift)

  void Validate() const;  // names the bad field
};

class GpioStepper final : public Stepper {
 public:
  GpioStepper(GpioStepperOptions options, LineProvider& lines, std::shared_ptr<Clock> clock);
  ~GpioStepper() override;

  // Moves to `step` (within the soft limit, else core::InputError), homing first when a home
  // switch is configured and the stepper has not been homed yet.
  void MoveTo(int step) override;
  int CurrentStep() const override { return position_; }

  // Moves toward the switch until it closes (core::RuntimeError after home_max_steps), backs
  // off, and calls that position 0.
  void Home();
  // Homes again, counting the steps to the switch: an open-loop motor that lost steps since it
  // was homed reaches the switch early (or late). More than home_check_tolerance_steps off is
  // a core::RuntimeError naming the steps missed; the stepper is homed again either way.
  void CheckHome();
  bool homed() const { return homed_; }
  bool has_home_switch() const { return home_ != nullptr; }

 private:
  void Pulses(int count, bool positive);
  int StepsToHomeSwitch();  // walks onto the switch; returns the steps taken
  int HomeCountingSteps();  // Home(); returns the steps it took to reach the switch
  void Energize(bool on);

  GpioStepperOptions options_;
  std::shared_ptr<Clock> clock_;
  std::unique_ptr<OutputLine> step_, dir_, enable_;
  std::unique_ptr<InputLine> home_;
  std::vector<std::unique_ptr<OutputLine>> microstep_;
  int position_ = 0;
  bool homed_ = false;
};

}  // namespace colorscan::hw::gpio
