// Solving a frame's pose from picked point pairs (app/merge/manual_alignment.h) on pairs made
// with a known motion: the motion is found and each pair's residual reported; fewer than three
// pairs, picks on a line and a wrong pick are refused with a message naming what is wrong.

#include <gtest/gtest.h>

#include "app/merge/manual_alignment.h"
#include "core/common/errors.h"

namespace colorscan::app {
namespace {

Eigen::Isometry3d KnownMotion() {
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  motion.linear() = Eigen::AngleAxisd(0.8, Eigen::Vector3d(0.2, 1.0, -0.3).normalized()).toRotationMatrix();
  motion.translation() = Eigen::Vector3d(12.0, -3.5, 40.0);
  return motion;
}

std::vector<PickedPair> PairsOf(const std::vector<Eigen::Vector3d>& frame_points, const Eigen::Isometry3d& model_from_frame) {
  std::vector<PickedPair> pairs;
  for (const auto& p : frame_points) pairs.push_back({p, model_from_frame * p});
  return pairs;
}

std::string MessageOf(const std::vector<PickedPair>& pairs) {
  try {
    SolvePickedPairs(pairs);
  } catch (const core::InputError& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(ManualAlignment, SolvesTheKnownMotionFromThreePairsWithZeroResiduals) {
  const std::vector<Eigen::Vector3d> frame = {{0, 0, 0}, {30, 0, 5}, {5, 25, -4}};
  const PickedPose pose = SolvePickedPairs(PairsOf(frame, KnownMotion()));
  EXPECT_TRUE(pose.model_from_frame.isApprox(KnownMotion(), 1e-9));
  ASSERT_EQ(pose.residual_mm.size(), 3u);
  for (const double r : pose.residual_mm) EXPECT_LT(r, 1e-9);
}

TEST(ManualAlignment, ReportsEachPairsResidualForPicksOffTheirPoint) {
  const std::vector<Eigen::Vector3d> frame = {{0, 0, 0}, {30, 0, 5}, {5, 25, -4}, {-20, 10, 8}};
  std::vector<PickedPair> pairs = PairsOf(frame, KnownMotion());
  pairs[3].model_mm += Eigen::Vector3d(0.8, 0, 0);  // one click 0.8 mm off
  const PickedPose pose = SolvePickedPairs(pairs);
  ASSERT_EQ(pose.residual_mm.size(), 4u);
  // The miss is shared out by the least-squares fit, but the off pair keeps the largest part.
  EXPECT_GT(pose.residual_mm[3], 0.3);
  for (int i = 0; i < 3; ++i) EXPECT_LT(pose.residual_mm[i], pose.residual_mm[3]);
  EXPECT_LT(pose.rms_mm, 0.8);
  EXPECT_GT(pose.rms_mm, 0.1);
}

TEST(ManualAlignment, RefusesFewerThanThreePairs) {
  const std::string message = MessageOf(PairsOf({{0, 0, 0}, {30, 0, 5}}, KnownMotion()));
  EXPECT_NE(message.find("2 pair(s) picked; pick at least 3"), std::string::npos) << message;
}

TEST(ManualAlignment, RefusesPicksOnALine) {
  const std::string message = MessageOf(PairsOf({{0, 0, 0}, {10, 0, 0}, {20, 0.1, 0}, {30, 0, 0}}, KnownMotion()));
  EXPECT_NE(message.find("the picks lie on a line"), std::string::npos) << message;
}

TEST(ManualAlignment, NamesThePairThatDoesNotFit) {
  const std::vector<Eigen::Vector3d> frame = {{0, 0, 0}, {30, 0, 5}, {5, 25, -4}, {-20, 10, 8}, {10, -15, 3}};
  std::vector<PickedPair> pairs = PairsOf(frame, KnownMotion());
  pairs[2].model_mm += Eigen::Vector3d(0, 0, 25);  // the third pick is on another part
  const std::string message = MessageOf(pairs);
  EXPECT_NE(message.find("pair 3 misses the others' fit by 25.00 mm"), std::string::npos) << message;
}

TEST(ManualAlignment, RefusesThreePairsThatDoNotFitWithoutNamingOne) {
  const std::vector<Eigen::Vector3d> frame = {{0, 0, 0}, {30, 0, 5}, {5, 25, -4}};
  std::vector<PickedPair> pairs = PairsOf(frame, KnownMotion());
  pairs[1].model_mm += Eigen::Vector3d(20, 0, 0);  // the distances between the picks disagree
  const std::string message = MessageOf(pairs);
  EXPECT_NE(message.find("do not fit one rigid motion"), std::string::npos) << message;
  EXPECT_NE(message.find("pick the pairs again"), std::string::npos) << message;
}

TEST(ManualAlignment, RefusesAFrameThatIsAlreadyPlaced) {
  MergeResult result;
  result.frame_files = {"frames/frame_000.ply"};
  result.registration.objects.resize(1);
  result.registration.registered = {true};
  const std::vector<PickedPair> pairs = PairsOf({{0, 0, 0}, {30, 0, 5}, {5, 25, -4}}, KnownMotion());
  EXPECT_THROW(PlaceFrameByHand(result, 0, pairs), core::InputError);
  EXPECT_THROW(PlaceFrameByHand(result, 3, pairs), core::InputError);
}

}  // namespace
}  // namespace colorscan::app
