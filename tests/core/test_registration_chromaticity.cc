// The chromaticity term of ICP (IcpOptions::chromaticity_weight) on a case geometry cannot
// decide: two samplings of one painted plane, the source darker (shading scales r, g and b
// alike), moved along the plane by a known motion. Point-to-plane distances leave the motion
// along the plane free; the paint's chromaticity gradients pin it.
#include <gtest/gtest.h>

#include <cmath>

#include "core/registration/cloud_geometry.h"
#include "core/registration/icp.h"
#include "core/registration/pose_graph.h"

namespace colorscan::core {
namespace {

// Paint on the plane z = 0: a grey ground with three soft spots of different hues (2 mm wide).
Rgb8 PaintAt(double x_mm, double y_mm, double brightness) {
  struct Spot { double x, y; Eigen::Vector3d rgb; };
  const Spot spots[] = {{-5, -4, {200, 60, 60}}, {6, -2, {60, 90, 200}}, {0, 7, {80, 190, 80}}};
  Eigen::Vector3d rgb(150, 150, 150);
  for (const Spot& s : spots) {
    const double w = std::exp(-((x_mm - s.x) * (x_mm - s.x) + (y_mm - s.y) * (y_mm - s.y)) / (2 * 2.0 * 2.0));
    rgb = (1 - w) * rgb + w * s.rgb;
  }
  rgb *= brightness;
  return {std::uint8_t(std::lround(rgb.x())), std::uint8_t(std::lround(rgb.y())), std::uint8_t(std::lround(rgb.z()))};
}

// The painted plane sampled on a 0.4 mm grid shifted by `offset_mm`, over 30 x 30 mm, in the
// paint's coordinates moved by `placed`.
PointCloud PaintedPlane(const Eigen::Vector2d& offset_mm, double brightness, const Eigen::Isometry3d& placed) {
  PointCloud c;
  for (double y = -15 + offset_mm.y(); y < 15; y += 0.4)
    for (double x = -15 + offset_mm.x(); x < 15; x += 0.4) {
      c.positions_mm.push_back((placed * Eigen::Vector3d(x, y, 0)).cast<float>());
      c.normals.push_back((placed.linear() * Eigen::Vector3d::UnitZ()).cast<float>());
      c.colors.push_back(PaintAt(x, y, brightness));
    }
  return c;
}

struct Outcome {
  double rotation_deg, translation_mm;
};

// ICP from the identity of a source placed at target_from_source^-1; its error against that.
Outcome Register(double chromaticity_weight) {
  Eigen::Isometry3d target_from_source = Eigen::Isometry3d::Identity();
  target_from_source.linear() = Eigen::AngleAxisd(0.4 * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  target_from_source.translation() = Eigen::Vector3d(0.3, -0.2, 0);
  const PointCloud target = PaintedPlane({0, 0}, 1.0, Eigen::Isometry3d::Identity());
  const PointCloud source = PaintedPlane({0.17, 0.23}, 0.7, target_from_source.inverse());
  IcpOptions o;
  o.levels = {{0, 2.0f, 60, false, 1e-8, 1e-7, 0, true}};
  o.color_weight = 0;
  o.max_source_points = 0;
  o.chromaticity_weight = chromaticity_weight;
  const IcpResult r = RefineIcp(source, target, Eigen::Isometry3d::Identity(), o);
  const Eigen::Isometry3d error = r.target_from_source * target_from_source.inverse();
  return {RotationAngleDeg(error), TranslationAtMm(error, Eigen::Vector3d::Zero())};
}

TEST(IcpChromaticity, PinsTheSlidingAlongAPaintedPlaneThatGeometryLeavesFree) {
  const Outcome geometry_only = Register(0);
  // The plane alone cannot see the motion along it: the start's error remains.
  EXPECT_GT(geometry_only.translation_mm, 0.2);
  const Outcome with_paint = Register(10);
  EXPECT_LT(with_paint.rotation_deg, 0.02);
  EXPECT_LT(with_paint.translation_mm, 0.01);
}

TEST(IcpChromaticity, ChromaticityIgnoresBrightness) {
  const Eigen::Vector2f bright = Chromaticity({200, 100, 50}), dark = Chromaticity({100, 50, 25});
  EXPECT_NEAR(bright.x(), 200.0 / 350, 1e-6);
  EXPECT_NEAR(bright.y(), 100.0 / 350, 1e-6);
  EXPECT_LT((bright - dark).norm(), 1e-6);
}

}  // namespace
}  // namespace colorscan::core
