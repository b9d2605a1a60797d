#pragma once
// The last line of laser safety (docs ARCHITECTURE.md, "Laser safety"): a thread that turns
// the laser off when the controlling thread stops kicking it (a stall, a hang in a driver) or
// when an interlock opens while the laser is on. The controlling thread kicks it at every step
// of its work and asks Tripped() after each laser picture. Once tripped it stays tripped: it
// turns the laser off again whenever it finds it on, until it is destroyed (a frame that lost
// control is failed, never continued).

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include "hardware/devices.h"

namespace colorscan::hw {

struct LaserWatchdogOptions {
  std::chrono::milliseconds timeout{2000};  // longest time between kicks while the laser is on
  std::function<bool()> interlock_closed;   // optional; false turns the laser off at once
};

class LaserWatchdog {
 public:
  // `laser` must outlive the watchdog and be safe to call from another thread.
  LaserWatchdog(Laser& laser, LaserWatchdogOptions options);
  ~LaserWatchdog();  // stops the thread (the laser is left as it is)
  LaserWatchdog(const LaserWatchdog&) = delete;
  LaserWatchdog& operator=(const LaserWatchdog&) = delete;

  void Kick();
  bool Tripped() const { return tripped_.load(); }
  std::string Reason() const;
  // Throws core::RuntimeError naming the reason once tripped: the frame or capture that lost
  // control ends there.
  void ThrowIfTripped() const;

 private:
  void Run();
  void Trip(const std::string& reason);
  void TurnLaserOff();

  Laser& laser_;
  LaserWatchdogOptions options_;
  std::atomic<std::int64_t> last_kick_ns_;
  std::atomic<bool> tripped_{false};
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::string reason_;
  std::thread thread_;
};

}  // namespace colorscan::hw
