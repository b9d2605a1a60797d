// The turntable axis fit (core/calibration/turntable_fit.h) on synthetic views with a known
// axis, and the calibration file's `turntable` block (version 3).
#include <gtest/gtest.h>

#include <random>

#include <nlohmann/json.hpp>

#include "core/calibration/calibration_file.h"
#include "core/calibration/turntable_fit.h"
#include "core/common/errors.h"

namespace colorscan::core {
namespace {

constexpr double kStepDeg = 360.0 / 12800;

TurntableAxis TrueAxis() {
  TurntableAxis a;
  a.axis_dir = Eigen::Vector3d(0.004, -0.003, 1).normalized();
  a.axis_point_mm = Eigen::Vector3d(1.5, -2.0, 0.0);
  a.axis_point_mm -= a.axis_point_mm.dot(a.axis_dir) * a.axis_dir;  // the point nearest the origin, as the fit reports
  a.deg_per_step = kStepDeg;
  return a;
}

// Pits on the two planes of a drone-like target: (x, 0, z) and (0, y, z), 10 mm apart.
std::vector<Eigen::Vector3d> TargetPoints() {
  std::vector<Eigen::Vector3d> points;
  for (int a = 1; a <= 6; ++a)
    for (int z = 1; z <= 6; ++z) points.push_back({10.0 * a, 0, 10.0 * z}), points.push_back({0, 10.0 * a, 10.0 * z});
  return points;
}

struct Noise {
  double rotation_deg = 0, translation_mm = 0, angle_deg = 0;
};

// Views at `steps` of a target at home pose `home`, each pose perturbed as PnP and the drive would.
std::vector<TurntableView> Views(const TurntableAxis& axis, const std::vector<int>& steps, const Noise& noise) {
  std::mt19937 random(11);
  std::normal_distribution<double> unit(0, 1);
  Eigen::Isometry3d home = Eigen::Isometry3d::Identity();
  home.linear() = Eigen::AngleAxisd(0.2, Eigen::Vector3d(0.1, 0.2, 1).normalized()).toRotationMatrix();
  home.translation() << -20, -25, 0;
  std::vector<TurntableView> views;
  for (const int step : steps) {
    TurntableView v;
    v.name = "view at " + std::to_string(step);
    v.step = step;
    const double angle = axis.deg_per_step * step + (step == 0 ? 0 : noise.angle_deg * unit(random));
    const Eigen::Vector3d w(unit(random), unit(random), unit(random));
    Eigen::Isometry3d pnp_error = Eigen::Isometry3d::Identity();
    pnp_error.linear() = Eigen::AngleAxisd(noise.rotation_deg * M_PI / 180, w.normalized()).toRotationMatrix();
    pnp_error.translation() = noise.translation_mm * Eigen::Vector3d(unit(random), unit(random), unit(random));
    v.world_from_target = pnp_error * RotationAboutAxis(axis.axis_point_mm, axis.axis_dir, angle) * home;
    v.target_points_mm = TargetPoints();
    views.push_back(v);
  }
  return views;
}

// Five views about step 0, the same five one turn later (as calibrate turntable takes them).
std::vector<int> TwoTurns() { return {-800, -400, 0, 400, 800, 12000, 12400, 12800, 13200, 13600}; }

double AngleBetweenDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180 / M_PI;
}

TEST(TurntableFit, ExactViewsGiveTheExactAxis) {
  const TurntableAxis truth = TrueAxis();
  const TurntableFitResult r = FitTurntableAxis(Views(truth, TwoTurns(), {}));
  EXPECT_LT(AngleBetweenDeg(r.axis.axis_dir, truth.axis_dir), 1e-6);
  EXPECT_LT((r.axis.axis_point_mm - truth.axis_point_mm).norm(), 1e-6);
  EXPECT_NEAR(r.axis.deg_per_step, kStepDeg, 1e-12);
  EXPECT_LT(r.axis.rms_mm, 1e-6);
  EXPECT_TRUE(r.bad_views.empty());
  EXPECT_NEAR(r.view_angle_deg.back(), 13600 * kStepDeg, 1e-6);  // one full turn on, not wrapped
}

TEST(TurntableFit, NoisyViewsMeetTheFloorAndTheStandardDeviationsCoverTheErrors) {
  // About what the simulated rig's PnP shows (views 0.001 to 0.012 mm RMS off the fitted axis,
  // docs/calibration.md) and the simulated drive's angle error.
  const TurntableAxis truth = TrueAxis();
  const TurntableFitResult r = FitTurntableAxis(Views(truth, TwoTurns(), {0.002, 0.005, 0.01}));
  const double direction_error_deg = AngleBetweenDeg(r.axis.axis_dir, truth.axis_dir);
  const Eigen::Vector3d point_error = r.axis.axis_point_mm - truth.axis_point_mm;
  const double across_mm = (point_error - point_error.dot(truth.axis_dir) * truth.axis_dir).norm();
  const double step_error_pct = 100 * std::abs(r.axis.deg_per_step - kStepDeg) / kStepDeg;
  EXPECT_LT(direction_error_deg, 0.01);
  EXPECT_LT(across_mm, 0.05);
  EXPECT_LT(step_error_pct, 0.01);
  // The reported standard deviations are of the size of the errors (within 5 sd, above 0).
  EXPECT_GT(r.axis.axis_dir_sd_deg, 0);
  EXPECT_LT(direction_error_deg, 5 * r.axis.axis_dir_sd_deg);
  EXPECT_LT(across_mm, 5 * r.axis.axis_point_sd_mm);
  EXPECT_LT(std::abs(r.axis.deg_per_step - kStepDeg), 5 * r.axis.deg_per_step_sd);
}

TEST(TurntableFit, AViewOfATargetThatMovedIsNamed) {
  std::vector<TurntableView> views = Views(TrueAxis(), TwoTurns(), {});
  views[3].world_from_target.translation() += Eigen::Vector3d(2, 0, 0);  // knocked on the platter
  const TurntableFitResult r = FitTurntableAxis(views);
  EXPECT_NE(r.bad_views.find(views[3].name), std::string::npos) << r.bad_views;
}

TEST(TurntableFit, TooFewViewsOrTooLittleTurnAreRefused) {
  const TurntableAxis truth = TrueAxis();
  EXPECT_THROW(FitTurntableAxis(Views(truth, {0, 400}, {})), InputError);
  EXPECT_THROW(FitTurntableAxis(Views(truth, {400, 400, 400}, {})), InputError);
  try {
    FitTurntableAxis(Views(truth, {0, 20, 40, 60}, {}));  // 2 degrees in all
    ADD_FAILURE() << "a fit over 2 degrees of turn was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("span"), std::string::npos) << e.what();
  }
}

std::string CalibrationWithTurntable() {
  Calibration cal;
  cal.camera.width_px = 1280, cal.camera.height_px = 1024;
  cal.camera.fx_px = cal.camera.fy_px = 3000, cal.camera.cx_px = 640, cal.camera.cy_px = 512;
  cal.camera_from_world.translation() = Eigen::Vector3d(0, 0, 400);
  cal.laser.planes = {Eigen::Vector4d(1, 0, 0, -10)};
  cal.turntable = TrueAxis();
  cal.turntable->rms_mm = 0.004, cal.turntable->axis_dir_sd_deg = 0.001, cal.turntable->views = 10;
  return CalibrationToJson(cal);
}

TEST(TurntableCalibrationFile, TheBlockRoundTripsAsVersion3) {
  const std::string text = CalibrationWithTurntable();
  EXPECT_EQ(nlohmann::json::parse(text)["version"], 3);
  const Calibration back = ParseCalibration(text, "cal.json");
  ASSERT_TRUE(back.turntable.has_value());
  EXPECT_LT((back.turntable->axis_dir - TrueAxis().axis_dir).norm(), 1e-15);
  EXPECT_LT((back.turntable->axis_point_mm - TrueAxis().axis_point_mm).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(back.turntable->deg_per_step, kStepDeg);
  EXPECT_EQ(back.turntable->views, 10);
}

void ExpectRefusedNaming(const std::function<void(nlohmann::json&)>& change, const std::string& field) {
  nlohmann::json j = nlohmann::json::parse(CalibrationWithTurntable());
  change(j);
  try {
    ParseCalibration(j.dump(), "cal.json");
    ADD_FAILURE() << "accepted; expected an error naming " << field;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

TEST(TurntableCalibrationFile, AnOlderVersionWithTheBlockAndBadFieldsAreRefusedByName) {
  ExpectRefusedNaming([](auto& j) { j["version"] = 2; }, "version");  // a version-2 reader would drop the axis
  ExpectRefusedNaming([](auto& j) { j["turntable"]["axis_dir"] = {0, 0, 2}; }, "turntable.axis_dir");
  ExpectRefusedNaming([](auto& j) { j["turntable"].erase("axis_point_mm"); }, "turntable.axis_point_mm");
  ExpectRefusedNaming([](auto& j) { j["turntable"]["deg_per_step"] = 0; }, "turntable.deg_per_step");
  ExpectRefusedNaming([](auto& j) { j["turntable"]["rms_mm"] = "small"; }, "turntable.rms_mm");
}

}  // namespace
}  // namespace colorscan::core
