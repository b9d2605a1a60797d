// The ways out of the laser-on states outside a scan (docs/reliability.md, "Laser and motion
// safety"): `capture --laser on` and `rig check --confirm-laser` on the simulated rig, ending
// normally and in a camera fault (hardware/sim/sim_faults.h) while the laser is on. The laser's
// own record (sim:laser_log) must end with "off" each time.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "app/capture/capture_session.h"
#include "app/project/project.h"
#include "app/rigcheck/rig_check.h"
#include "core/common/errors.h"
#include "hardware/rig.h"

namespace colorscan::app {
namespace {

namespace fs = std::filesystem;

class LaserExits : public ::testing::Test {
 protected:
  void SetUp() override {
    base_ = fs::temp_directory_path() / ("colorscan_laser_exits_" + std::to_string(getpid()) + "_" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(base_);
    fs::create_directories(base_ / "pictures");
  }
  void TearDown() override { fs::remove_all(base_); }

  hw::Rig Open(const std::string& faults) const {
    return hw::OpenRig("sim" + (faults.empty() ? "" : ":faults=" + faults) + ":laser_log=" + Log());
  }
  std::string Log() const { return (base_ / "laser.log").string(); }
  std::vector<std::string> Switches() const {
    std::ifstream in(Log());
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
  }
  CaptureOptions LaserCapture(int count) const {
    CaptureOptions o;
    o.count = count;
    o.out_dir = (base_ / "pictures").string();
    o.laser_on = true;
    o.filter_closed = true;
    return o;
  }
  static int Count(const std::vector<std::string>& lines, const std::string& what) {
    return int(std::count(lines.begin(), lines.end(), what));
  }

  fs::path base_;
};

TEST_F(LaserExits, CaptureWithTheLaserTurnsItOnForEachPictureAndOffAfter) {
  hw::Rig rig = Open("");
  core::SilentProgress progress;
  EXPECT_EQ(CapturePictures(rig, LaserCapture(3), progress).written, 3);
  const auto lines = Switches();
  EXPECT_EQ(Count(lines, "on"), 3);
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.back(), "off");
  EXPECT_FALSE(rig.laser->IsOn());
}

TEST_F(LaserExits, ACaptureFailingWhileTheLaserIsOnLeavesItOff) {
  hw::Rig rig = Open("frame_timeout@0/0x3");  // the first picture and both retries
  core::SilentProgress progress;
  EXPECT_THROW(CapturePictures(rig, LaserCapture(3), progress), hw::CameraTimeoutError);
  const auto lines = Switches();
  EXPECT_GE(Count(lines, "on"), 1);  // it failed with the laser on...
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.back(), "off");  // ...and turned it off on the way out
  EXPECT_FALSE(rig.laser->IsOn());
}

TEST_F(LaserExits, ARigCheckWhoseLaserPictureFailsLeavesTheLaserOff) {
  hw::Rig rig = Open("frame_timeout@0/0");  // the laser check's picture (filter closed)
  core::SilentProgress progress;
  const std::vector<DeviceCheck> checks = CheckRig(rig, {true}, progress);
  ASSERT_EQ(checks.size(), 4u);
  EXPECT_EQ(checks.back().device, "laser");
  EXPECT_EQ(checks.back().status, DeviceCheck::Status::kFailed);
  EXPECT_NE(checks.back().message.find("no picture within the timeout"), std::string::npos) << checks.back().message;
  const auto lines = Switches();
  EXPECT_EQ(Count(lines, "on"), 1);
  EXPECT_EQ(lines.back(), "off");
  EXPECT_FALSE(rig.laser->IsOn());
}

}  // namespace
}  // namespace colorscan::app
