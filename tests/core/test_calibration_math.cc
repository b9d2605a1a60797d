// The calibration's mathematics on cases with known answers: the two-plane target file, the
// paper's Eq. (4) and the decomposition of M, the TLS plane, the rotating plane model, the
// camera-only calibration file.
#include <gtest/gtest.h>

#include <random>

#include <Eigen/Geometry>

#include "core/calibration/calibration_file.h"
#include "core/calibration/camera_calibration.h"
#include "core/calibration/laser_plane_calibration.h"
#include "core/calibration/rotating_plane_fit.h"
#include "core/calibration/two_plane_target.h"
#include "core/common/errors.h"
#include "tests/core/rotating_model_fixture.h"

namespace colorscan::core {
namespace {

void ExpectInputErrorNaming(const std::function<void()>& f, const std::string& word) {
  try {
    f();
    FAIL() << "no error; expected one naming " << word;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(word), std::string::npos) << e.what();
  }
}

const char* kTarget = R"({"format": "colorscan-target", "version": 1, "type": "two-plane", "rows": 8, "columns": 9,
  "pitch_mm": 10, "pit_diameter_mm": 5, "first_column_mm": 10, "first_row_mm": 10, "plane_width_mm": 100,
  "plane_height_mm": 90})";

std::string Replaced(std::string text, const std::string& from, const std::string& to) {
  return text.replace(text.find(from), from.size(), to);
}

TEST(TwoPlaneTarget, BuiltInDroneHasItsPitsOnTheTwoPlanes) {
  const TwoPlaneTarget t = TwoPlaneTargetByName("drone");
  EXPECT_EQ(t.PitsPerPlane(), 72);
  EXPECT_EQ(t.PitCenter(TargetPlane::kA, 0, 0), Eigen::Vector3d(10, 0, 10));
  EXPECT_EQ(t.PitCenter(TargetPlane::kB, 7, 8), Eigen::Vector3d(0, 90, 80));
}

TEST(TwoPlaneTarget, BadFieldsAndNewerVersionsAreNamed) {
  EXPECT_NO_THROW(ParseTwoPlaneTarget(kTarget, "t.json"));
  ExpectInputErrorNaming([] { ParseTwoPlaneTarget(Replaced(kTarget, "\"rows\": 8", "\"rows\": \"8\""), "t.json"); }, "rows");
  ExpectInputErrorNaming([] { ParseTwoPlaneTarget(Replaced(kTarget, "\"pit_diameter_mm\": 5", "\"pit_diameter_mm\": 12"), "t.json"); },
                         "pit_diameter_mm");
  ExpectInputErrorNaming([] { ParseTwoPlaneTarget(Replaced(kTarget, "\"plane_width_mm\": 100,", ""), "t.json"); },
                         "plane_width_mm");
  ExpectInputErrorNaming([] { ParseTwoPlaneTarget(Replaced(kTarget, "\"version\": 1", "\"version\": 3"), "t.json"); },
                         "version 3");
  ExpectInputErrorNaming([] { TwoPlaneTargetByName("no-such-target.json"); }, "no-such-target.json");
}

struct Scene {
  Eigen::Matrix3d k;
  Eigen::Isometry3d camera_from_world;
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector2d> pixels;
};

// The drone's pits seen by a known pinhole camera (no distortion): exact pixels.
Scene DroneScene() {
  Scene s;
  s.k << 3000, 0, 645, 0, 2990, 508, 0, 0, 1;
  const Eigen::Vector3d centre(330, 330, 230), look_at(45, 45, 45);
  const Eigen::Vector3d z = (look_at - centre).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized(), y = z.cross(x);
  Eigen::Isometry3d world_from_camera = Eigen::Isometry3d::Identity();
  world_from_camera.linear() << x, y, z;
  world_from_camera.translation() = centre;
  s.camera_from_world = world_from_camera.inverse();
  const TwoPlaneTarget t = TwoPlaneTargetByName("drone");
  for (TargetPlane plane : {TargetPlane::kA, TargetPlane::kB})
    for (int r = 0; r < t.rows; ++r)
      for (int c = 0; c < t.columns; ++c) {
        s.points.push_back(t.PitCenter(plane, r, c));
        s.pixels.push_back((s.k * (s.camera_from_world * s.points.back())).hnormalized());
      }
  return s;
}

