// Picking and the pure helpers of the viewport (no window needed): which point a click picks,
// the shading colors, and cropping.

#include <gtest/gtest.h>

#include "ui/io/cloud_edit.h"
#include "ui/viewport/point_picking.h"
#include "ui/viewport/shading.h"

namespace colorscan::ui {
namespace {

// With the identity as clip_from_world, NDC = world: x, y in [-1, 1] map onto a 200 x 100
// view, z is the depth (smaller is nearer).
PickQuery QueryAt(double x_px, double y_px) {
  PickQuery query;
  query.width_px = 200;
  query.height_px = 100;
  query.click_px = Eigen::Vector2d(x_px, y_px);
  query.radius_px = 3;
  return query;
}

TEST(PointPicking, PicksThePointNearestToTheViewerUnderTheClick) {
  // Two points on the same screen spot (the view's centre) at depths 0.5 and -0.2, and one
  // far to the right.
  const std::vector<Eigen::Vector3f> points = {{0, 0, 0.5f}, {0, 0, -0.2f}, {0.9f, 0, -0.9f}};
  EXPECT_EQ(PickNearestPoint(points, QueryAt(100, 50)), std::optional<std::size_t>(1));
  // x = 0.9 is at (0.9 + 1) / 2 * 200 = 190 px.
  EXPECT_EQ(PickNearestPoint(points, QueryAt(190, 50)), std::optional<std::size_t>(2));
  EXPECT_EQ(PickNearestPoint(points, QueryAt(150, 50)), std::nullopt);  // nothing within 3 px
}

TEST(PointPicking, YGrowsDownwardOnScreen) {
  // NDC y = 0.5 (up) is a quarter of the height from the top: 25 px.
  const std::vector<Eigen::Vector3f> points = {{0, 0.5f, 0}};
  EXPECT_EQ(PickNearestPoint(points, QueryAt(100, 25)), std::optional<std::size_t>(0));
  EXPECT_EQ(PickNearestPoint(points, QueryAt(100, 75)), std::nullopt);
}

TEST(PointPicking, IgnoresPointsOutsideTheClipBoxAndBeyondTheFarPlane) {
  const std::vector<Eigen::Vector3f> points = {{0, 0, -0.5f}, {0, 0, 0.5f}, {0, 0, 1.5f}};
  PickQuery query = QueryAt(100, 50);
  query.clip = Eigen::AlignedBox3f(Eigen::Vector3f(-1, -1, 0), Eigen::Vector3f(1, 1, 2));
  EXPECT_EQ(PickNearestPoint(points, query), std::optional<std::size_t>(1));  // 0 is clipped
  const std::vector<Eigen::Vector3f> far_only = {{0, 0, 1.5f}};
  EXPECT_EQ(PickNearestPoint(far_only, QueryAt(100, 50)), std::nullopt);
}

TEST(PointPicking, PolygonSelectsWhatProjectsInsideIt) {
  // A square outline over the view's left half: x from 10 to 90 px, y from 10 to 90 px.
  const std::vector<Eigen::Vector3f> points = {{-0.5f, 0, 0}, {0.5f, 0, 0}, {-0.5f, 0.95f, 0}};
  const std::vector<Eigen::Vector2d> outline = {{10, 10}, {90, 10}, {90, 90}, {10, 90}};
  // (-0.5, 0) is at (50, 50); (0.5, 0) at (150, 50); (-0.5, 0.95) at (50, 2.5), above.
  EXPECT_EQ(PointsInsidePolygon(points, QueryAt(0, 0), outline), (std::vector<bool>{true, false, false}));
  EXPECT_EQ(PointsInsidePolygon(points, QueryAt(0, 0), {{10, 10}, {90, 90}}), (std::vector<bool>(3, false)));
}

TEST(Shading, NormalAndFrameColorsAreTheirDefinitions) {
  core::PointCloud cloud;
  cloud.positions_mm = {{0, 0, 0}, {1, 0, 0}};
  cloud.normals = {{0, 0, 1}, {-1, 0, 0}};
  const auto normal = ShadePoints(cloud, {}, Shading::kNormal);
  EXPECT_EQ(normal[0], (core::Rgb8{128, 128, 255}));  // (n + 1) / 2 * 255, rounded
  EXPECT_EQ(normal[1], (core::Rgb8{0, 128, 128}));
  const auto frames = ShadePoints(cloud, {3, 7}, Shading::kFrame);
  EXPECT_EQ(frames[0], FrameColor(3));
  EXPECT_EQ(frames[1], FrameColor(7));
  EXPECT_NE(FrameColor(3), FrameColor(7));
}

TEST(Shading, FallsBackToTheMeasuredColorWhenTheCloudLacksTheAttribute) {
  core::PointCloud cloud;
  cloud.positions_mm = {{0, 0, 0}};
  cloud.colors = {{10, 20, 30}};
  EXPECT_FALSE(CanShade(cloud, {}, Shading::kNormal));
  EXPECT_FALSE(CanShade(cloud, {}, Shading::kCurvature));
  EXPECT_EQ(ShadePoints(cloud, {}, Shading::kNormal)[0], (core::Rgb8{10, 20, 30}));
}

TEST(Shading, CurvatureRunsFromBlueWhenFlatToRedWhenCurved) {
  core::PointCloud cloud;
  for (int i = 0; i < 100; ++i) {
    cloud.positions_mm.emplace_back(static_cast<float>(i), 0.0f, 0.0f);
    cloud.curvature.push_back(static_cast<float>(i));
  }
  const auto colors = ShadePoints(cloud, {}, Shading::kCurvature);
  EXPECT_EQ(colors[0], (core::Rgb8{0, 0, 255}));
  EXPECT_EQ(colors[99], (core::Rgb8{255, 0, 0}));  // above the 95th percentile: saturated red
}

TEST(CloudEdit, CropKeepsThePointsInsideWithTheirAttributesAndFaces) {
  core::PointCloud cloud;
  cloud.positions_mm = {{0, 0, 0}, {5, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  cloud.colors = {{1, 1, 1}, {2, 2, 2}, {3, 3, 3}, {4, 4, 4}};
  cloud.quality = {0.1f, 0.2f, 0.3f, 0.4f};
  cloud.faces = {{0, 2, 3}, {0, 1, 2}};
  const std::vector<std::uint16_t> frames = {0, 1, 2, 3};
  const EditedCloud kept =
      CropToBox(cloud, frames, Eigen::AlignedBox3f(Eigen::Vector3f(-1, -1, -1), Eigen::Vector3f(2, 2, 1)));
  ASSERT_EQ(kept.cloud.size(), 3u);  // the point at x = 5 is cut
  EXPECT_EQ(kept.cloud.colors[1], (core::Rgb8{3, 3, 3}));
  EXPECT_FLOAT_EQ(kept.cloud.quality[2], 0.4f);
  EXPECT_EQ(kept.frame_of_point, (std::vector<std::uint16_t>{0, 2, 3}));
  // The face through the cut point is gone; the other is renumbered.
  ASSERT_EQ(kept.cloud.faces.size(), 1u);
  EXPECT_EQ(kept.cloud.faces[0], (std::array<std::int32_t, 3>{0, 1, 2}));
}

}  // namespace
}  // namespace colorscan::ui
