#pragma once
// The line laser's enable line, and the optional interlock input (lid or key switch) that
// forbids it. Thread-safe: the watchdog may turn the laser off from its own thread.

#include <memory>
#include <mutex>

#include "hardware/devices.h"
#include "hardware/gpio/gpio_lines.h"

namespace colorscan::hw::gpio {

struct GpioLaserOptions {
  LineSpec enable;     // required
  LineSpec interlock;  // optional; active = closed = the laser is allowed
};

class GpioLaser final : public Laser {
 public:
  // The enable line is requested inactive: the laser is off from the first moment.
  GpioLaser(GpioLaserOptions options, LineProvider& lines);
  ~GpioLaser() override;  // off

  // SetOn(true) with the interlock open throws core::RuntimeError and leaves the laser off.
  void SetOn(bool on) override;
  bool IsOn() const override;
  // True when no interlock is configured or it is closed.
  bool InterlockClosed() const;

 private:
  mutable std::mutex mutex_;
  std::unique_ptr<OutputLine> enable_;
  std::unique_ptr<InputLine> interlock_;
  bool on_ = false;
};

}  // namespace colorscan::hw::gpio
