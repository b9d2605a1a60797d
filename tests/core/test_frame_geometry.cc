#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include <Eigen/Geometry>

#include "core/common/errors.h"
#include "core/frame/frame_geometry.h"

namespace colorscan::core {
namespace {

const Eigen::Vector3f kViewpoint(0, 0, 400);

// An organized frame of a height field z = height(x, y) sampled on a grid (x from the step,
// y from the row, as a laser sweep gives it), every `stride`-th step filled.
OrganizedFrame HeightFieldFrame(const std::function<float(float, float)>& height, int stride = 1) {
  OrganizedFrame frame(0, 100, 100);
  for (int k = 0; k < 100; k += stride)
    for (int r = 0; r < 100; ++r) {
      FramePoint& p = frame.at(k, r);
      const float x = (k - 50) * 0.4f, y = (r - 50) * 0.15f;
      p.x_in_world_mm = {x, y, height(x, y)};
      p.valid = true;
      p.quality = 1;
    }
  return frame;
}

float Sphere(float radius, float x, float y) { return std::sqrt(radius * radius - x * x - y * y); }

TEST(FrameGeometry, NormalsOfASphereAreRadialAndFaceTheCamera) {
  const OrganizedFrame frame = HeightFieldFrame([](float x, float y) { return Sphere(40, x, y); });
  const PointCloud cloud = FramePointCloud(frame, kViewpoint);
  ASSERT_EQ(cloud.size(), frame.ValidCount());
  ASSERT_TRUE(cloud.has_normals());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3f expected = cloud.positions_mm[i].normalized();
    // Within 1.5 degrees: at the grid's border the neighbourhood is one-sided and sees the
    // normal of a point up to two grid steps inward (0.8 mm / 40 mm = 1.1 degrees).
    EXPECT_GT(cloud.normals[i].dot(expected), std::cos(1.5 * M_PI / 180)) << i;
  }
}

// Surface variation (lambda0 / sum): 0 on a plane, growing as the radius of curvature shrinks.
TEST(FrameGeometry, CurvatureIsZeroOnAPlaneAndGrowsWithSphereCurvature) {
  const auto mean_curvature = [](const PointCloud& cloud) {
    double sum = 0;
    for (float c : cloud.curvature) sum += c;
    return sum / cloud.size();
  };
  const PointCloud plane = FramePointCloud(HeightFieldFrame([](float x, float y) { return 0.1f * x - 0.2f * y; }), kViewpoint);
  const PointCloud big = FramePointCloud(HeightFieldFrame([](float x, float y) { return Sphere(60, x, y); }), kViewpoint);
  const PointCloud small = FramePointCloud(HeightFieldFrame([](float x, float y) { return Sphere(25, x, y); }), kViewpoint);
  EXPECT_LT(mean_curvature(plane), 1e-6);
  EXPECT_GT(mean_curvature(big), 1e-5);
  EXPECT_GT(mean_curvature(small), 3 * mean_curvature(big));
  for (float c : small.curvature) EXPECT_LE(c, 1.f / 3 + 1e-6f);
}

TEST(FrameGeometry, MeshCoversTheGridCounterClockwiseFromTheCamera) {
  const PointCloud cloud = FramePointCloud(HeightFieldFrame([](float x, float y) { return Sphere(40, x, y); }), kViewpoint);
  EXPECT_EQ(cloud.faces.size(), 2u * 99 * 99);  // two triangles per grid cell
  for (const auto& f : cloud.faces) {
    const Eigen::Vector3f& a = cloud.positions_mm[f[0]];
    const Eigen::Vector3f n = (cloud.positions_mm[f[1]] - a).cross(cloud.positions_mm[f[2]] - a);
    EXPECT_GT(n.dot(kViewpoint - a), 0);
  }
}

TEST(FrameGeometry, MeshNeverBridgesADepthJumpOrAShadow) {
  OrganizedFrame frame = HeightFieldFrame([](float, float y) { return y < 0 ? 0.f : -20.f; });
  for (int k = 60; k < 70; ++k)
    for (int r = 0; r < 100; ++r) frame.at(k, r).valid = false;  // a shadow: no points
  const PointCloud cloud = FramePointCloud(frame, kViewpoint);
  ASSERT_FALSE(cloud.faces.empty());
  for (const auto& f : cloud.faces) {
    const bool upper = cloud.positions_mm[f[0]].z() > -10;
    float lo_step = 1e9, hi_step = -1e9;
    for (int i : f) {
      EXPECT_EQ(cloud.positions_mm[i].z() > -10, upper);  // all three on one side of the jump
      lo_step = std::min(lo_step, float(cloud.step[i]));
      hi_step = std::max(hi_step, float(cloud.step[i]));
    }
    EXPECT_FALSE(lo_step < 60 && hi_step >= 70) << "a face across the shadow";
  }
}

TEST(FrameGeometry, IsolatedOutliersAreRemoved) {
  OrganizedFrame frame = HeightFieldFrame([](float, float) { return 0.f; });
  frame.at(30, 40).x_in_world_mm.z() = 5;  // a spike
  for (int k = 85; k <= 95; ++k)
    for (int r = 60; r <= 80; ++r) frame.at(k, r).valid = k == 90 && r == 70;  // one lonely point
  const PointCloud cloud = FramePointCloud(frame, kViewpoint);
  EXPECT_EQ(cloud.size(), frame.ValidCount() - 2);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    EXPECT_FALSE(cloud.step[i] == 30 && cloud.row[i] == 40);
    EXPECT_FALSE(cloud.step[i] == 90 && cloud.row[i] == 70);
  }
  FrameGeometryOptions keep_all;
  keep_all.min_connected_neighbors = 0;
  EXPECT_EQ(FramePointCloud(frame, kViewpoint, keep_all).size(), frame.ValidCount());
}

TEST(FrameGeometry, ASweepWithAStepStrideIsMeshedAcrossTheEmptySteps) {
  const OrganizedFrame frame = HeightFieldFrame([](float x, float y) { return Sphere(40, x, y); }, 4);
  const PointCloud cloud = FramePointCloud(frame, kViewpoint);
  EXPECT_EQ(cloud.size(), frame.ValidCount());
  EXPECT_EQ(cloud.faces.size(), 2u * 24 * 99);
}

TEST(FrameGeometry, InvalidOptionsAreRefusedByName) {
  const OrganizedFrame frame = HeightFieldFrame([](float, float) { return 0.f; });
  FrameGeometryOptions bad;
  bad.max_edge_factor = 0.5;
  try {
    FramePointCloud(frame, kViewpoint, bad);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("max_edge_factor"), std::string::npos);
  }
}

TEST(FrameGeometry, ToPointCloudCarriesGeometryOnceAViewpointIsSet) {
  OrganizedFrame frame = HeightFieldFrame([](float x, float y) { return Sphere(40, x, y); });
  EXPECT_FALSE(frame.ToPointCloud().has_normals());
  frame.set_viewpoint_mm(kViewpoint);
  const PointCloud cloud = frame.ToPointCloud();
  EXPECT_TRUE(cloud.has_normals());
  EXPECT_TRUE(cloud.has_curvature());
  EXPECT_TRUE(cloud.has_faces());
  EXPECT_TRUE(cloud.has_organized_index());
}

}  // namespace
}  // namespace colorscan::core
