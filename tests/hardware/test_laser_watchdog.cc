// The laser watchdog on its own (hardware/safety/laser_watchdog.h): quiet while kicked, trips
// when not, is seen tripped before the laser goes off, and stays tripped when the stalled thread
// comes back. Each test waits for the watchdog's act; only lower bounds are times.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "hardware/safety/laser_watchdog.h"
#include "wait_until_off.h"

namespace colorscan::hw {
namespace {

using namespace std::chrono_literals;
using testing_support::WaitUntilOff;

// A laser that counts the switches off and, for each, whether the watchdog (once known) already
// said it had tripped. Called from the watchdog's thread, so everything is atomic.
class RecordingLaser final : public Laser {
 public:
  void SetOn(bool on) override {
    if (!on) {
      ++offs;
      const LaserWatchdog* dog = watchdog.load();
      if (dog != nullptr && !dog->Tripped()) ++offs_before_the_trip_was_seen;
    }
    on_ = on;
  }
  bool IsOn() const override { return on_; }

  std::atomic<const LaserWatchdog*> watchdog{nullptr};
  std::atomic<int> offs{0};
  std::atomic<int> offs_before_the_trip_was_seen{0};

 private:
  std::atomic<bool> on_{false};
};

TEST(LaserWatchdog, StaysQuietWhileKickedAndTripsWhenNot) {
  RecordingLaser laser;
  constexpr auto kTimeout = 1000ms;
  LaserWatchdog watchdog(laser, {kTimeout, {}});
  laser.SetOn(true);
  for (int i = 0; i < 30; ++i) {  // 300 ms of kicks, far more often than the timeout
    watchdog.Kick();
    std::this_thread::sleep_for(10ms);
  }
  EXPECT_TRUE(laser.IsOn());
  EXPECT_FALSE(watchdog.Tripped());
  const auto start = std::chrono::steady_clock::now();
  EXPECT_TRUE(WaitUntilOff(laser));
  const auto off_after = std::chrono::steady_clock::now() - start;
  EXPECT_TRUE(watchdog.Tripped());
  // Not before the timeout has passed since the last kick (10 ms before `start`); how soon
  // after depends on the machine's load, so only the wait's bound limits it.
  EXPECT_GE(off_after, kTimeout - 20ms);
}

// The controlling thread asks Tripped() after its picture: had the laser gone off first, a
// thread coming back in between would see the laser off and no trip, and carry on as if in
// control (its picture, taken partly in the dark, kept; the laser turned on for the next one).
TEST(LaserWatchdog, SaysItTrippedBeforeItTurnsTheLaserOff) {
  RecordingLaser laser;
  LaserWatchdog watchdog(laser, {100ms, {}});
  laser.watchdog = &watchdog;
  laser.SetOn(true);  // and never kicked
  ASSERT_TRUE(WaitUntilOff(laser));
  EXPECT_TRUE(watchdog.Tripped());
  EXPECT_GE(laser.offs.load(), 1);
  EXPECT_EQ(laser.offs_before_the_trip_was_seen.load(), 0);
  EXPECT_NE(watchdog.Reason().find("stalled for more than 100 ms"), std::string::npos) << watchdog.Reason();
}

// A stalled thread that wakes up and, not asking Tripped(), turns the laser on again and kicks
// as if nothing had happened: the watchdog keeps the laser off (kicks no longer hold it).
TEST(LaserWatchdog, KeepsTheLaserOffOnceTrippedEvenWhenKickedAgain) {
  RecordingLaser laser;
  LaserWatchdog watchdog(laser, {100ms, {}});
  laser.SetOn(true);
  ASSERT_TRUE(WaitUntilOff(laser));
  ASSERT_TRUE(watchdog.Tripped());

  watchdog.Kick();
  laser.SetOn(true);
  bool off_again = false;
  const auto start = std::chrono::steady_clock::now();
  while (!off_again && std::chrono::steady_clock::now() - start < 10s) {
    watchdog.Kick();  // far more often than the 100 ms timeout: a kicked watchdog would not trip
    std::this_thread::sleep_for(5ms);
    off_again = !laser.IsOn();
  }
  EXPECT_TRUE(off_again);
  EXPECT_TRUE(watchdog.Tripped());
  EXPECT_NE(watchdog.Reason().find("stalled"), std::string::npos) << watchdog.Reason();
}

}  // namespace
}  // namespace colorscan::hw
