// Faults of real GPIO devices, injected at the line seam (tests/hardware/recording_lines.h;
// docs/reliability.md, "Faults injected"): a stepper that misses steps, found when it is homed;
// a filter whose position sensor says it did not arrive; GPIO lines whose writes fail, alone
// and in the middle of a sweep, which then ends with the laser's line off.
#include <gtest/gtest.h>

#include <set>

#include "app/scan/scan_session.h"
#include "core/common/errors.h"
#include "hardware/gpio/gpio_filter.h"
#include "hardware/gpio/gpio_laser.h"
#include "hardware/gpio/gpio_stepper.h"
#include "hardware/rig.h"
#include "hardware/sim/sim_world.h"
#include "tests/hardware/gpio_test_devices.h"
#include "tests/hardware/recording_lines.h"

namespace colorscan::hw::gpio {
namespace {

using testing::Line;
using testing::LineEvent;
using testing::RecordingLines;
using testing::VirtualClock;

GpioStepperOptions HomingStepper() {
  GpioStepperOptions o = testing::StepperOptions();
  o.home = Line(22);
  o.home_backoff_steps = 8;
  o.home_check_tolerance_steps = 1;
  return o;
}

// The motor behind the driver: it follows the recorded step pulses (dir active = up), except
// the pulses it misses, and presses the home switch at and below position 0. It starts
// `start` steps above the switch.
struct Motor {
  const RecordingLines* lines;
  int start = 37;
  std::set<int> missed_pulses;  // 0-based indices of step pulses the motor does not follow

