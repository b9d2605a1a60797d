#include <gtest/gtest.h>

#include "core/camera/camera_model.h"

namespace colorscan::core {
namespace {

CameraIntrinsics BarrelCamera() {
  CameraIntrinsics c;
  c.width_px = 1280;
  c.height_px = 1024;
  c.fx_px = c.fy_px = 3018.87;
  c.cx_px = 645.0;
  c.cy_px = 508.0;
  c.distortion = {-0.12, 0.09, 0.0004, -0.0003, 0.01};
  return c;
}

TEST(CameraModel, UndistortInvertsDistortAcrossTheImage) {
  const CameraIntrinsics c = BarrelCamera();
  for (double x = -0.25; x <= 0.25; x += 0.05)
    for (double y = -0.2; y <= 0.2; y += 0.05) {
      const Eigen::Vector2d ideal(x, y);
      const Eigen::Vector2d back = Undistort(c, Distort(c, ideal));
      EXPECT_NEAR((back - ideal).norm(), 0.0, 1e-12) << x << ", " << y;
    }
}

TEST(CameraModel, BarrelDistortionPullsCornersInward) {
  const CameraIntrinsics c = BarrelCamera();
  const Eigen::Vector2d ideal(0.2, 0.15);
  EXPECT_LT(Distort(c, ideal).norm(), ideal.norm());
}

TEST(CameraModel, PixelRayProjectsBackToItsPixel) {
  const CameraIntrinsics c = BarrelCamera();
  for (const Eigen::Vector2d& pixel : {Eigen::Vector2d(0, 0), Eigen::Vector2d(1279, 1023), Eigen::Vector2d(640.3, 17.8)}) {
    const Eigen::Vector3d point = 420.0 * PixelRay(c, pixel);
    EXPECT_NEAR((ProjectToPixel(c, point) - pixel).norm(), 0.0, 1e-8);
  }
}

TEST(CameraModel, UndistortPixelIsIdentityWithoutDistortion) {
  CameraIntrinsics c = BarrelCamera();
  c.distortion = {0, 0, 0, 0, 0};
  const Eigen::Vector2d pixel(100.25, 900.75);
  EXPECT_NEAR((UndistortPixel(c, pixel) - pixel).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace colorscan::core
