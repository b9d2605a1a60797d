// Fusion with known answers: overlapping frames of one surface average into one point per
// voxel on the surface, and a darker exposure of one frame is compensated.
#include <gtest/gtest.h>

#include "core/common/errors.h"
#include "core/fusion/cloud_fusion.h"
#include "core/registration/cloud_geometry.h"
#include "tests/core/registration_fixtures.h"

namespace colorscan::core {
namespace {

using testing_support::Pose;
using testing_support::ViewOf;

TEST(CloudFusion, CompensatesExposureAndBlendsWithoutSeams) {
  const TriangleMesh plane = hw::sim::MakeRectangle({0, 0, 0}, {30, 0, 0}, {0, 30, 0}, 6, 6, {180, 120, 60});
  const PointCloud a = ViewOf(plane, {0, 0, 1}, 0.2f, 0.0f, 1);
  // Frame b sees the same plane from a frame moved by a known pose, with 0.7x the exposure.
  const Eigen::Isometry3d b_from_model = Pose(40, {1, 2, 3}, {10, 5, -3});
  PointCloud b = Transformed(ViewOf(plane, {0, 0, 1}, 0.2f, 0.0f, 2), b_from_model);
  for (auto& c : b.colors)
    for (auto& v : c) v = std::uint8_t(std::lround(v * 0.7));
  std::vector<FusionFrame> frames = {{&a, Eigen::Isometry3d::Identity(), Eigen::Vector3d(15, 15, 300)},
                                     {&b, b_from_model.inverse(), b_from_model * Eigen::Vector3d(15, 15, 300)}};
  const CloudFusionResult r = FuseClouds(frames);
  EXPECT_NEAR(r.gains[1].x(), 1 / 0.7, 0.03);
  EXPECT_NEAR(r.gains[1].z(), 1 / 0.7, 0.05);
  ASSERT_GT(r.cloud.size(), 1000u);
  int worst = 0;
  double worst_z = 0;
  for (std::size_t i = 0; i < r.cloud.size(); ++i) {
    worst = std::max({worst, std::abs(r.cloud.colors[i][0] - 180), std::abs(r.cloud.colors[i][1] - 120),
                      std::abs(r.cloud.colors[i][2] - 60)});
    worst_z = std::max(worst_z, double(std::abs(r.cloud.positions_mm[i].z())));
  }
  EXPECT_LE(worst, 3);        // no seam where frame b's darker points join
  EXPECT_LT(worst_z, 1e-3);   // fused points stay on the plane
  EXPECT_GT(std::abs(r.cloud.normals[0].z()), 0.999f);
}

TEST(CloudFusion, RefusesAnInvalidVoxel) {
  CloudFusionOptions o;
  o.voxel_mm = 0;
  EXPECT_THROW(FuseClouds({}, o), InputError);
}

}  // namespace
}  // namespace colorscan::core
