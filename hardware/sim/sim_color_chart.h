#pragma once
// Pictures of the 24-patch color chart (core/calibration/color_chart.h) in the simulated rig:
// a flat board placed anywhere in the world, seen through the rig's lens distortion, lit by the
// scene's uniform light and recorded with the camera's color response (sim_color_response.h),
// Bayer mosaic, shot and read noise. Each pixel averages 4 x 4 samples of its footprint, so
// patch edges are antialiased as a real lens and sensor would blur them.

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "core/calibration/calibration.h"
#include "core/calibration/color_chart.h"
#include "core/image/image.h"
#include "hardware/sim/sim_renderer.h"
#include "hardware/sim/sim_rig_config.h"

namespace colorscan::hw::sim {

struct ColorChartPlacement {
  core::ColorChart chart;
  // Chart frame (x along a row, y down a column, z into the board; the printed face looks
  // toward -z) to world.
  Eigen::Isometry3d world_from_chart = Eigen::Isometry3d::Identity();
};

class ColorChartRenderer {
 public:
  ColorChartRenderer(const SimRigConfig& rig, const core::Calibration& truth);

  // A picture of the chart at `placement` in the scene's light (through the filter when it is
  // closed); the laser line is not drawn (the chart is only photographed with the laser off).
  core::Image8 Render(const ColorChartPlacement& placement, const Lighting& lighting,
                      std::uint64_t picture_index) const;
  core::PixelFormat Format() const;
  // The true (distorted) pixel of a chart point, for tests.
  Eigen::Vector2d TruePixel(const ColorChartPlacement& placement, const Eigen::Vector2d& x_mm) const;

 private:
  std::vector<float> ExpectedSignal(const ColorChartPlacement& placement, float scale) const;
  Eigen::Vector3f AlbedoAt(const core::ColorChart& chart, const Eigen::Vector2d& x_mm) const;

  SimRigConfig rig_;
  core::Calibration truth_;
  SensorNoise sensor_{20, 0xC0102ull};
};

}  // namespace colorscan::hw::sim