TEST(LinearCalibration, EquationFourRecoversTheProjectionAndItsFactors) {
  const Scene s = DroneScene();
  const Eigen::Matrix<double, 3, 4> m = SolveProjectionLinear(s.points, s.pixels);
  for (std::size_t i = 0; i < s.points.size(); ++i)
    EXPECT_LT(((m * s.points[i].homogeneous()).hnormalized() - s.pixels[i]).norm(), 1e-6);
  Eigen::Matrix3d k;
  Eigen::Isometry3d pose;
  DecomposeProjection(m, &k, &pose);
  EXPECT_LT((k - s.k).norm(), 1e-4);
  EXPECT_LT((pose.matrix() - s.camera_from_world.matrix()).norm(), 1e-6);
}

TEST(LinearCalibration, PointsOnOnePlaneAreRefused) {
  Scene s = DroneScene();
  std::vector<Eigen::Vector3d> flat(s.points.begin(), s.points.begin() + 72);
  std::vector<Eigen::Vector2d> flat_pixels(s.pixels.begin(), s.pixels.begin() + 72);
  ExpectInputErrorNaming([&] { SolveProjectionLinear(flat, flat_pixels); }, "plane");
}

TEST(CameraCalibration, RefinementRecoversACameraWithDistortionFromExactPixels) {
  const Scene s = DroneScene();
  CameraIntrinsics truth;
  truth.width_px = 1280, truth.height_px = 1024;
  truth.fx_px = s.k(0, 0), truth.fy_px = s.k(1, 1), truth.cx_px = s.k(0, 2), truth.cy_px = s.k(1, 2);
  truth.distortion = {-0.1, 0.05, 0.0003, -0.0002, 0};
  CalibrationView view;
  view.name = "exact";
  view.x_in_target_mm = s.points;
  for (const auto& p : s.points) view.pixels.push_back(ProjectToPixel(truth, s.camera_from_world * p));
  CameraCalibrationOptions options;
  options.width_px = 1280, options.height_px = 1024;
  const CameraCalibrationResult r = CalibrateCamera({view}, options);
  EXPECT_LT(r.rms_px, 1e-3);
  EXPECT_NEAR(r.camera.fx_px, truth.fx_px, 0.05);
  EXPECT_NEAR(r.camera.cy_px, truth.cy_px, 0.05);
  EXPECT_NEAR(r.camera.distortion[0], truth.distortion[0], 1e-3);
  ExpectInputErrorNaming([] { CalibrateCamera({}, CameraCalibrationOptions{}); }, "width_px");
}

TEST(PlaneFit, TotalLeastSquaresFindsTheExactPlane) {
  const Eigen::Vector3d n = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  const Eigen::Vector3d u = n.unitOrthogonal(), v = n.cross(u);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 50; ++i) points.push_back(7.0 * n + (i % 7) * u + (i / 7) * 2.0 * v);
  double rms = 1;
  const Eigen::Vector4d plane = FitPlaneTls(points, &rms);
  EXPECT_LT(rms, 1e-6);
  EXPECT_NEAR(std::abs(plane.head<3>().dot(n)), 1.0, 1e-12);
  for (const auto& p : points) EXPECT_NEAR(plane.head<3>().dot(p) + plane[3], 0, 1e-9);
}

