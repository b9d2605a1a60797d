// core::EvenlySpaced (core/geometry/evenly_spaced.h), which bounds the points of the RANSAC
// shape searches and of the laser-plane fits: which points it keeps, on lists of known points.
#include <gtest/gtest.h>

#include "core/geometry/evenly_spaced.h"

namespace colorscan::core {
namespace {

std::vector<Eigen::Vector3d> Numbered(int count) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < count; ++i) points.emplace_back(i, 0, 0);
  return points;
}

TEST(EvenlySpaced, KeepsEveryPointWhenThereAreNoMoreThanAsked) {
  const auto points = Numbered(7);
  EXPECT_EQ(EvenlySpaced(points, 7), points);
  EXPECT_EQ(EvenlySpaced(points, 100), points);
  EXPECT_TRUE(EvenlySpaced({}, 5).empty());
}

TEST(EvenlySpaced, KeepsPointsAtEvenStridesFromTheFirstInTheirOrder) {
  // 10 of 25: stride 2.5, so indices 0, 2, 5, 7, 10, 12, 15, 17, 20, 22.
  const auto kept = EvenlySpaced(Numbered(25), 10);
  const std::vector<double> expected = {0, 2, 5, 7, 10, 12, 15, 17, 20, 22};
  ASSERT_EQ(kept.size(), expected.size());
  for (std::size_t k = 0; k < kept.size(); ++k) EXPECT_EQ(kept[k].x(), expected[k]) << k;
}

TEST(EvenlySpaced, KeepsNothingWhenAskedForNone) { EXPECT_TRUE(EvenlySpaced(Numbered(3), 0).empty()); }

}  // namespace
}  // namespace colorscan::core
