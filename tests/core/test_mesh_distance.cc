#include <gtest/gtest.h>

#include <cmath>

#include "core/evaluation/mesh_distance.h"

namespace colorscan::core {
namespace {

// A flat square of 10 x 10 cells, 2 mm each, in the z = 0 plane; red on the left, blue right.
TriangleMesh Square() {
  TriangleMesh mesh;
  for (int i = 0; i <= 10; ++i)
    for (int j = 0; j <= 10; ++j) {
      mesh.vertices_mm.emplace_back(2.f * j, 2.f * i, 0.f);
      mesh.colors.push_back(j <= 5 ? Rgb8{255, 0, 0} : Rgb8{0, 0, 255});
    }
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) {
      const int a = i * 11 + j;
      mesh.faces.push_back({a, a + 1, a + 12});
      mesh.faces.push_back({a, a + 12, a + 11});
    }
  return mesh;
}

TEST(MeshDistance, DistanceAboveInsideAndBesideTheSurface) {
  const TriangleMesh square = Square();
  const MeshDistance distance(square);
  EXPECT_NEAR(distance.Closest({5.3f, 7.1f, 0.25f}).distance_mm, 0.25, 1e-6);
  EXPECT_NEAR(distance.Closest({5.3f, 7.1f, -3.0f}).distance_mm, 3.0, 1e-6);
  // Beyond the edge x = 20: the closest point is on the edge.
  EXPECT_NEAR(distance.Closest({23.0f, 10.0f, 4.0f}).distance_mm, 5.0, 1e-5);
  EXPECT_NEAR(distance.Closest({23.0f, 10.0f, 4.0f}).point_mm.x(), 20.0, 1e-5);
}

TEST(MeshDistance, ColorIsInterpolatedAtTheClosestPoint) {
  const TriangleMesh square = Square();
  const MeshDistance distance(square);
  EXPECT_NEAR(distance.Closest({2.0f, 3.0f, 1.0f}).color_srgb.x(), 255, 1e-3);
  EXPECT_NEAR(distance.Closest({18.0f, 3.0f, 1.0f}).color_srgb.z(), 255, 1e-3);
  // Half way across the cell between the last red and first blue column.
  EXPECT_NEAR(distance.Closest({11.0f, 4.0f, 0.0f}).color_srgb.x(), 127.5, 1e-2);
}

TEST(MeshDistance, SurfaceAccuracyOfKnownOffsets) {
  const TriangleMesh square = Square();
  PointCloud cloud;
  for (int i = 0; i < 100; ++i) {
    cloud.positions_mm.emplace_back(1.f + 0.17f * i, 3.f + 0.1f * i, (i % 2 ? 0.1f : -0.1f));
    cloud.colors.push_back({255, 0, 0});
  }
  const SurfaceAccuracy a = MeasureSurfaceAccuracy(cloud, square);
  EXPECT_EQ(a.points, 100u);
  EXPECT_NEAR(a.surface_rms_mm, 0.1, 1e-6);
  EXPECT_NEAR(a.surface_p95_mm, 0.1, 1e-6);
}

}  // namespace
}  // namespace colorscan::core
