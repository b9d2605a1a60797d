// The GPIO backend's logic through the line-level seam (tests/hardware/recording_lines.h):
// step timing and ramps, the soft limit, homing, the microstep setting, the laser's enable
// and interlock lines, the filter actuator; and libgpiod's own error path for a missing chip
// (this machine has no GPIO chip at all).
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "core/common/errors.h"
#include "hardware/gpio/gpio_filter.h"
#include "hardware/gpio/gpio_laser.h"
#include "hardware/gpio/gpio_stepper.h"
#include "hardware/gpio/libgpiod_lines.h"
#include "hardware/gpio/stepper_ramp.h"
#include "tests/hardware/gpio_test_devices.h"
#include "tests/hardware/recording_lines.h"

namespace colorscan::hw::gpio {
namespace {

using testing::Line;
using testing::RecordingLines;
using testing::StepperOptions;
using testing::VirtualClock;

TEST(StepperRamp, AcceleratesAtTheConfiguredRateCruisesAndMirrorsOnTheWayDown) {
  const RampOptions ramp{400, 4000, 16000};
  const auto intervals = StepIntervalsUs(2000, ramp);
  ASSERT_EQ(intervals.size(), 2000u);
  EXPECT_EQ(intervals.front(), 2500);  // 1 / 400 Hz
  EXPECT_EQ(intervals.back(), 2500);
  EXPECT_EQ(intervals[1000], 250);     // cruise at 4000 Hz
  // v^2 = v0^2 + 2 a s: the cruise rate is reached after (4000^2 - 400^2) / (2 * 16000) = 495 steps,
  // and reaching it takes (4000 - 400) / 16000 = 0.225 s.
  const double accel_s = std::accumulate(intervals.begin(), intervals.begin() + 495, 0.0) * 1e-6;
  EXPECT_NEAR(accel_s, 0.225, 0.225 * 0.02);
  EXPECT_GT(intervals[480], 250);  // still accelerating shortly before
  EXPECT_EQ(intervals[496], 250);
  for (std::size_t i = 1; i < 1000; ++i) EXPECT_LE(intervals[i], intervals[i - 1]) << i;
  for (std::size_t i = 0; i < 1000; ++i) EXPECT_EQ(intervals[i], intervals[1999 - i]) << i;
}

TEST(StepperRamp, AShortMoveTurnsBackBeforeReachingTheCruiseRate) {
  const auto intervals = StepIntervalsUs(100, {400, 4000, 16000});
  const std::int64_t fastest = *std::min_element(intervals.begin(), intervals.end());
  // The peak rate is at the middle: sqrt(400^2 + 2 * 16000 * 49.5) = 1316 Hz.
  EXPECT_NEAR(1e6 / double(fastest), 1316, 15);
}

TEST(StepperRamp, RefusesBadSettingsByName) {
  try {
    RampOptions{400, 100, 16000}.Validate("stepper");
    FAIL() << "accepted max_rate_hz below start_rate_hz";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("stepper.max_rate_hz"), std::string::npos) << e.what();
  }
}

TEST(GpioStepper, PulsesTheStepLineOncePerStepAtTheRampsIntervals) {
  auto clock = std::make_shared<VirtualClock>();
  RecordingLines lines(clock);
  GpioStepper stepper(StepperOptions(), lines, clock);
  EXPECT_TRUE(lines.Value("stepper.enable"));  // energized to hold its position
  stepper.MoveTo(600);
  EXPECT_EQ(stepper.CurrentStep(), 600);
  const auto edges = lines.RisingEdgesUs("stepper.step");
  ASSERT_EQ(edges.size(), 600u);
  EXPECT_TRUE(lines.Value("stepper.dir"));  // toward larger steps
  const auto expected = StepIntervalsUs(600, StepperOptions().ramp);
  for (std::size_t i = 1; i < edges.size(); ++i) EXPECT_EQ(edges[i] - edges[i - 1], expected[i - 1]) << i;
  // Back down: the dir line flips before the first pulse, by dir_setup_us.
  const std::int64_t before_return = clock->NowUs();
  stepper.MoveTo(100);
  EXPECT_EQ(stepper.CurrentStep(), 100);
  EXPECT_FALSE(lines.Value("stepper.dir"));
  const auto all = lines.RisingEdgesUs("stepper.step");
  EXPECT_EQ(all.size(), 1100u);
  EXPECT_EQ(all[600] - before_return, 5);
}

TEST(GpioStepper, WaitsTheSettleTimeAfterAMove) {
  auto clock = std::make_shared<VirtualClock>();
  RecordingLines lines(clock);
  GpioStepper stepper(StepperOptions(), lines, clock);
  stepper.MoveTo(1);
  // dir setup 5 us, one step of 2500 us at the start rate, then 20 ms settle.
  EXPECT_EQ(clock->NowUs(), 5 + 2500 + 20000);
}

TEST(GpioStepper, RefusesATargetOutsideTheSoftLimitWithoutMoving) {
  auto clock = std::make_shared<VirtualClock>();
  RecordingLines lines(clock);
  GpioStepper stepper(StepperOptions(), lines, clock);
  try {
    stepper.MoveTo(801);
    FAIL() << "moved beyond max_step";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("soft travel limit"), std::string::npos) << e.what();
  }
  EXPECT_THROW(stepper.MoveTo(-1), core::InputError);
  EXPECT_TRUE(lines.RisingEdgesUs("stepper.step").empty());
  EXPECT_EQ(stepper.CurrentStep(), 0);
}

