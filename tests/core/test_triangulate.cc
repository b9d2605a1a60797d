#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "core/triangulation/triangulate.h"

namespace colorscan::core {
namespace {

// A camera 420 mm from the origin looking at it, with barrel distortion.
Calibration TestCalibration() {
  Calibration cal;
  cal.camera.width_px = 1280;
  cal.camera.height_px = 1024;
  cal.camera.fx_px = cal.camera.fy_px = 3000;
  cal.camera.cx_px = 640;
  cal.camera.cy_px = 512;
  cal.camera.distortion = {-0.1, 0.05, 0.0002, 0.0001, 0};
  Eigen::Isometry3d world_from_camera = Eigen::Isometry3d::Identity();
  world_from_camera.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(0.2, 1, 0.1).normalized()).toRotationMatrix();
  world_from_camera.translation() = world_from_camera.linear() * Eigen::Vector3d(0, 0, -420);
  cal.camera_from_world = world_from_camera.inverse();
  return cal;
}

Eigen::Vector4d PlaneThrough(const Eigen::Vector3d& point, const Eigen::Vector3d& normal) {
  const Eigen::Vector3d n = normal.normalized();
  return {n.x(), n.y(), n.z(), -n.dot(point)};
}

TEST(Triangulate, Eq3RecoversAPointOnTheLaserPlane) {
  const Calibration cal = TestCalibration();
  const Eigen::Vector3d truth(12.5, -30.25, 7.0);
  const Eigen::Vector4d plane = PlaneThrough(truth, {1, 0.2, 0.3});
  const Eigen::Vector2d pixel = ProjectToPixel(cal.camera, cal.camera_from_world * truth);
  const auto x = TriangulatePixel(cal, pixel, plane);
  ASSERT_TRUE(x.has_value());
  EXPECT_NEAR((*x - truth).norm(), 0.0, 1e-7);
}

TEST(Triangulate, RayParallelToThePlaneGivesNoPoint) {
  const Calibration cal = TestCalibration();
  const Eigen::Isometry3d world_from_camera = cal.camera_from_world.inverse();
  const Eigen::Vector3d center = world_from_camera.translation();
  const Eigen::Vector3d axis = world_from_camera.linear().col(2);
  // A plane that holds the optical axis: the centre pixel's ray lies in it.
  const Eigen::Vector3d normal = axis.cross(Eigen::Vector3d::UnitY()).normalized();
  const Eigen::Vector4d plane = PlaneThrough(center, normal);
  const Eigen::Vector2d center_pixel = ProjectToPixel(cal.camera, Eigen::Vector3d(0, 0, 1));
  EXPECT_FALSE(TriangulatePixel(cal, center_pixel, plane).has_value());
}

TEST(Triangulate, LineUsesThePlaneOfItsStepAndSkipsUnknownSteps) {
  Calibration cal = TestCalibration();
  cal.laser.first_step = 100;
  cal.laser.planes = {PlaneThrough({0, 0, 50}, {0, 0, 1}), PlaneThrough({0, 10, 0}, {1, 0, 0.5})};
  LineSample sample;
  sample.row = 600;
  sample.u_px = 700.25f;
  const Eigen::Vector3d expected = *TriangulatePixel(cal, {700.25, 600}, cal.laser.planes[1]);
  const auto points = TriangulateLine(cal, 101, {sample});
  ASSERT_EQ(points.size(), 1u);
  EXPECT_NEAR((points[0].x_in_world_mm.cast<double>() - expected).norm(), 0.0, 1e-4);
  // The point lies on step 101's plane, not on step 100's.
  EXPECT_NEAR(cal.laser.planes[1].head<3>().dot(expected) + cal.laser.planes[1][3], 0.0, 1e-9);
  EXPECT_TRUE(TriangulateLine(cal, 99, {sample}).empty());
  EXPECT_TRUE(TriangulateLine(cal, 102, {sample}).empty());
}

TEST(Triangulate, RotatingPlaneModelServesStepsOutsideTheList) {
  RotatingPlaneModel model;
  model.axis_point_mm = {10, 20, 30};
  model.axis_dir = Eigen::Vector3d::UnitZ();
  model.plane_at_zero = PlaneThrough(model.axis_point_mm, Eigen::Vector3d::UnitX());
  model.step_deg = 0.5;
  LaserCalibration laser;
  laser.rotating = model;
  const auto plane = laser.PlaneAtStep(180);  // 90 degrees: the normal turns from x to y
  ASSERT_TRUE(plane.has_value());
  EXPECT_NEAR(((*plane).head<3>() - Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((*plane).head<3>().dot(model.axis_point_mm) + (*plane)[3], 0.0, 1e-12);
}

}  // namespace
}  // namespace colorscan::core
