#pragma once
// The GPIO lines and stepper settings the GPIO tests share (test_gpio, test_gpio_faults).

#include "hardware/gpio/gpio_lines.h"
#include "hardware/gpio/gpio_stepper.h"

namespace colorscan::hw::gpio::testing {

inline LineSpec Line(int offset) { return {"gpiochip0", offset, false, ""}; }

// step 23, dir 24, enable 25; a 400 -> 4000 Hz ramp; soft limit 0 to 800.
inline GpioStepperOptions StepperOptions() {
  GpioStepperOptions o;
  o.name = "stepper";
  o.step = Line(23);
  o.dir = Line(24);
  o.enable = Line(25);
  o.ramp = {400, 4000, 16000};
  o.pulse_us = 5;
  o.dir_setup_us = 5;
  o.settle_ms = 20;
  o.min_step = 0;
  o.max_step = 800;
  return o;
}

}  // namespace colorscan::hw::gpio::testing
