#include <gtest/gtest.h>

#include <random>
#include <tuple>

#include <Eigen/Geometry>

#include "core/triangulation/line_triangulator.h"
#include "core/triangulation/triangulate.h"

namespace colorscan::core {
namespace {

// A camera 420 mm from the origin with the default rig's barrel distortion, and a rotating
// laser plane 200 mm to its right (about the default rig's geometry).
Calibration RigLikeCalibration() {
  Calibration cal;
  cal.camera.width_px = 1280;
  cal.camera.height_px = 1024;
  cal.camera.fx_px = cal.camera.fy_px = 3019;
  cal.camera.cx_px = 645.5;
  cal.camera.cy_px = 508;
  cal.camera.distortion = {-0.12, 0.09, 0.0004, -0.0003, 0};
  Eigen::Isometry3d world_from_camera = Eigen::Isometry3d::Identity();
  world_from_camera.translation() = Eigen::Vector3d(0, 0, -420);
  cal.camera_from_world = world_from_camera.inverse();
  RotatingPlaneModel model;
  model.axis_point_mm = {200, 0, -420};
  model.axis_dir = Eigen::Vector3d::UnitY();
  const Eigen::Vector3d normal = Eigen::Vector3d(1, 0, 0.45).normalized();  // ~25 degrees
  model.plane_at_zero = {normal.x(), normal.y(), normal.z(), -normal.dot(model.axis_point_mm)};
  model.step_deg = 0.05625;
  model.first_step = -200;
  cal.laser.rotating = model;
  cal.laser.first_step = -200;
  for (int k = -200; k < 200; ++k) cal.laser.planes.push_back(model.PlaneAtStep(k));
  return cal;
}

// The fast path (undistortion grid, ray-plane form of Eq. (3)) against the reference
// (Newton undistortion per pixel, the 3x3 system of Eq. (3)) on 20 000 random samples over
// the whole picture and the whole sweep: the same samples kept; each fast point lies on its
// plane (3e-4 mm) and projects back onto its sample's pixel through the exact lens model
// within 2e-3 px (a length in mm would be dominated by the rays that graze the plane, where
// any pixel error is amplified up to a hundredfold).
TEST(LineTriangulator, MatchesTheReferenceOnRandomSamples) {
  const Calibration cal = RigLikeCalibration();
  const LineTriangulator fast(cal);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.f, 1279.f);
  double worst_px = 0, worst_plane_mm = 0;
  std::size_t compared = 0;
  for (int line = 0; line < 40; ++line) {
    const int step = -200 + int(rng() % 400);
    std::vector<LineSample> samples(500);
    for (LineSample& s : samples) {
      s.row = int(rng() % 1024);
      s.u_px = u(rng);
    }
    const auto a = fast.Triangulate(step, samples);
    const auto b = TriangulateLine(cal, step, samples);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_EQ(a[i].sample_index, b[i].sample_index);
      const Eigen::Vector3d x = a[i].x_in_world_mm.cast<double>();
      const LineSample& s = samples[a[i].sample_index];
      const Eigen::Vector2d back = ProjectToPixel(cal.camera, cal.camera_from_world * x);
      worst_px = std::max(worst_px, (back - Eigen::Vector2d(s.u_px, s.row)).norm());
      const Eigen::Vector4d plane = *cal.laser.PlaneAtStep(step);
      worst_plane_mm = std::max(worst_plane_mm, std::abs(plane.head<3>().dot(x) + plane[3]));
    }
    compared += a.size();
  }
  EXPECT_GT(compared, 15000u);
  EXPECT_LT(worst_px, 2e-3);
  EXPECT_LT(worst_plane_mm, 3e-4);  // float32 points: ulps of 3e-5 mm at 300 mm
}

TEST(LineTriangulator, RotatingModelAloneGivesThePerStepPoints) {
  const Calibration per_step = RigLikeCalibration();
  Calibration rotating_only = per_step;
  rotating_only.laser.planes.clear();
  const LineTriangulator a(per_step), b(rotating_only);
  std::vector<LineSample> samples;
  for (int v = 0; v < 1024; v += 7) samples.push_back({v, 300.f + 0.3f * v, 100, 1, 1});
  for (int step : {-150, 0, 123}) {
    const auto pa = a.Triangulate(step, samples), pb = b.Triangulate(step, samples);
    ASSERT_EQ(pa.size(), pb.size());
    ASSERT_FALSE(pa.empty());
    for (std::size_t i = 0; i < pa.size(); ++i) EXPECT_LT((pa[i].x_in_world_mm - pb[i].x_in_world_mm).norm(), 1e-4);
  }
  Calibration none = per_step;
  none.laser.planes.clear();
  none.laser.rotating.reset();
  EXPECT_TRUE(LineTriangulator(none).Triangulate(0, samples).empty());
}

TEST(LineTriangulator, HorizontalLinesGiveThePointsOfTheirPixels) {
  const Calibration cal = RigLikeCalibration();
  const LineTriangulator vertical(cal), horizontal(cal, {4, LineOrientation::kHorizontal});
  std::vector<LineSample> along_rows, along_columns;
  for (int i = 0; i < 200; ++i) {
    const float u = 100.25f + 5.5f * i, v = 700.f - 2.f * i;  // integer rows for the first, integer columns
    along_rows.push_back({int(v), u, 100, 1, 1});
    along_columns.push_back({int(std::lround(u)), v + 0.37f, 100, 1, 1});
  }
  for (const auto& [tri, samples, orientation] :
       {std::tuple(&vertical, along_rows, LineOrientation::kVertical),
        std::tuple(&horizontal, along_columns, LineOrientation::kHorizontal)}) {
    const auto fast = tri->Triangulate(0, samples);
    const auto reference = TriangulateLine(cal, 0, samples, orientation);
    ASSERT_EQ(fast.size(), reference.size());
    ASSERT_GT(fast.size(), 100u);
    for (std::size_t i = 0; i < fast.size(); ++i)
      EXPECT_LT((fast[i].x_in_world_mm - reference[i].x_in_world_mm).norm(), 2e-3);
  }
}

TEST(LineTriangulator, SamplesOutsideThePictureAreSkipped) {
  const Calibration cal = RigLikeCalibration();
  const LineTriangulator fast(cal);
  const std::vector<LineSample> samples = {{-1, 600, 0, 0, 0}, {1024, 600, 0, 0, 0}, {500, -3, 0, 0, 0},
                                           {500, 700.5f, 0, 0, 0}};
  const auto points = fast.Triangulate(0, samples);
  ASSERT_EQ(points.size(), 1u);
  EXPECT_EQ(points[0].sample_index, 3);
}

}  // namespace
}  // namespace colorscan::core
