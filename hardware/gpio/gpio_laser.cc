#include "hardware/gpio/gpio_laser.h"

#include "core/common/errors.h"

namespace colorscan::hw::gpio {

GpioLaser::GpioLaser(GpioLaserOptions options, LineProvider& lines) {
  if (!options.enable.configured()) throw core::InputError("laser.enable: expected a line {\"chip\": ..., \"line\": N}");
  options.enable.role = "laser.enable";
  enable_ = lines.Output(options.enable, false);
  if (options.interlock.configured()) {
    options.interlock.role = "laser.interlock";
    interlock_ = lines.Input(options.interlock);
  }
}

GpioLaser::~GpioLaser() {
  try {
    enable_->Set(false);
  } catch (...) {
    // Releasing the line next returns it to its default (the board must pull it to off).
  }
}

void GpioLaser::SetOn(bool on) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (on && interlock_ && !interlock_->Get()) {
    enable_->Set(false);
    on_ = false;
    throw core::RuntimeError("laser: the interlock (lid or key switch, laser.interlock) is open; the laser stays off");
  }
  enable_->Set(on);
  on_ = on;
}

bool GpioLaser::IsOn() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return on_;
}

bool GpioLaser::InterlockClosed() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return !interlock_ || interlock_->Get();
}

}  // namespace colorscan::hw::gpio