// Step pulses sent so far toward smaller steps (dir inactive) and toward larger ones.
std::pair<int, int> PulsesByDirection(const RecordingLines& lines) {
  bool dir = false, step = false;
  int toward_min = 0, toward_max = 0;
  for (const auto& e : lines.events()) {
    if (e.role == "stepper.dir") dir = e.active;
    if (e.role != "stepper.step") continue;
    if (e.active && !step) (dir ? toward_max : toward_min)++;
    step = e.active;
  }
  return {toward_min, toward_max};
}

TEST(GpioStepper, HomesOnTheSwitchBacksOffAndCallsThatZero) {
  auto clock = std::make_shared<VirtualClock>();
  RecordingLines lines(clock);
  GpioStepperOptions o = StepperOptions();
  o.home = Line(22);
  o.home_backoff_steps = 8;
  // The carriage starts 37 steps above the switch; the switch is pressed from there on down.
  lines.SetInput("stepper.home", [&] {
    const auto [down, up] = PulsesByDirection(lines);
    return down - up >= 37;
  });
  GpioStepper stepper(o, lines, clock);
  EXPECT_FALSE(stepper.homed());
  stepper.MoveTo(0);  // homes first
  const auto [down, up] = PulsesByDirection(lines);
  EXPECT_TRUE(stepper.homed());
  EXPECT_EQ(down, 37);
  EXPECT_EQ(up, 8);  // the back-off, which is then home
  EXPECT_EQ(stepper.CurrentStep(), 0);
  stepper.MoveTo(100);
  EXPECT_EQ(PulsesByDirection(lines).second, 108);
}

TEST(GpioStepper, HomingStopsExactlyWhenTheSwitchCloses) {
  auto clock = std::make_shared<VirtualClock>();
  RecordingLines lines(clock);
  GpioStepperOptions o = StepperOptions();
  o.home = Line(22);
  // The switch closes once 37 step pulses have been sent (read from the recording).
  lines.SetInput("stepper.home", [&] { return lines.RisingEdgesUs("stepper.step").size() >= 37; });
  GpioStepper stepper(o, lines, clock);
  stepper.Home();
  EXPECT_EQ(lines.RisingEdgesUs("stepper.step").size(), 37u);
  EXPECT_FALSE(lines.Value("stepper.dir"));  // toward min
  EXPECT_EQ(stepper.CurrentStep(), 0);
  stepper.MoveTo(10);
  EXPECT_EQ(lines.RisingEdgesUs("stepper.step").size(), 47u);  // already homed: no second homing
}

TEST(GpioStepper, HomingGivesUpWhenTheSwitchNeverCloses) {
  auto clock = std::make_shared<VirtualClock>();
  RecordingLines lines(clock);
  GpioStepperOptions o = StepperOptions();
  o.home = Line(22);
  o.home_max_steps = 50;
  GpioStepper stepper(o, lines, clock);
  try {
    stepper.MoveTo(5);
    FAIL() << "moved without a home";
  } catch (const core::RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("home switch did not close within 50 steps"), std::string::npos) << e.what();
  }
  EXPECT_EQ(lines.RisingEdgesUs("stepper.step").size(), 50u);
  EXPECT_FALSE(stepper.homed());
}

