// The export frame: re-centred on the ground, the chosen axis up.
#include <gtest/gtest.h>

#include "core/geometry/model_frame.h"
#include "tests/core/format_test_util.h"

namespace colorscan::core {
namespace {

TEST(ModelFrame, RecenterPutsTheBoxMiddleAtTheOriginAndTheLowestPointOnTheGround) {
  PointCloud c = testing::Tetrahedron();  // box x 0..10.5, y 0..20.25, z 0..30.125
  for (auto& p : c.positions_mm) p += Eigen::Vector3f(100, -50, 7);
  ToModelFrame(c, {});
  EXPECT_TRUE(c.positions_mm[1].isApprox(Eigen::Vector3f(5.25f, -10.125f, 0)));
  EXPECT_TRUE(c.positions_mm[3].isApprox(Eigen::Vector3f(-5.25f, -10.125f, 30.125f)));
  EXPECT_EQ(c.normals[3], Eigen::Vector3f(0, 0, 1));  // a shift turns no normal
}

TEST(ModelFrame, YUpTurnsWorldZIntoY) {
  PointCloud c = testing::Tetrahedron();
  ToModelFrame(c, {.recenter = false, .up = UpAxis::kY});
  EXPECT_TRUE(c.positions_mm[3].isApprox(Eigen::Vector3f(0, 30.125f, 0)));   // world +z is +y
  EXPECT_TRUE(c.positions_mm[2].isApprox(Eigen::Vector3f(0, 0, -20.25f)));   // world +y is -z
  EXPECT_TRUE(c.normals[3].isApprox(Eigen::Vector3f(0, 1, 0)));
  // Right-handed: the turn keeps the winding, so outward normals stay outward.
  const Eigen::Matrix3f turn = ModelFrameTransform(testing::Tetrahedron(), {.recenter = false, .up = UpAxis::kY}).linear();
  EXPECT_FLOAT_EQ(turn.determinant(), 1.f);
}

TEST(ModelFrame, YUpRecenteredRestsOnY0) {
  PointCloud c = testing::Tetrahedron();
  ToModelFrame(c, {.recenter = true, .up = UpAxis::kY});
  float lowest = 1e9f;
  for (const auto& p : c.positions_mm) lowest = std::min(lowest, p.y());
  EXPECT_FLOAT_EQ(lowest, 0.f);
}

}  // namespace
}  // namespace colorscan::core
