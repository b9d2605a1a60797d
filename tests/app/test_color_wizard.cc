// The color chart wizard's engine walked on the simulated rig as a service engineer would: a
// capture with the chart partly out of view is refused with the reason and retaken, the good
// one is accepted and saved, and the saved matrix is the simulator's; a photograph without the
// chart is refused naming the file; steps out of order are refused by name.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "app/calibration/calibration_capture.h"
#include "app/calibration/color_calibration.h"
#include "app/calibration/color_wizard.h"
#include "core/calibration/calibration_file.h"
#include "core/common/errors.h"
#include "hardware/rig.h"
#include "hardware/sim/sim_world.h"

namespace colorscan::app {
namespace {

namespace fs = std::filesystem;

class ColorWizardTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("colorscan_colorwizard_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    // As `calibrate camera` leaves it: the true geometry, no color matrix yet.
    camera_only_ = rig_.simulation->true_calibration();
    camera_only_.color.ccm.setIdentity();
  }
  void TearDown() override { fs::remove_all(dir_); }

  const core::ColorChart chart_ = core::ColorChartByName("colorchecker24");
  hw::Rig rig_ = hw::OpenRig("sim");
  core::Calibration camera_only_;
  fs::path dir_;
};

TEST_F(ColorWizardTest, ABadCaptureIsRefusedThenRetakenAndTheSavedMatrixIsTheSimulators) {
  ColorWizard wizard(camera_only_, chart_);
  EXPECT_EQ(wizard.state(), ColorWizardState::kPlaceChart);
  {
    const SimChartInView held(rig_, chart_, SimChartHold::kPartlyOutOfView);
    const ColorCapture& bad = wizard.Capture(rig_);
    EXPECT_FALSE(bad.accepted);
    EXPECT_NE(bad.reason.find("camera picture 1"), std::string::npos) << bad.reason;
    EXPECT_NE(bad.reason.find("not found"), std::string::npos) << bad.reason;
  }
  EXPECT_EQ(wizard.state(), ColorWizardState::kReviewCapture);
  EXPECT_THROW(wizard.Accept(), core::InputError);
  EXPECT_THROW(wizard.Save(""), core::InputError);
  wizard.Retake();
  ASSERT_EQ(wizard.state(), ColorWizardState::kPlaceChart);
  {
    const SimChartInView held(rig_, chart_);
    const ColorCapture& good = wizard.Capture(rig_);
    ASSERT_TRUE(good.accepted) << good.reason;
    EXPECT_EQ(good.source, "camera picture 2");
  }
  EXPECT_FALSE(rig_.simulation->showing_color_chart());
  EXPECT_FALSE(rig_.laser->IsOn());
  const ColorCapture& capture = wizard.capture();
  // Every patch's error before (the identity matrix the file had) and after the chart.
  ASSERT_EQ(capture.result.fit.patches.size(), 24u);
  ASSERT_EQ(capture.before.size(), 24u);
  EXPECT_LE(capture.result.fit.rms, 3.0);
  EXPECT_GT(core::RmsOf(capture.before), 2 * capture.result.fit.rms);
  wizard.Accept();
  const std::string path = (dir_ / "color.json").string();
  wizard.Save(path);
  EXPECT_EQ(wizard.state(), ColorWizardState::kSaved);
  const core::Calibration saved = core::ReadCalibration(path);
  const Eigen::Matrix3d truth = rig_.simulation->true_calibration().color.ccm;
  EXPECT_LT((saved.color.ccm - truth).cwiseAbs().maxCoeff(), 0.02) << saved.color.ccm << "\n" << truth;
  EXPECT_FALSE(saved.color.ccm.isIdentity(0.02));
  // The geometry is kept as it was.
  EXPECT_DOUBLE_EQ(saved.camera.fx_px, camera_only_.camera.fx_px);
  EXPECT_EQ(saved.laser.planes.size(), camera_only_.laser.planes.size());
}

TEST_F(ColorWizardTest, APhotographWithoutTheChartIsRefusedNamingItAndAGoodOneIsAccepted) {
  ColorWizard wizard(camera_only_, chart_);
  const hw::Picture object = CaptureTargetPicture(rig_, std::chrono::milliseconds(2000));
  const ColorCapture& refused = wizard.Load(object.image, object.format, "object.png");
  EXPECT_FALSE(refused.accepted);
  EXPECT_NE(refused.reason.find("object.png"), std::string::npos) << refused.reason;
  EXPECT_TRUE(refused.before.empty());
  // A second picture without a retake first is out of order.
  EXPECT_THROW(wizard.Load(object.image, object.format, "again.png"), core::InputError);
  wizard.Retake();
  hw::Picture chart_picture;
  {
    const SimChartInView held(rig_, chart_);
    chart_picture = CaptureTargetPicture(rig_, std::chrono::milliseconds(2000));
  }
  const ColorCapture& accepted = wizard.Load(chart_picture.image, chart_picture.format, "chart.png");
  ASSERT_TRUE(accepted.accepted) << accepted.reason;
  EXPECT_EQ(accepted.rgb.channels, 3);
  EXPECT_GE(accepted.result.detection.patches_outlined, 20);
  wizard.Accept();
  const core::Calibration saved = wizard.Save("");  // nothing written, the calibration returned
  EXPECT_LT((saved.color.ccm - rig_.simulation->true_calibration().color.ccm).cwiseAbs().maxCoeff(), 0.02);
  EXPECT_TRUE(fs::is_empty(dir_));
}

}  // namespace
}  // namespace colorscan::app
