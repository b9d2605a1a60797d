#pragma once
// The GPIO seam on libgpiod 1.6 (Linux GPIO character devices, /dev/gpiochipN).

#include <memory>
#include <string>
#include <vector>

#include "hardware/gpio/gpio_lines.h"

namespace colorscan::hw::gpio {

// Our lines show as consumer "colorscan" in gpioinfo.
std::shared_ptr<LineProvider> MakeLibgpiodProvider();

struct GpioChipInfo {
  std::string name;   // "gpiochip0"
  std::string label;  // the driver's label, e.g. "pinctrl-bcm2835"
  int lines = 0;
};

// The GPIO chips of this machine (none where there is no /dev/gpiochip*).
std::vector<GpioChipInfo> ListGpioChips();

}  // namespace colorscan::hw::gpio
