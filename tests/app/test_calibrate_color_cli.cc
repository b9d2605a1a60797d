// `colorscan-cli calibrate color` as a service engineer meets it: on the simulated rig, from a
// photograph of the chart (the simulated camera's picture saved as PNG), and bad input named
// with exit 2 and nothing written.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "app/calibration/calibration_capture.h"
#include "app/calibration/color_calibration.h"
#include "core/calibration/calibration_file.h"
#include "core/image/bayer.h"
#include "core/image/image_file.h"
#include "hardware/rig.h"
#include "hardware/sim/sim_color_response.h"
#include "hardware/sim/sim_world.h"

namespace {

namespace fs = std::filesystem;
using namespace colorscan;

class CalibrateColorCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("colorscan_colorcli_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // A calibration as `calibrate camera` leaves it: the true geometry, no color matrix.
    hw::Rig rig = hw::OpenRig("sim");
    core::Calibration cal = rig.simulation->true_calibration();
    cal.color.ccm.setIdentity();
    core::WriteCalibration(Path("cal.json"), cal);
  }
  void TearDown() override { fs::remove_all(dir_); }

  int Run(const std::string& arguments, std::string* out, std::string* err) const {
    const std::string command = std::string(COLORSCAN_CLI) + " " + arguments + " > " + Path("stdout.txt") + " 2> " +
                                Path("stderr.txt");
    const int status = std::system(command.c_str());
    *out = Slurp(Path("stdout.txt"));
    *err = Slurp(Path("stderr.txt"));
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  static std::string Slurp(const std::string& path) {
    std::ifstream in(path);
    return {std::istreambuf_iterator<char>(in), {}};
  }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(CalibrateColorCli, OnTheSimulatedRigItPrintsEveryPatchAndWritesTheMatrix) {
  std::string out, err;
  ASSERT_EQ(Run("calibrate color --rig sim --calibration " + Path("cal.json") + " --out " + Path("color.json"), &out, &err), 0)
      << err;
  for (const char* patch : {"dark skin", "cyan", "white 9.5", "black 2"}) EXPECT_NE(out.find(patch), std::string::npos) << out;
  EXPECT_NE(out.find("RMS over the patches"), std::string::npos) << out;
  const core::Calibration written = core::ReadCalibration(Path("color.json"));
  const core::Calibration before = core::ReadCalibration(Path("cal.json"));
  EXPECT_FALSE(written.color.ccm.isIdentity(1e-3));
  const Eigen::Matrix3d truth = hw::sim::TrueColorMatrix(hw::sim::SimRigByName("sim").camera);
  EXPECT_LT((written.color.ccm - truth).cwiseAbs().maxCoeff(), 0.05);
  // The geometry is kept as it was.
  EXPECT_EQ(written.laser.planes.size(), before.laser.planes.size());
  EXPECT_DOUBLE_EQ(written.camera.fx_px, before.camera.fx_px);
}

TEST_F(CalibrateColorCli, FromAPhotographOfTheChart) {
  hw::Rig rig = hw::OpenRig("sim");
  const auto& look = rig.simulation->rig().camera.look_at_mm;
  rig.simulation->ShowColorChart(app::SimColorChartPlacement(core::ColorChartByName("colorchecker24"),
                                                             rig.simulation->true_calibration().camera_from_world,
                                                             Eigen::Vector3d(look[0], look[1], look[2]), -8, 176));
  const hw::Picture chart = app::CaptureTargetPicture(rig, std::chrono::milliseconds(2000));
  rig.simulation->ShowColorChart(std::nullopt);
  core::WritePng(Path("chart.png"), core::ToRgb(chart.image, chart.format));
  std::string out, err;
  ASSERT_EQ(Run("calibrate color --image " + Path("chart.png") + " --calibration " + Path("cal.json") + " --out " +
                    Path("color.json"),
                &out, &err),
            0)
      << err;
  EXPECT_FALSE(core::ReadCalibration(Path("color.json")).color.ccm.isIdentity(1e-3));
}

TEST_F(CalibrateColorCli, BadInputIsNamedAndNothingIsWritten) {
  std::string out, err;
  EXPECT_EQ(Run("calibrate color --calibration " + Path("cal.json") + " --out " + Path("c.json"), &out, &err), 2);
  EXPECT_NE(err.find("--rig or --image"), std::string::npos) << err;
  EXPECT_EQ(Run("calibrate color --rig sim --calibration " + Path("missing.json") + " --out " + Path("c.json"), &out, &err), 2);
  EXPECT_NE(err.find("missing.json"), std::string::npos) << err;
  EXPECT_EQ(Run("calibrate color --rig sim --chart nosuch.json --calibration " + Path("cal.json") + " --out " + Path("c.json"),
                &out, &err),
            2);
  EXPECT_NE(err.find("nosuch.json"), std::string::npos) << err;
  // A picture without the chart: the object on the simulated rig.
  hw::Rig rig = hw::OpenRig("sim");
  const hw::Picture object = app::CaptureTargetPicture(rig, std::chrono::milliseconds(2000));
  core::WritePng(Path("object.png"), core::ToRgb(object.image, object.format));
  EXPECT_EQ(Run("calibrate color --image " + Path("object.png") + " --calibration " + Path("cal.json") + " --out " +
                    Path("c.json"),
                &out, &err),
            2);
  EXPECT_NE(err.find("object.png"), std::string::npos) << err;
  EXPECT_NE(err.find("not found"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(Path("c.json")));
}

}  // namespace
