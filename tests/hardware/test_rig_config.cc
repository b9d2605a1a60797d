// Rig files naming real backends (hardware/rig_config.h): the shipped example parses, a bad
// field is refused by name, simulated and real devices do not mix, and the devices built from
// a config drive the configured lines (through the recording fake: no GPIO chip exists here).
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>

#include "core/common/errors.h"
#include "core/io/atomic_file.h"
#include "hardware/rig.h"
#include "hardware/rig_config.h"
#include "tests/hardware/recording_lines.h"

namespace colorscan::hw {
namespace {

std::string Resource(const std::string& name) { return std::string(COLORSCAN_RESOURCE_DIR) + "/" + name; }

std::string LabRig() { return core::ReadWholeFile(Resource("rigs/gpio-lab-rig.json")); }

std::string ErrorOf(const std::string& text) {
  try {
    ParseHardwareRig(text, "rig.json");
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(RigConfig, TheShippedLabRigParses) {
  const std::string text = LabRig();
  ASSERT_TRUE(NamesRealDevices(text, "gpio-lab-rig.json"));
  const HardwareRigConfig rig = ParseHardwareRig(text, "gpio-lab-rig.json");
  ASSERT_TRUE(rig.camera && rig.laser_enable && rig.stepper && rig.filter);
  EXPECT_EQ(rig.camera->device, "192.168.10.20");
  EXPECT_EQ(rig.laser_enable->offset, 17);
  EXPECT_TRUE(rig.laser_interlock.active_low);
  EXPECT_EQ(rig.stepper->microstep_lines.size(), 3u);
  EXPECT_EQ(rig.sweep.step_count, 390);
  EXPECT_EQ(rig.filter->settle_ms, 300);
  EXPECT_EQ(rig.watchdog_timeout.count(), 3000);
}

TEST(RigConfig, TheSimulatedRigFilesAreNotRealRigs) {
  EXPECT_FALSE(NamesRealDevices(core::ReadWholeFile(Resource("rigs/sim-default.json")), "sim-default.json"));
}

TEST(RigConfig, ABadFieldIsNamed) {
  EXPECT_NE(ErrorOf(Replace(LabRig(), "\"line\": 17", "\"line\": \"seventeen\"")).find("laser.enable.line"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Replace(LabRig(), "\"max_rate_hz\": 4000", "\"max_rate_hz\": 100")).find("stepper.max_rate_hz"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Replace(LabRig(), "\"mode\": \"actuator\"", "\"mode\": \"wheel\"")).find("filter.mode"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Replace(LabRig(), "\"pixel_format\": \"BayerRG8\"", "\"pixel_format\": \"YUV422\""))
                .find("camera.pixel_format"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Replace(LabRig(), "\"step_count\": 390", "\"step_count\": 900")).find("stepper.step_count"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Replace(LabRig(), "\"settle_ms\": 300", "\"settle_ms\": 300, \"sttle\": 1")).find("filter.sttle"),
            std::string::npos);
  // A trigger line fires a hardware trigger: with the software trigger it is a mistake.
  EXPECT_NE(ErrorOf(Replace(LabRig(), "\"grab_timeout_ms\": 2000", "\"grab_timeout_ms\": 2000, \"trigger_line\": "
                                      "{\"chip\": \"gpiochip0\", \"line\": 4}"))
                .find("camera.trigger"),
            std::string::npos);
  // A watchdog shorter than a grab would turn the laser off during every slow picture.
  EXPECT_NE(ErrorOf(Replace(LabRig(), "\"watchdog_ms\": 3000", "\"watchdog_ms\": 1500")).find("safety.watchdog_ms"),
            std::string::npos);
}

TEST(RigConfig, SimulatedAndRealDevicesDoNotMix) {
  const std::string message = ErrorOf(Replace(LabRig(), "\"backend\": \"gpio\",\n    \"mode\"", "\"backend\": \"sim\",\n    \"mode\""));
  EXPECT_NE(message.find("filter.backend"), std::string::npos) << message;
}

TEST(RigConfig, AScanningRigNeedsEveryDevice) {
  EXPECT_NE(ErrorOf(Replace(LabRig(), "\"filter\": {", "\"unused\": {")).find("unused"),
            std::string::npos);  // an unknown top-level field
  // Without its filter section ("comment" takes any value) the rig cannot scan.
  const std::string message = ErrorOf(Replace(LabRig(), "\"filter\": {", "\"comment\": {"));
  EXPECT_NE(message.find("'filter'"), std::string::npos) << message;
}

TEST(RigConfig, OpeningItOnThisMachineNamesTheMissingChip) {
  // No GPIO chip exists here: the laser's line is opened first and its chip is named.
  const auto path =
      std::filesystem::temp_directory_path() / ("colorscan_rig_config_" + std::to_string(::getpid()) + ".json");
  core::WriteFileAtomically(path.string(), Replace(LabRig(), "\"chip\": \"gpiochip0\", \"line\": 17",
                                                   "\"chip\": \"gpiochip-absent\", \"line\": 17"));
  try {
    OpenRig(path.string());
    FAIL() << "opened a rig whose GPIO chip does not exist";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("gpiochip-absent"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("laser.enable"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

TEST(RigConfig, BuiltDevicesDriveTheConfiguredLines) {
  HardwareRigConfig config = ParseHardwareRig(LabRig(), "gpio-lab-rig.json");
  config.camera.reset();  // no camera needed to check the lines
  auto clock = std::make_shared<gpio::testing::VirtualClock>();
  gpio::testing::RecordingLines lines(clock);
  lines.SetInput("stepper.home", [&] { return true; });  // already on the switch
  lines.SetInput("laser.interlock", [&] { return true; });
  int operator_asked = -1;
  Rig rig = BuildHardwareRig(config, lines, clock, [&](int frame) { operator_asked = frame; });
  ASSERT_TRUE(rig.laser && rig.filter && rig.laser_stepper && rig.positioner);
  EXPECT_FALSE(lines.Value("laser.enable"));
  rig.laser->SetOn(true);
  EXPECT_TRUE(lines.Value("laser.enable"));
  rig.laser->SetOn(false);
  rig.filter->MoveTo(Filter::Position::kClosed);
  EXPECT_TRUE(lines.Value("filter.line"));
  rig.laser_stepper->MoveTo(100);
  EXPECT_EQ(rig.laser_stepper->CurrentStep(), 100);
  // Homing backed off 32 steps, then 100 more.
  EXPECT_EQ(lines.RisingEdgesUs("stepper.step").size(), 132u);
  EXPECT_TRUE(lines.Value("stepper.microstep_lines[2]"));  // code 7: all three lines
  rig.positioner->PlaceForFrame(3);
  EXPECT_EQ(operator_asked, 3);  // no turntable: the operator turns the object
  ASSERT_TRUE(rig.interlock_closed);
  EXPECT_TRUE(rig.interlock_closed());
}

}  // namespace
}  // namespace colorscan::hw