  int Position() const {
    int position = start, pulse = 0;
    bool dir = false, step = false;
    for (const LineEvent& e : lines->events()) {
      if (e.role == "stepper.dir") dir = e.active;
      if (e.role != "stepper.step") continue;
      if (e.active && !step && !missed_pulses.count(pulse++)) position += dir ? 1 : -1;
      step = e.active;
    }
    return position;
  }
  bool SwitchPressed() const { return Position() <= 0; }
  int Pulses() const { return int(lines->RisingEdgesUs("stepper.step").size()); }
};

TEST(GpioFaults, HomingFindsTheStepsAStepperMissedAndHomesItAgain) {
  auto clock = std::make_shared<VirtualClock>();
  RecordingLines lines(clock);
  Motor motor{&lines};
  lines.SetInput("stepper.home", [&] { return motor.SwitchPressed(); });
  GpioStepper stepper(HomingStepper(), lines, clock);
  stepper.MoveTo(0);  // homes: 37 pulses down to the switch, 8 back up: home is 8 above it
  ASSERT_EQ(motor.Position(), 8);
  const int before = motor.Pulses();
  for (int i = 0; i < 5; ++i) motor.missed_pulses.insert(before + 100 + i);  // a stall under load
  stepper.MoveTo(300);
  EXPECT_EQ(stepper.CurrentStep(), 300);  // open loop: it believes it got there
  EXPECT_EQ(motor.Position(), 8 + 295);
  try {
    stepper.CheckHome();
    FAIL() << "the missed steps went unnoticed";
  } catch (const core::RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("stepper: missed 5 step(s)"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("homed again"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(stepper.homed());
  EXPECT_EQ(stepper.CurrentStep(), 0);
  EXPECT_EQ(motor.Position(), 8);  // really back at home
  stepper.MoveTo(300);
  EXPECT_EQ(motor.Position(), 308);
  EXPECT_NO_THROW(stepper.CheckHome());  // nothing missed since
}

TEST(GpioFaults, HomingAfterASweepWithoutMissedStepsPasses) {
  auto clock = std::make_shared<VirtualClock>();
  RecordingLines lines(clock);
  Motor motor{&lines};
  lines.SetInput("stepper.home", [&] { return motor.SwitchPressed(); });
  GpioStepper stepper(HomingStepper(), lines, clock);
  for (int step : {0, 390, 12, 200}) stepper.MoveTo(step);
  EXPECT_NO_THROW(stepper.CheckHome());
  EXPECT_EQ(motor.Position(), 8);
}

TEST(GpioFaults, AFilterWhoseSensorSaysItDidNotArriveIsAnErrorAndIsDrivenAgain) {
  auto clock = std::make_shared<VirtualClock>();
  RecordingLines lines(clock);
  bool stuck = true;
  // The sensor follows the actuator line unless the filter is stuck (open).
  lines.SetInput("filter.sensor", [&] { return !stuck && lines.Value("filter.line"); });
  ActuatorFilter filter(Line(5), 300, lines, clock, Line(6));
  try {
    filter.MoveTo(Filter::Position::kClosed);
    FAIL() << "a stuck filter was taken for closed";
  } catch (const core::RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("did not reach the closed position within filter.settle_ms = 300 ms"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(filter.CurrentPosition(), Filter::Position::kOpen);  // still where it was
  stuck = false;
  const auto writes = lines.events().size();
  filter.MoveTo(Filter::Position::kClosed);  // driven again, not skipped as "already there"
  EXPECT_GT(lines.events().size(), writes);
  EXPECT_EQ(filter.CurrentPosition(), Filter::Position::kClosed);
}

// Writes to one line fail (a driver chip that stopped answering) from its `after`-th write on.
class FailingLines final : public LineProvider {
 public:
  FailingLines(RecordingLines& inner, std::string role, int after) : inner_(inner), role_(std::move(role)), after_(after) {}
  std::unique_ptr<OutputLine> Output(const LineSpec& spec, bool initially_active) override {
    auto line = inner_.Output(spec, initially_active);
    if (spec.role != role_) return line;
    return std::make_unique<Failing>(std::move(line), role_, after_);
  }
  std::unique_ptr<InputLine> Input(const LineSpec& spec) override { return inner_.Input(spec); }

 private:
  struct Failing final : OutputLine {
    Failing(std::unique_ptr<OutputLine> inner, std::string role, int after)
        : inner(std::move(inner)), role(std::move(role)), after(after) {}
    void Set(bool active) override {
      if (writes++ >= after) throw core::RuntimeError(role + ": setting the GPIO line failed: Input/output error");
      inner->Set(active);
    }
    std::unique_ptr<OutputLine> inner;
    std::string role;
    int after, writes = 0;
  };
  RecordingLines& inner_;
  std::string role_;
  int after_;
};

TEST(GpioFaults, ALaserWhoseEnableLineFailsReportsTheLineAndStaysOff) {
  auto clock = std::make_shared<VirtualClock>();
  RecordingLines recording(clock);
  FailingLines lines(recording, "laser.enable", 0);
  GpioLaser laser({Line(17), {}}, lines);
  try {
    laser.SetOn(true);
    FAIL() << "the failed write went unnoticed";
  } catch (const core::RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("laser.enable: setting the GPIO line failed"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(laser.IsOn());
  EXPECT_FALSE(recording.Value("laser.enable"));
}

// A sweep on GPIO devices (the simulated camera takes the pictures) whose step line fails
// mid-sweep: the frame fails naming the line, the laser's line was never on while the motor
// stepped, and it is off at the end.
TEST(GpioFaults, AStepLineThatFailsMidSweepEndsTheFrameWithTheLaserLineOff) {
  Rig sim = OpenRig("sim");
  sim.positioner->PlaceForFrame(0);
  auto clock = std::make_shared<VirtualClock>();
  RecordingLines recording(clock);
  // The step line's 80th write: mid-sweep (homing takes none: no home switch here).
  FailingLines lines(recording, "stepper.step", 80);
  Rig rig;
  rig.name = "gpio-on-recording-lines";
  rig.camera = std::move(sim.camera);
  rig.laser = std::make_unique<GpioLaser>(GpioLaserOptions{Line(17), {}}, lines);
  GpioStepperOptions o = HomingStepper();
  o.home = {};
  rig.laser_stepper = std::make_unique<GpioStepper>(o, lines, clock);
  rig.filter = std::make_unique<ActuatorFilter>(Line(5), 300, lines, clock);
  rig.sweep = {0, 390};
  app::FrameScanOptions options;
  options.step_stride = 13;  // 30 laser pictures
  core::SilentProgress progress;
  bool cancelled = false;
  try {
    app::ScanFrame(rig, sim.simulation->true_calibration(), options, progress, &cancelled);
    FAIL() << "the frame completed on a dead step line";
  } catch (const core::RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("stepper.step: setting the GPIO line failed"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(rig.laser->IsOn());
  EXPECT_FALSE(recording.Value("laser.enable"));
  bool laser_line = false;
  int pulses_with_laser_on = 0, laser_pulses = 0;
  for (const LineEvent& e : recording.events()) {
    if (e.role == "laser.enable") {
      laser_pulses += e.active && !laser_line;
      laser_line = e.active;
    }
    if (e.role == "stepper.step" && e.active) pulses_with_laser_on += laser_line;
  }
  EXPECT_GT(laser_pulses, 0);  // laser pictures were taken before the line failed
  EXPECT_EQ(pulses_with_laser_on, 0);
}

}  // namespace
}  // namespace colorscan::hw::gpio
