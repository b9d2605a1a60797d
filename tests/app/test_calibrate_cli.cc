// `colorscan-cli calibrate` as a service engineer meets it: bad input named with exit 2 and
// nothing written, a camera-only file refused by scan, and `--images DIR` on photographs (here
// the simulated camera's pictures, demosaiced and saved as PNG and JPEG like a camera app would).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "app/calibration/calibration_capture.h"
#include "app/calibration/sim_target_views.h"
#include "core/calibration/calibration_file.h"
#include "core/image/bayer.h"
#include "hardware/rig.h"
#include "hardware/sim/sim_world.h"
#include "tests/app/cli_runner.h"

namespace {

namespace fs = std::filesystem;
using namespace colorscan;

class CalibrateCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = colorscan::testing::MakeTestFolder("colorscan_calcli");
  }
  void TearDown() override { fs::remove_all(dir_); }

  int Run(const std::string& arguments, std::string* err = nullptr) const {
    const colorscan::testing::CliRun run = colorscan::testing::RunCli(dir_, arguments);
    if (err) *err = run.err;
    return run.exit_code;
  }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

TEST_F(CalibrateCli, BadInputIsNamedAndNothingIsWritten) {
  std::string err;
  EXPECT_EQ(Run("calibrate camera --rig sim --target nosuch.json --out " + Path("c.json"), &err), 2);
  EXPECT_NE(err.find("nosuch.json"), std::string::npos) << err;
  EXPECT_EQ(Run("calibrate camera --out " + Path("c.json"), &err), 2);
  EXPECT_NE(err.find("--rig or --images"), std::string::npos) << err;
  EXPECT_EQ(Run("calibrate camera --images " + Path("none") + " --out " + Path("c.json"), &err), 2);
  EXPECT_NE(err.find("no such folder"), std::string::npos) << err;
  EXPECT_EQ(Run("calibrate camera --rig sim --target chessboard:9x6:25 --out " + Path("c.json"), &err), 2);
  EXPECT_NE(err.find("planar targets"), std::string::npos) << err;
  EXPECT_EQ(Run("calibrate laser --rig sim --calibration " + Path("missing.json") + " --out " + Path("c.json"), &err), 2);
  EXPECT_NE(err.find("missing.json"), std::string::npos) << err;
  // The two-plane target has fewer simulated placements than a planar board's 24.
  EXPECT_EQ(Run("calibrate camera --rig sim --target drone --views 13 --out " + Path("c.json"), &err), 2);
  EXPECT_NE(err.find("--views 13"), std::string::npos) << err;
  EXPECT_EQ(Run("calibrate camera --rig sim --target chessboard --views 25 --out " + Path("c.json"), &err), 2);
  EXPECT_NE(err.find("--views"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(Path("c.json")));
}

TEST_F(CalibrateCli, ScanRefusesACameraOnlyCalibration) {
  core::Calibration camera_only = hw::sim::SimRigByName("sim").TrueCalibration();
  camera_only.laser = core::LaserCalibration();
  core::WriteCalibration(Path("cam.json"), camera_only);
  std::string err;
  EXPECT_EQ(Run("scan --rig sim --calibration " + Path("cam.json") + " --out " + Path("P"), &err), 2);
  EXPECT_NE(err.find("no laser calibration"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(Path("P")));
}

TEST_F(CalibrateCli, ImagesFolderOfPhotographsCalibratesTheCamera) {
  hw::Rig rig = hw::OpenRig("sim");
  const core::TwoPlaneTarget target = core::TwoPlaneTargetByName("drone");
  const auto& truth = rig.simulation->true_calibration();
  const auto placements = app::SimCameraViewPlacements(target, truth.camera_from_world, 5);
  fs::create_directories(Path("photos"));
  for (std::size_t i = 0; i < placements.size(); ++i) {
    rig.simulation->ShowTarget(placements[i]);
    const hw::Picture picture = app::CaptureTargetPicture(rig, std::chrono::milliseconds(2000));
    const core::Image8 rgb = core::ToRgb(picture.image, picture.format);
    cv::Mat mat(rgb.height, rgb.width, CV_8UC3, const_cast<std::uint8_t*>(rgb.pixels.data())), bgr;
    cv::cvtColor(mat, bgr, cv::COLOR_RGB2BGR);
    // Some as PNG, some as high-quality JPEG, as a camera's app would save them.
    const std::string name = Path("photos/IMG_" + std::to_string(i) + (i % 2 ? ".JPG" : ".png"));
    cv::imwrite(name, bgr, {cv::IMWRITE_JPEG_QUALITY, 97});
  }
  std::ofstream(Path("photos/notes.txt")) << "not a picture\n";
  std::string err;
  ASSERT_EQ(Run("calibrate camera --images " + Path("photos") + " --out " + Path("c.json"), &err), 0) << err;
  const core::Calibration cal = core::ReadCalibration(Path("c.json"));
  EXPECT_TRUE(cal.laser.empty());
  // Photographs lose the raw mosaic (demosaiced, JPEG): the figure is looser than on the rig.
  EXPECT_LT(std::abs(cal.camera.fx_px / truth.camera.fx_px - 1), 0.002);
  EXPECT_LT(std::abs(cal.camera.cx_px - truth.camera.cx_px), 2.0);
  EXPECT_LT(std::abs(cal.camera.cy_px - truth.camera.cy_px), 2.0);
}

}  // namespace
