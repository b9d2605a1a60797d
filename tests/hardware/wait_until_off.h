#pragma once
// Waiting for the laser watchdog to act, for the laser-safety tests: they wait for the event,
// never for a fixed time, so a slow machine (or a sanitizer's slowdown) cannot fail them.

#include <chrono>
#include <thread>

#include "hardware/devices.h"

namespace colorscan::testing_support {

// Waits until the laser is off, for at most `bound`: a watchdog that works turns it off in about
// one timeout, and the generous bound keeps a loaded build machine from failing the test.
inline bool WaitUntilOff(const hw::Laser& laser, std::chrono::milliseconds bound = std::chrono::seconds(10)) {
  const auto start = std::chrono::steady_clock::now();
  while (laser.IsOn() && std::chrono::steady_clock::now() - start < bound) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return !laser.IsOn();
}

}  // namespace colorscan::testing_support
