#include "hardware/safety/laser_watchdog.h"

#include "core/common/errors.h"

namespace colorscan::hw {
namespace {
std::int64_t NowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}
}  // namespace

LaserWatchdog::LaserWatchdog(Laser& laser, LaserWatchdogOptions options)
    : laser_(laser), options_(std::move(options)), last_kick_ns_(NowNs()) {
  thread_ = std::thread([this] { Run(); });
}

LaserWatchdog::~LaserWatchdog() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void LaserWatchdog::Kick() { last_kick_ns_.store(NowNs()); }

std::string LaserWatchdog::Reason() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return reason_;
}

void LaserWatchdog::ThrowIfTripped() const {
  if (Tripped()) throw core::RuntimeError("laser watchdog: " + Reason() + "; the laser is off");
}

void LaserWatchdog::Trip(const std::string& reason) {
  // Tripped before the laser goes off: a controlling thread that comes back between the two
  // must already see that it lost control, or it would take its next laser picture as if
  // nothing had happened.
  {
    std::lock_guard<std::mutex> lock(mutex_);
    reason_ = reason;
    tripped_.store(true);
  }
  TurnLaserOff();
}

void LaserWatchdog::TurnLaserOff() {
  try {
    laser_.SetOn(false);
  } catch (...) {
    // Tried again on the next round: the laser must go off.
  }
}

void LaserWatchdog::Run() {
  // Checks four times per timeout, so the laser is off at most 1.25 timeouts after the last kick.
  const auto period = std::max(std::chrono::milliseconds(1), options_.timeout / 4);
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stop_) {
    wake_.wait_for(lock, period);
    if (stop_) break;
    lock.unlock();
    if (laser_.IsOn()) {
      const auto since_kick = std::chrono::nanoseconds(NowNs() - last_kick_ns_.load());
      if (tripped_.load())
        TurnLaserOff();  // latched: a thread that lost control must not turn the laser on again
      else if (options_.interlock_closed && !options_.interlock_closed())
        Trip("the interlock opened while the laser was on");
      else if (since_kick > options_.timeout)
        Trip("the controlling thread stalled for more than " + std::to_string(options_.timeout.count()) +
             " ms with the laser on");
    }
    lock.lock();
  }
}

}  // namespace colorscan::hw