// Lines of points on the planes of a known rotating model, one line per step (as on the
// target's planes), and a full plane's worth on a few crossing steps.
TEST(RotatingPlane, FittedOverAllStepsFromAGuessOfAFewPlanes) {
  const RotatingPlaneModel truth = testing_support::MakeRotatingModel();
  std::vector<StepPoints> steps;
  std::vector<int> crossing;
  std::vector<Eigen::Vector4d> planes;
  std::mt19937 random(3);
  std::normal_distribution<double> noise(0, 0.005);
  for (int k = 0; k < 390; k += 10) {
    const Eigen::Vector4d plane = truth.PlaneAtStep(k);
    StepPoints s;
    s.step = k;
    for (int i = 0; i < 60; ++i) {
      const Eigen::Vector3d p = testing_support::PointOnStepPlane(truth, k, 350 + i, i - 30);
      s.points_mm.push_back(p + noise(random) * plane.head<3>());  // p lies on the plane
    }
    steps.push_back(s);
    if (k >= 140 && k <= 160) {
      crossing.push_back(k);
      planes.push_back(plane + Eigen::Vector4d(0, 0, 0, noise(random)));
    }
  }
  const auto guess = GuessRotatingPlane(crossing, planes);
  ASSERT_TRUE(guess.has_value());
  double rms = 1;
  const RotatingPlaneModel fitted = FitRotatingPlane(steps, *guess, &rms);
  EXPECT_LT(rms, 0.01);
  const Eigen::Vector3d middle(45, 45, 45);
  for (int k = 0; k < 390; k += 10) {
    const Eigen::Vector4d t = truth.PlaneAtStep(k), f = fitted.PlaneAtStep(k);
    const double sign = t.head<3>().dot(f.head<3>()) < 0 ? -1 : 1;
    EXPECT_NEAR(sign * (f.head<3>().dot(middle) + f[3]), t.head<3>().dot(middle) + t[3], 0.01) << k;
  }
}

// One line per placement on the planes of a known rotating model: two placements whose lines
// lie 30 mm apart fix each step's plane; lines of two placements that are the same line do not.
TEST(LaserPlanes, LinesOfTwoPlacementsFixAStepsPlaneWhereOneLineCannot) {
  const RotatingPlaneModel truth = testing_support::MakeRotatingModel();
  const auto line = [&](int step, double from_axis_mm) {
    std::vector<Eigen::Vector3d> points;
    for (int i = 0; i < 60; ++i) points.push_back(testing_support::PointOnStepPlane(truth, step, from_axis_mm, i - 30));
    return points;
  };
  std::vector<TargetLaserPoints> sweep;
  for (int k = 0; k < 20; ++k) {
    TargetLaserPoints first, second;
    first.step = second.step = k;
    second.placement = 1;
    first.on_a_mm = line(k, 400);
    second.on_b_mm = line(k, k == 7 ? 400 : 430);  // step 7: both placements saw the same line
    sweep.push_back(first);
    sweep.push_back(second);
  }
  const LaserPlaneCalibrationResult r = CalibrateLaserPlanes(sweep);
  ASSERT_EQ(r.per_step.size(), 19u);
  for (const auto& p : r.per_step) {
    EXPECT_NE(p.step, 7);
    EXPECT_EQ(p.lines, 2);
    EXPECT_FALSE(p.crosses_both);  // each placement saw one plate only
    const Eigen::Vector4d t = truth.PlaneAtStep(p.step);
    EXPECT_NEAR(std::abs(p.plane.head<3>().dot(t.head<3>())), 1.0, 1e-12) << p.step;
    EXPECT_NEAR(std::abs(p.plane[3]), std::abs(t[3]), 1e-6) << p.step;
  }
}

TEST(CalibrationFile, CameraOnlyFilesRoundTripAndNewerVersionsAreNamed) {
  Calibration cal;
  cal.camera.width_px = 1280, cal.camera.height_px = 1024;
  cal.camera.fx_px = cal.camera.fy_px = 3000, cal.camera.cx_px = 640, cal.camera.cy_px = 512;
  const std::string text = CalibrationToJson(cal);
  EXPECT_EQ(text.find("\"laser\""), std::string::npos);
  EXPECT_TRUE(ParseCalibration(text, "cal.json").laser.empty());
  ExpectInputErrorNaming([&] { ParseCalibration(Replaced(text, "\"version\": 1", "\"version\": 4"), "cal.json"); },
                         "version 4");
}

}  // namespace
}  // namespace colorscan::core
