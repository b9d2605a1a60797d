#include <gtest/gtest.h>

#include <cmath>

#include "core/common/errors.h"
#include "core/pipeline/frame_pipeline.h"

namespace colorscan::core {
namespace {

// A 400 x 100 camera at the world origin looking along +z, and one laser plane per step.
Calibration SmallRig() {
  Calibration cal;
  cal.camera.width_px = 400;
  cal.camera.height_px = 100;
  cal.camera.fx_px = cal.camera.fy_px = 1000;
  cal.camera.cx_px = 200;
  cal.camera.cy_px = 50;
  const Eigen::Vector3d n = Eigen::Vector3d(1, 0, -0.4).normalized();
  cal.laser.planes = {{n.x(), n.y(), n.z(), -100 * n.z()}};  // through (0, 0, 100)
  return cal;
}

// A line at column 200.3 whose surface is dark in the upper half and bright in the lower, on a
// linear sensor (black 4 DN), at an exposure.
Image8 DarkAndBright(double exposure_us) {
  Image8 image(400, 100, 1);
  const double sigma = 1.2, k = 1.0 / (std::sqrt(2.0) * sigma);
  for (int v = 0; v < 100; ++v)
    for (int u = 0; u < 400; ++u) {
      const double profile = std::sqrt(M_PI / 2) * sigma * (std::erf((u + 0.5 - 200.3) * k) - std::erf((u - 0.5 - 200.3) * k));
      image.row(v)[u] = std::uint8_t(std::lround(std::min(255.0, 4 + (v < 50 ? 0.001 : 0.05) * exposure_us * profile)));
    }
  return image;
}

TEST(FramePipeline, SeveralExposuresOfAStepFillEveryRow) {
  const Calibration cal = SmallRig();
  FramePipelineOptions options;
  options.line.max_saturated_samples = 0;
  FramePipeline single(cal, 0, 1, options), merged(cal, 0, 1, options);
  EXPECT_EQ(single.AddLaserPicture(0, DarkAndBright(4000), PixelFormat::kMono8), 50u);
  EXPECT_EQ(merged.AddLaserPictures(0, {DarkAndBright(4000), DarkAndBright(200000)}, {4000, 200000}, PixelFormat::kMono8),
            100u);
  // Every point on the laser plane.
  const Eigen::Vector4d plane = cal.laser.planes[0];
  for (int r = 0; r < 100; ++r) {
    ASSERT_TRUE(merged.frame().at(0, r).valid) << r;
    EXPECT_NEAR(plane.head<3>().dot(merged.frame().at(0, r).x_in_world_mm.cast<double>()) + plane[3], 0, 1e-3);
  }
  EXPECT_THROW(merged.AddLaserPictures(0, {DarkAndBright(4000)}, {4000, 8000}, PixelFormat::kMono8), InputError);
}

}  // namespace
}  // namespace colorscan::core
