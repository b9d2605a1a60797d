// Color calibration on the simulated rig: the chart is found in the picture (its placement is
// only used to check the detection), the fit brings every patch near its true color, and a
// scan colored through the chart's correction is closer to the simulator's true colors than
// the same scan with the white balance alone.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <functional>
#include <fstream>

#include <nlohmann/json.hpp>

#include "app/calibration/calibration_capture.h"
#include "app/calibration/color_calibration.h"
#include "app/evaluation/ground_truth.h"
#include "app/project/project.h"
#include "app/scan/scan_session.h"
#include "core/common/errors.h"
#include "core/image/bayer.h"
#include "core/io/ply.h"
#include "hardware/rig.h"
#include "hardware/sim/sim_color_response.h"
#include "hardware/sim/sim_world.h"

namespace colorscan::app {
namespace {

namespace fs = std::filesystem;

const core::ColorChart& Chart() {
  static const core::ColorChart chart = core::ColorChartByName("colorchecker24");
  return chart;
}

hw::sim::ColorChartPlacement Placement(const hw::sim::SimWorld& world, double turn_deg, double roll_deg) {
  const auto& look = world.rig().camera.look_at_mm;
  return SimColorChartPlacement(Chart(), world.true_calibration().camera_from_world,
                                Eigen::Vector3d(look[0], look[1], look[2]), turn_deg, roll_deg);
}

// A picture of the chart held at (turn, roll), through the rig's camera.
hw::Picture ChartPicture(hw::Rig& rig, double turn_deg, double roll_deg) {
  rig.simulation->ShowColorChart(Placement(*rig.simulation, turn_deg, roll_deg));
  hw::Picture picture = CaptureTargetPicture(rig, std::chrono::milliseconds(2000));
  rig.simulation->ShowColorChart(std::nullopt);
  return picture;
}

TEST(ColorChartDetection, FindsEveryPatchWhereTheSimulatorPutIt) {
  hw::Rig rig = hw::OpenRig("sim");
  // Upside down and turned: the orientation must come from the patches, not from the pose.
  for (const auto& [turn, roll] : {std::pair{12.0, 4.0}, std::pair{-20.0, 183.0}}) {
    const hw::Picture picture = ChartPicture(rig, turn, roll);
    const core::ColorChartDetection d = core::DetectColorChart(core::ToRgb(picture.image, picture.format), Chart());
    ASSERT_TRUE(d.found) << d.reason;
    EXPECT_GE(d.patches_outlined, 20);
    const hw::sim::ColorChartRenderer truth(rig.simulation->rig(), rig.simulation->true_calibration());
    const hw::sim::ColorChartPlacement placement = Placement(*rig.simulation, turn, roll);
    for (int r = 0; r < Chart().rows; ++r)
      for (int c = 0; c < Chart().columns; ++c) {
        const Eigen::Vector2d centre_mm = Chart().PatchCornerMm(r, c) + Eigen::Vector2d::Constant(Chart().patch_mm / 2);
        const Eigen::Vector3d h = d.image_from_chart * Eigen::Vector3d(centre_mm.x(), centre_mm.y(), 1);
        const Eigen::Vector2d found = h.head<2>() / h[2];
        // The homography ignores the lens distortion: ~1 px at the chart's edge on this rig.
        EXPECT_LT((found - truth.TruePixel(placement, centre_mm)).norm(), 2.0) << "patch " << r << "," << c;
      }
    for (const Eigen::Vector3d& dn : d.patch_dn) EXPECT_TRUE(dn.allFinite());
  }
}

TEST(ColorChartDetection, APictureWithoutTheWholeChartIsRefusedWithAReason) {
  hw::Rig rig = hw::OpenRig("sim");
  const hw::Picture object = CaptureTargetPicture(rig, std::chrono::milliseconds(2000));
  const core::ColorChartDetection none = core::DetectColorChart(core::ToRgb(object.image, object.format), Chart());
  EXPECT_FALSE(none.found);
  EXPECT_FALSE(none.reason.empty());
  // The chart half out of the picture: a grid smaller than the chart's is never guessed.
  hw::sim::ColorChartPlacement off = Placement(*rig.simulation, 0, 0);
  off.world_from_chart.translation() += rig.simulation->true_calibration().camera_from_world.linear().transpose() *
                                        Eigen::Vector3d(75, 0, 0);
  rig.simulation->ShowColorChart(off);
  const hw::Picture half = CaptureTargetPicture(rig, std::chrono::milliseconds(2000));
  rig.simulation->ShowColorChart(std::nullopt);
  const core::ColorChartDetection partial = core::DetectColorChart(core::ToRgb(half.image, half.format), Chart());
  EXPECT_FALSE(partial.found);
  EXPECT_FALSE(partial.reason.empty());
  core::Calibration calibration = rig.simulation->true_calibration();
  try {
    CalibrateColorFromPicture(half.image, half.format, "half.png", Chart(), {}, &calibration);
    FAIL() << "fitted on a chart half out of view";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("half.png"), std::string::npos) << e.what();
  }
}

// The floor: after the correction the patches lie within 3 (8-bit sRGB RMS) of their
// true colors under the simulated light (the chart's published sRGB, which the simulator
// renders as the patches' albedo).
TEST(ColorCalibration, ThePatchesComeWithinThreeOfTheirTrueColors) {
  hw::Rig rig = hw::OpenRig("sim");
  core::Calibration calibration = rig.simulation->true_calibration();
  calibration.color.ccm.setIdentity();
  const ColorCalibrationResult result = CalibrateColorOnSim(rig, Chart(), {}, &calibration);
  RecordProperty("chart_rms", std::to_string(result.fit.rms));
  RecordProperty("chart_rms_white_balance_only", std::to_string(result.fit.rms_white_balance_only));
  ASSERT_EQ(result.fit.patches.size(), 24u);
  EXPECT_LE(result.fit.rms, 3.0);
  EXPECT_GT(result.fit.rms_white_balance_only, 2 * result.fit.rms);  // the matrix is needed on this rig
  // The measured matrix is the simulator's: the correction is not a fit to noise.
  const Eigen::Matrix3d truth = hw::sim::TrueColorMatrix(rig.simulation->rig().camera);
  EXPECT_LT((calibration.color.ccm - truth).cwiseAbs().maxCoeff(), 0.05) << calibration.color.ccm << "\n" << truth;
  EXPECT_FALSE(rig.simulation->showing_color_chart());
  EXPECT_FALSE(rig.laser->IsOn());
}

// The scanned object's color error against the simulator's true colors: one frame, every 4th
// step, scanned with the white balance alone and with the chart's correction.
double ScannedColorRmse(const core::Calibration& calibration, const std::string& name,
                        const std::string& rig_spec = "sim") {
  const std::string project = (fs::temp_directory_path() / ("colorscan_color_" + name + "_" + std::to_string(::getpid()))).string();
  fs::remove_all(project);
  PrepareOutputDirectory(project, false);
  hw::Rig rig = hw::OpenRig(rig_spec);
  ScanOptions options;
  options.frames = 1;
  options.project_dir = project;
  options.frame.step_stride = 4;
  core::SilentProgress progress;
  ScanProject(rig, calibration, rig_spec, name, options, progress);
  const core::PointCloud frame = core::ReadPly(project + "/frames/frame_000.ply");
  const double rmse = MeasureFrame(frame, ReadGroundTruth(project + "/ground_truth"), 0).color_rmse;
  fs::remove_all(project);
  return rmse;
}

TEST(ColorCalibration, TheScannedObjectsColorsGetCloserToTheTruth) {
  hw::Rig rig = hw::OpenRig("sim");
  core::Calibration white_balance_only = rig.simulation->true_calibration();
  white_balance_only.color.ccm.setIdentity();
  core::Calibration with_chart = white_balance_only;
  CalibrateColorOnSim(rig, Chart(), {}, &with_chart);
  const double before = ScannedColorRmse(white_balance_only, "wb");
  const double after = ScannedColorRmse(with_chart, "chart");
  RecordProperty("object_color_rmse_white_balance_only", std::to_string(before));
  RecordProperty("object_color_rmse_chart", std::to_string(after));
  std::cout << "object color RMSE: white balance only " << before << ", with the chart's matrix " << after << "\n";
  EXPECT_LT(after, before - 1.0);
  EXPECT_LE(after, 8.0);  // the scan's own floor
}

// The default rig's camera against an ideal one (white light, no crosstalk; the same noise):
// the matrix amplifies each point's noise by its rows' norms (about 1.3 to 1.5 here), so the
// corrected colors may be that much noisier than an ideal camera's, but no more.
TEST(ColorCalibration, CorrectedColorsAreWithinTheMatrixsNoiseGainOfAnIdealCamera) {
  nlohmann::json ideal = nlohmann::json::parse(hw::sim::DefaultSimRigJson());
  ideal["camera"]["illuminant_rgb"] = {1, 1, 1};
  ideal["camera"]["color_crosstalk"] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const std::string rig_file = (fs::temp_directory_path() / ("colorscan_ideal_color_" + std::to_string(::getpid()) + ".json")).string();
  std::ofstream(rig_file) << ideal.dump(2);
  hw::Rig ideal_rig = hw::OpenRig(rig_file);
  const double ideal_rmse = ScannedColorRmse(ideal_rig.simulation->true_calibration(), "ideal", rig_file);
  hw::Rig rig = hw::OpenRig("sim");
  core::Calibration with_chart = rig.simulation->true_calibration();
  const ColorCalibrationResult fit = CalibrateColorOnSim(rig, Chart(), {}, &with_chart);
  const double after = ScannedColorRmse(with_chart, "chart_vs_ideal");
  fs::remove(rig_file);
  double gain = 0;
  for (int k = 0; k < 3; ++k) gain = std::max(gain, with_chart.color.ccm.row(k).norm());
  RecordProperty("object_color_rmse_ideal_camera", std::to_string(ideal_rmse));
  std::cout << "object color RMSE: ideal camera " << ideal_rmse << ", default camera with the chart " << after
            << " (largest row norm of the matrix " << gain << ")\n";
  EXPECT_LE(after, gain * ideal_rmse);
  EXPECT_LT(fit.fit.rms, 3.0);
}

TEST(SimColorResponse, WhiteStillReadsColorWhiteAndTheTrueMatrixUndoesTheRest) {
  const hw::sim::SimCameraConfig camera = hw::sim::SimRigByName("sim").camera;
  const Eigen::Matrix3d scene_to_dn = hw::sim::CameraFromScene(camera);
  const Eigen::Vector3d white_span(camera.color_white_dn[0] - camera.black_level_dn,
                                   camera.color_white_dn[1] - camera.black_level_dn,
                                   camera.color_white_dn[2] - camera.black_level_dn);
  EXPECT_LT((scene_to_dn * Eigen::Vector3d::Ones() - white_span).norm(), 1e-9);
  const Eigen::Vector3d albedo(0.6, 0.2, 0.05);  // an orange
  const Eigen::Vector3d balanced = (scene_to_dn * albedo).cwiseQuotient(white_span);
  EXPECT_GT((balanced - albedo).norm(), 0.01);  // the crosstalk is there
  EXPECT_LT((hw::sim::TrueColorMatrix(camera) * balanced - albedo).norm(), 1e-9);
}

TEST(SimColorResponse, ABadColorResponseInARigFileIsRefusedNamingTheField) {
  const auto refused = [](const std::function<void(nlohmann::json&)>& change, const std::string& field) {
    nlohmann::json rig = nlohmann::json::parse(hw::sim::DefaultSimRigJson());
    change(rig);
    try {
      hw::sim::ParseSimRig(rig.dump(), "rig.json");
      ADD_FAILURE() << "accepted " << rig["camera"].dump();
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  refused([](nlohmann::json& r) { r["camera"]["color_crosstalk"] = {{1, 0, 0}, {1, 0, 0}, {0, 0, 1}}; },
          "camera.color_crosstalk");
  refused([](nlohmann::json& r) { r["camera"]["color_crosstalk"] = {{1, 0, 0}, {0, 1, 0}}; }, "camera.color_crosstalk");
  refused([](nlohmann::json& r) { r["camera"]["illuminant_rgb"] = {1, 0, 1}; }, "camera.illuminant_rgb");
}

}  // namespace
}  // namespace colorscan::app
