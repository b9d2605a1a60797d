// `colorscan-cli calibrate camera --target chessboard --images DIR` on real photographs
// (OpenCV's sample photographs, package opencv-doc: JPEG, one saved as a gray PNG), on the
// simulated rig, and `calibrate export-opencv|import-opencv`, each file read back by OpenCV.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "core/calibration/calibration_file.h"
#include "core/calibration/picture_files.h"
#include "core/calibration/planar_detection.h"
#include "core/calibration/zhang_calibration.h"

namespace colorscan {
namespace {

namespace fs = std::filesystem;
constexpr const char* kSamplePhotographs = "/usr/share/doc/opencv-doc/examples/data";

class PlanarCli : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/colorscan_planarcli_XXXXXX";
    ASSERT_NE(mkdtemp(pattern), nullptr);
    dir_ = pattern;
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Path(const std::string& name) const { return dir_ + "/" + name; }

  int Run(const std::string& arguments, std::string* err = nullptr) const {
    const std::string err_file = Path("stderr.txt");
    const std::string command = std::string(COLORSCAN_CLI) + " " + arguments + " > " + Path("stdout.txt") + " 2> " + err_file;
    const int status = std::system(command.c_str());
    if (err) {
      std::ifstream in(err_file);
      std::stringstream text;
      text << in.rdbuf();
      *err = text.str();
    }
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  // left01..left09.jpg of OpenCV's samples, left05 saved as a gray PNG instead.
  std::string PhotographFolder() const {
    const std::string folder = Path("photos");
    fs::create_directories(folder);
    for (int i = 1; i <= 9; ++i) {
      const std::string name = "left0" + std::to_string(i);
      const std::string source = std::string(kSamplePhotographs) + "/" + name + ".jpg";
      if (i == 5) cv::imwrite(folder + "/" + name + ".png", cv::imread(source, cv::IMREAD_GRAYSCALE));
      else fs::copy_file(source, folder + "/" + name + ".jpg");
    }
    return folder;
  }
  std::string dir_;
};

TEST_F(PlanarCli, CalibratesFromRealPhotographsLikeTheLibrary) {
  const std::string photos = PhotographFolder();
  std::string err;
  ASSERT_EQ(Run("calibrate camera --images " + photos + " --target chessboard --out " + Path("cal.json"), &err), 0) << err;
  const core::Calibration cal = core::ReadCalibration(Path("cal.json"));
  EXPECT_EQ(cal.camera.width_px, 640);
  EXPECT_EQ(cal.camera.height_px, 480);
  // The same photographs through the library give the same camera: the command adds nothing.
  std::vector<core::CalibrationView> views;
  const core::PlanarTarget board = core::PlanarTargetByName("chessboard");
  for (const auto& file : core::ListPictureFiles(photos)) {
    const auto d = core::DetectPlanarTarget(core::ReadPictureRgb(file), core::PixelFormat::kRgb8, board, file);
    if (d.accepted) views.push_back(core::ToCalibrationView(file, d));
  }
  ASSERT_GE(views.size(), 8u);
  core::CameraCalibrationOptions options;
  options.width_px = 640, options.height_px = 480;
  const auto expected = core::CalibratePlanarCamera(views, options);
  EXPECT_NEAR(cal.camera.fx_px, expected.camera.fx_px, 1e-6 * expected.camera.fx_px);
  EXPECT_NEAR(cal.camera.cy_px, expected.camera.cy_px, 1e-6);
  EXPECT_NEAR(cal.camera_rms_px, expected.rms_px, 1e-9);

  // Exported: OpenCV's FileStorage reads the same camera.
  ASSERT_EQ(Run("calibrate export-opencv " + Path("cal.json") + " --out " + Path("cam.yml"), &err), 0) << err;
  cv::FileStorage yml(Path("cam.yml"), cv::FileStorage::READ);
  cv::Mat k;
  yml["camera_matrix"] >> k;
  EXPECT_EQ(k.at<double>(0, 0), cal.camera.fx_px);
  EXPECT_EQ(int(yml["image_width"]), 640);
  // And back: a camera-only CAL.json with the same camera.
  ASSERT_EQ(Run("calibrate import-opencv " + Path("cam.yml") + " --out " + Path("back.json"), &err), 0) << err;
  const core::Calibration back = core::ReadCalibration(Path("back.json"));
  EXPECT_EQ(back.camera.fx_px, cal.camera.fx_px);
  EXPECT_EQ(back.camera.distortion, cal.camera.distortion);
}

TEST_F(PlanarCli, BadInputIsNamedWithExitTwoAndNothingWritten) {
  std::string err;
  fs::create_directories(Path("empty"));
  cv::imwrite(Path("empty/grey.png"), cv::Mat(480, 640, CV_8U, cv::Scalar(128)));
  EXPECT_EQ(Run("calibrate camera --images " + Path("empty") + " --target chessboard --out " + Path("c.json"), &err), 2);
  EXPECT_NE(err.find("grey.png: skipped"), std::string::npos) << err;
  EXPECT_NE(err.find("show the board chessboard"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(Path("c.json")));

  std::ofstream(Path("bad.yml")) << "%YAML:1.0\nimage_width: 640\nimage_height: 480\n";
  EXPECT_EQ(Run("calibrate import-opencv " + Path("bad.yml") + " --out " + Path("c.json"), &err), 2);
  EXPECT_NE(err.find("camera_matrix"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(Path("c.json")));

  EXPECT_EQ(Run("calibrate export-opencv " + Path("no.json") + " --out " + Path("c.yml"), &err), 2);
  EXPECT_FALSE(fs::exists(Path("c.yml")));
  EXPECT_EQ(Run("calibrate laser --rig sim --calibration " + Path("no.json") + " --target charuco --out " + Path("c.json"), &err), 2);
  EXPECT_NE(err.find("two-plane target"), std::string::npos) << err;
}

TEST_F(PlanarCli, CalibratesOnTheSimulatedRigWithABoard) {
  std::string err;
  ASSERT_EQ(Run("calibrate camera --rig sim --target chessboard --views 6 --out " + Path("sim.json"), &err), 0) << err;
  const core::Calibration cal = core::ReadCalibration(Path("sim.json"));
  EXPECT_EQ(cal.camera.width_px, 1280);
  // The default rig's true focal length is 16 mm / 5.3 um = 3018.87 px; six views pin it to 0.2 %.
  EXPECT_NEAR(cal.camera.fx_px, 3018.87, 0.002 * 3018.87);
  EXPECT_LT(cal.camera_rms_px, 0.15);
}

}  // namespace
}  // namespace colorscan