TEST(GpioStepper, SetsTheMicrostepLinesFromTheCode) {
  auto clock = std::make_shared<VirtualClock>();
  RecordingLines lines(clock);
  GpioStepperOptions o = StepperOptions();
  o.microstep_lines = {Line(5), Line(6), Line(13)};
  o.microstep_code = 0b101;
  GpioStepper stepper(o, lines, clock);
  EXPECT_TRUE(lines.Value("stepper.microstep_lines[0]"));
  EXPECT_FALSE(lines.Value("stepper.microstep_lines[1]"));
  EXPECT_TRUE(lines.Value("stepper.microstep_lines[2]"));
  o.microstep_code = 8;  // needs a fourth line
  EXPECT_THROW(GpioStepper(o, lines, clock), core::InputError);
}

TEST(GpioStepper, DeEnergizesOnDestruction) {
  auto clock = std::make_shared<VirtualClock>();
  RecordingLines lines(clock);
  { GpioStepper stepper(StepperOptions(), lines, clock); }
  EXPECT_FALSE(lines.Value("stepper.enable"));
}

TEST(GpioLaser, StartsOffAndFollowsSetOn) {
  auto clock = std::make_shared<VirtualClock>();
  RecordingLines lines(clock);
  {
    GpioLaser laser({Line(17), {}}, lines);
    ASSERT_FALSE(lines.events().empty());
    EXPECT_FALSE(lines.events().front().active);  // requested inactive: never on by accident
    laser.SetOn(true);
    EXPECT_TRUE(lines.Value("laser.enable"));
    EXPECT_TRUE(laser.IsOn());
  }
  EXPECT_FALSE(lines.Value("laser.enable"));  // off when the laser object goes away
}

TEST(GpioLaser, AnOpenInterlockForbidsTheLaser) {
  auto clock = std::make_shared<VirtualClock>();
  RecordingLines lines(clock);
  bool closed = false;
  lines.SetInput("laser.interlock", [&] { return closed; });
  GpioLaser laser({Line(17), Line(27)}, lines);
  EXPECT_THROW(laser.SetOn(true), core::RuntimeError);
  EXPECT_FALSE(lines.Value("laser.enable"));
  EXPECT_FALSE(laser.IsOn());
  closed = true;
  laser.SetOn(true);
  EXPECT_TRUE(lines.Value("laser.enable"));
}

TEST(ActuatorFilter, DrivesTheLineAndWaitsTheSettleTime) {
  auto clock = std::make_shared<VirtualClock>();
  RecordingLines lines(clock);
  ActuatorFilter filter(Line(16), 300, lines, clock);
  filter.MoveTo(Filter::Position::kClosed);
  EXPECT_TRUE(lines.Value("filter.line"));
  EXPECT_EQ(clock->NowUs(), 300000);
  filter.MoveTo(Filter::Position::kClosed);  // already there: no second wait
  EXPECT_EQ(clock->NowUs(), 300000);
  filter.MoveTo(Filter::Position::kOpen);
  EXPECT_FALSE(lines.Value("filter.line"));
  EXPECT_EQ(filter.CurrentPosition(), Filter::Position::kOpen);
  EXPECT_EQ(clock->NowUs(), 600000);
}

TEST(Libgpiod, AMissingChipIsAnInputErrorNamingTheChipAndTheLine) {
  auto lines = MakeLibgpiodProvider();
  try {
    lines->Output({"gpiochip-colorscan-absent", 17, false, "laser.enable"}, false);
    FAIL() << "opened a chip that does not exist";
  } catch (const core::InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("laser.enable"), std::string::npos) << message;
    EXPECT_NE(message.find("gpiochip-colorscan-absent"), std::string::npos) << message;
    EXPECT_NE(message.find("line 17"), std::string::npos) << message;
  }
  EXPECT_THROW(lines->Input({"/dev/null", 0, false, "laser.interlock"}), core::InputError);
}

}  // namespace
}  // namespace colorscan::hw::gpio
