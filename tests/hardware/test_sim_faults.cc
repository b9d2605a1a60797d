// The simulated rig's fault injection itself (hardware/sim/sim_faults.h): the spec grammar and
// its messages, and that each fault fires where it is told, as often as told, and then no more.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/common/errors.h"
#include "hardware/rig.h"
#include "hardware/sim/sim_faults.h"
#include "hardware/sim/sim_world.h"

namespace colorscan::hw::sim {
namespace {

using namespace std::chrono_literals;

std::string MessageOf(const std::string& spec) {
  try {
    ParseSimRigSpec(spec);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(SimFaultSpec, ParsesKindsFramesStepsCountsAndTheLaserLog) {
  const SimRigSpec s = ParseSimRigSpec("sim:ideal:faults=frame_timeout@1/100x3,filter_stuck@2:laser_log=/tmp/a:b.log");
  EXPECT_EQ(s.base, "sim:ideal");
  ASSERT_EQ(s.faults.size(), 2u);
  EXPECT_EQ(s.faults[0].kind, FaultKind::kFrameTimeout);
  EXPECT_EQ(s.faults[0].frame, 1);
  EXPECT_EQ(s.faults[0].step, 100);
  EXPECT_EQ(s.faults[0].count, 3);
  EXPECT_EQ(s.faults[1].kind, FaultKind::kFilterStuck);
  EXPECT_EQ(s.faults[1].step, -1);  // no step: the frame's first call
  EXPECT_EQ(s.faults[1].count, 1);
  EXPECT_EQ(s.laser_log, "/tmp/a:b.log");
  EXPECT_EQ(ParseSimRigSpec("sim").base, "sim");
  EXPECT_TRUE(ParseSimRigSpec("sim").faults.empty());
}

TEST(SimFaultSpec, RefusesWhatItDoesNotKnowNamingIt) {
  EXPECT_NE(MessageOf("sim:faults=laser_melts@1").find("unknown kind 'laser_melts' (expected one of camera_lost, "),
            std::string::npos);
  EXPECT_NE(MessageOf("sim:faults=frame_timeout@x").find("fault 'frame_timeout@x': expected KIND@FRAME[/STEP][xCOUNT]"),
            std::string::npos);
  EXPECT_NE(MessageOf("sim:faults=").find("expected KIND@FRAME"), std::string::npos);
  EXPECT_NE(MessageOf("sim:faults=incomplete@1x0").find("COUNT must be at least 1"), std::string::npos);
  EXPECT_NE(MessageOf("sim:turbo").find("unknown option 'turbo'"), std::string::npos);
  EXPECT_NE(MessageOf("simulated").find("unknown simulated rig 'simulated'"), std::string::npos);
  EXPECT_NE(MessageOf("sim:laser_log=").find("laser_log= needs a file path"), std::string::npos);
  for (const char* bad : {"", "99", "600001", "2s", "-5", "1e4", "99999999999"})
    EXPECT_NE(MessageOf(std::string("sim:watchdog_ms=") + bad)
                  .find(std::string("watchdog_ms='") + bad + "': expected whole milliseconds from 100 to 600000"),
              std::string::npos)
        << bad;
}

TEST(SimFaultSpec, TheWatchdogTimeoutIsAOneOffOptionBesideTheFaults) {
  const SimRigSpec s = ParseSimRigSpec("sim:watchdog_ms=60000:faults=gpio_error@0:laser_log=/tmp/l");
  EXPECT_EQ(s.watchdog_ms, 60000);
  EXPECT_EQ(s.faults.size(), 1u);
  EXPECT_EQ(s.laser_log, "/tmp/l");
  EXPECT_FALSE(ParseSimRigSpec("sim").watchdog_ms.has_value());  // then the rig's safety.watchdog_ms
  EXPECT_EQ(PersistentRigSpec("sim:pebble:watchdog_ms=60000"), "sim:pebble");
}

TEST(SimFaultSpec, AProjectRecordsTheRigWithoutItsOneOffOptions) {
  EXPECT_EQ(PersistentRigSpec("sim:faults=gpio_error@0/5:laser_log=/tmp/x"), "sim");
  EXPECT_EQ(PersistentRigSpec("sim:ideal:faults=gpio_error@0/5"), "sim:ideal");
  EXPECT_EQ(PersistentRigSpec("rigs/lab.json"), "rigs/lab.json");
}

class SimFaultsFire : public ::testing::Test {
 protected:
  // A simulated rig with `faults`, its object placed for frame 1.
  static Rig Open(const std::string& faults) {
    Rig rig = OpenRig("sim:faults=" + faults);
    rig.positioner->PlaceForFrame(1);
    return rig;
  }
};

TEST_F(SimFaultsFire, ATimeoutFiresAtItsStepAsOftenAsToldThenNoMore) {
  Rig rig = Open("frame_timeout@1/100x2");
  rig.filter->MoveTo(Filter::Position::kClosed);
  rig.laser_stepper->MoveTo(99);
  EXPECT_NO_THROW(rig.camera->Grab(1000ms));  // before its step
  rig.laser_stepper->MoveTo(100);
  EXPECT_THROW(rig.camera->Grab(1000ms), CameraTimeoutError);
  EXPECT_THROW(rig.camera->Grab(1000ms), CameraTimeoutError);
  EXPECT_NO_THROW(rig.camera->Grab(1000ms));
}

TEST_F(SimFaultsFire, AFaultOfAnotherFrameDoesNotFire) {
  Rig rig = Open("frame_timeout@2/0");
  rig.filter->MoveTo(Filter::Position::kClosed);
  rig.laser_stepper->MoveTo(5);
  EXPECT_NO_THROW(rig.camera->Grab(1000ms));
}

TEST_F(SimFaultsFire, AVanishedCameraIsGoneForTheFailedReopeningsThenAnswers) {
  Rig rig = Open("camera_lost@1/10x3");
  rig.filter->MoveTo(Filter::Position::kClosed);
  rig.laser_stepper->MoveTo(10);
  EXPECT_THROW(rig.camera->Grab(1000ms), CameraLostError);
  EXPECT_THROW(rig.reopen_camera(), CameraLostError);
  EXPECT_THROW(rig.reopen_camera(), CameraLostError);
  auto camera = rig.reopen_camera();
  EXPECT_EQ(camera->Grab(1000ms).image.width, 1280);
}

TEST_F(SimFaultsFire, MissedStepsLeaveTheLaserBehindUntilHomingFindsThem) {
  Rig rig = Open("missed_steps@1/100x4");
  rig.filter->MoveTo(Filter::Position::kClosed);
  rig.laser_stepper->MoveTo(150);
  EXPECT_EQ(rig.laser_stepper->CurrentStep(), 150);  // what it was told
  EXPECT_EQ(rig.simulation->laser_step(), 146);      // where the laser points
  try {
    rig.check_stepper_home();
    FAIL() << "the missed steps went unnoticed";
  } catch (const core::RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("stepper: missed 4 step(s)"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(rig.check_stepper_home());  // homed again
  rig.laser_stepper->MoveTo(200);
  EXPECT_EQ(rig.simulation->laser_step(), 200);
}

TEST_F(SimFaultsFire, AWrongSizePictureIsHandedOverOnce) {
  Rig rig = Open("pipeline_error@1/0");
  rig.filter->MoveTo(Filter::Position::kClosed);
  rig.laser_stepper->MoveTo(0);
  EXPECT_EQ(rig.camera->Grab(1000ms).image.width, 640);
  EXPECT_EQ(rig.camera->Grab(1000ms).image.width, 1280);
}

TEST_F(SimFaultsFire, TheLaserLogRecordsEverySwitch) {
  const std::string log = (std::filesystem::temp_directory_path() /
                           ("colorscan_laser_log_" + std::to_string(getpid()) + ".log")).string();
  std::filesystem::remove(log);
  {
    Rig rig = OpenRig("sim:laser_log=" + log);
    rig.laser->SetOn(true);
    rig.laser->SetOn(false);
  }
  std::ifstream in(log);
  const std::string text{std::istreambuf_iterator<char>(in), {}};
  EXPECT_EQ(text, "on\noff\n");
  std::filesystem::remove(log);
}

TEST_F(SimFaultsFire, AGpioErrorKeepsTheLaserOff) {
  Rig rig = Open("gpio_error@1/0");
  rig.filter->MoveTo(Filter::Position::kClosed);
  rig.laser_stepper->MoveTo(0);
  EXPECT_THROW(rig.laser->SetOn(true), core::RuntimeError);
  EXPECT_FALSE(rig.laser->IsOn());
  EXPECT_NO_THROW(rig.laser->SetOn(true));  // once
  rig.laser->SetOn(false);
}

}  // namespace
}  // namespace colorscan::hw::sim
