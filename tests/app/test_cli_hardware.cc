// The hardware commands as an operator meets them (docs CLI.md, docs/hardware.md), with a
// GigE Vision camera on loopback (colorscan-fake-camera): `devices` lists it, `capture`
// writes N pictures with sidecars, `rig check` exercises it; bad rig files are exit 2 naming
// the field; and SIGINT/SIGTERM stop a scan cleanly with exit 130 and the laser off.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include "core/image/image_file.h"
#include "core/io/atomic_file.h"
#include "tests/app/cli_runner.h"
#include "tests/hardware/fake_camera_process.h"

namespace {

namespace fs = std::filesystem;

using colorscan::testing::CliRun;

const char* const kSerial = "CSCLI01";

class HardwareCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fake_ = new colorscan::testing::FakeCameraProcess(COLORSCAN_FAKE_CAMERA, kSerial);
  }
  static void TearDownTestSuite() { delete fake_; }
  void SetUp() override { dir_ = colorscan::testing::MakeTestFolder("colorscan_hwcli"); }
  void TearDown() override { fs::remove_all(dir_); }

  CliRun RunCli(const std::string& arguments) const { return colorscan::testing::RunCli(dir_, arguments); }
  static std::string Read(const std::string& path) { return colorscan::testing::ReadText(path); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  static std::string Rig(const std::string& name) { return std::string(COLORSCAN_RESOURCE_DIR) + "/rigs/" + name; }

  fs::path dir_;
  static colorscan::testing::FakeCameraProcess* fake_;
};

colorscan::testing::FakeCameraProcess* HardwareCli::fake_ = nullptr;

TEST_F(HardwareCli, DevicesListsTheCameraOnLoopback) {
  const CliRun r = RunCli("devices");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find(std::string("Aravis-Fake-") + kSerial), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("address 127.0.0.1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("GPIO chips:"), std::string::npos) << r.out;
}

TEST_F(HardwareCli, CaptureWritesTenPicturesWithSidecars) {
  const CliRun r = RunCli("capture --rig " + Rig("fake-gige-camera.json") + " --count 10 --out " + Path("pictures"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  int pngs = 0, sidecars = 0;
  for (const auto& entry : fs::directory_iterator(Path("pictures"))) {
    pngs += entry.path().extension() == ".png";
    sidecars += entry.path().extension() == ".json";
  }
  EXPECT_EQ(pngs, 10);
  EXPECT_EQ(sidecars, 10);
  // BayerRG8 from the camera, demosaiced to RGB at the configured size.
  const colorscan::core::Image8 picture = colorscan::core::ReadPng(Path("pictures/picture_009.png"));
  EXPECT_EQ(picture.width, 640);
  EXPECT_EQ(picture.height, 480);
  EXPECT_EQ(picture.channels, 3);
  const std::string sidecar = colorscan::core::ReadWholeFile(Path("pictures/picture_009.json"));
  for (const char* field : {"\"pixel_format\": \"BayerRG8\"", "\"exposure_us\": 10000", "\"laser\": \"off\"",
                            "\"width_px\": 640", "\"frame_id\""})
    EXPECT_NE(sidecar.find(field), std::string::npos) << field << " in " << sidecar;
}

TEST_F(HardwareCli, CaptureRefusesALaserTheRigDoesNotHaveAndWritesNothing) {
  const CliRun r =
      RunCli("capture --rig " + Rig("fake-gige-camera.json") + " --count 1 --laser on --out " + Path("pictures"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--laser on"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(Path("pictures")));
}

TEST_F(HardwareCli, RigCheckExercisesTheCamera) {
  const CliRun r = RunCli("rig check " + Rig("fake-gige-camera.json"));
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("configuration valid"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("camera: ok: Aravis-" + std::string(kSerial) + ": 640x480 picture"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("laser: skipped"), std::string::npos) << r.out;
}

TEST_F(HardwareCli, RigCheckOfASimulatedRigTurnsTheLaserOnOnlyWhenConfirmed) {
  CliRun r = RunCli("rig check sim");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("laser: skipped: not turned on (give --confirm-laser)"), std::string::npos) << r.out;
  r = RunCli("rig check sim --confirm-laser");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("laser: ok: laser picture"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("stepper: ok: moved to steps 0, 389 and back"), std::string::npos) << r.out;
}

TEST_F(HardwareCli, AlignmentModeNeedsConfirmationAndEndsByItself) {
  CliRun r = RunCli("rig align sim --seconds 1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("confirmation"), std::string::npos) << r.err;
  const auto start = std::chrono::steady_clock::now();
  r = RunCli("rig align sim --seconds 1 --confirm-laser");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GE(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
  EXPECT_NE(r.err.find("the laser is ON for at most 1 s"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("alignment mode ended (timeout): the laser is off"), std::string::npos) << r.out;
}

TEST_F(HardwareCli, RigCheckNamesTheBadFieldOfARigFile) {
  std::string text = colorscan::core::ReadWholeFile(Rig("fake-gige-camera.json"));
  text.replace(text.find("\"BayerRG8\""), 10, "\"YUV422\"");
  colorscan::core::WriteFileAtomically(Path("bad.json"), text);
  CliRun r = RunCli("rig check " + Path("bad.json"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("camera.pixel_format"), std::string::npos) << r.err;
  // The lab rig is valid, but this machine has no GPIO chip: named, exit 2.
  r = RunCli("rig check " + Rig("gpio-lab-rig.json"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("gpiochip0"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("laser.enable"), std::string::npos) << r.err;
}

TEST_F(HardwareCli, AnAbsentCameraIsARuntimeErrorNotAHang) {
  const CliRun r = RunCli("capture --rig aravis:127.0.0.2 --count 1 --out " + Path("pictures"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("127.0.0.2"), std::string::npos) << r.err;
}

// A scan interrupted by SIGINT or SIGTERM stops at its next step: exit 130, laser off, the
// completed frames kept. The signal is sent once the scan has begun (project.json written).
TEST_F(HardwareCli, SigintAndSigtermStopAScanCleanly) {
  for (int signal : {SIGINT, SIGTERM}) {
    const std::string project = Path("p" + std::to_string(signal));
    const pid_t pid =
        colorscan::testing::StartCli("scan --rig sim --frames 50 --quiet --out " + project, Path("out.txt"), Path("err.txt"));
    ASSERT_GE(pid, 0);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (!fs::exists(project + "/project.json") && std::chrono::steady_clock::now() < deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    ::kill(pid, signal);
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status)) << "killed by the signal instead of stopping cleanly";
    EXPECT_EQ(WEXITSTATUS(status), 130) << signal;
    const std::string err = Read(Path("err.txt"));
    EXPECT_NE(err.find("interrupted: laser off"), std::string::npos) << err;
    EXPECT_TRUE(fs::exists(project + "/project.json"));
  }
}

}  // namespace
