#pragma once
// The laser is off unless a laser picture is being taken: this guard turns it off when its
// scope ends, whichever way it ends (return, exception, cancel). Every path that switches the
// laser on holds one.

#include "hardware/devices.h"

namespace colorscan::hw {

class LaserOffGuard {
 public:
  explicit LaserOffGuard(Laser& laser) : laser_(laser) {}
  ~LaserOffGuard() {
    try {
      laser_.SetOn(false);
    } catch (...) {
      // Nothing more can be done from a destructor; the laser watchdog (hardware/safety) is
      // the last line of defence.
    }
  }
  LaserOffGuard(const LaserOffGuard&) = delete;
  LaserOffGuard& operator=(const LaserOffGuard&) = delete;

 private:
  Laser& laser_;
};

}  // namespace colorscan::hw
