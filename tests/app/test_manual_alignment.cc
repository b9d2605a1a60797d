// Solving a frame's pose from picked point pairs (app/merge/manual_alignment.h) on pairs made
// with a known motion: the motion is found and each pair's residual reported; fewer than three
// pairs, picks on a line and a wrong pick are refused with a message naming what is wrong.

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "app/merge/manual_alignment.h"
#include "core/common/errors.h"
#include "core/io/ply.h"
#include "core/registration/pose_graph.h"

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

// A bumpy surface patch (mm) sampled every 0.5 mm over [x0, x0 + 50) x [0, 50).
core::PointCloud Patch(float x0) {
  core::PointCloud patch;
  for (float x = x0; x < x0 + 50; x += 0.5f)
    for (float y = 0; y < 50; y += 0.5f)
      patch.positions_mm.emplace_back(x, y, 6.0f * std::sin(x / 9.0f) * std::cos(y / 11.0f) + 0.02f * x * y);
  return patch;
}

// Two frames of one surface, overlapping by half: frame 0 placed, frame 1 (seen from a pose
// `true_pose` away) not.
struct TwoFrames {
  Eigen::Isometry3d true_pose = KnownMotion();
  MergeResult result;
  std::string dir;

  TwoFrames() {
    dir = (std::filesystem::temp_directory_path() / ("colorscan_manual_" + std::to_string(::getpid()) + "_" +
                                                     ::testing::UnitTest::GetInstance()->current_test_info()->name())).string();
    std::filesystem::create_directories(dir);
    result.frame_files = {"frames/frame_000.ply", "frames/frame_001.ply"};
    result.registration_path = dir + "/registration.json";
    result.model_path = dir + "/model.ply";
    core::PointCloud second = Patch(25);
    for (auto& p : second.positions_mm) p = true_pose.inverse().cast<float>() * p;  // in its own coordinates
    auto& r = result.registration;
    r.objects = {Patch(0), second};
    r.registered = {true, false};
    r.model_from_frame = {Eigen::Isometry3d::Identity(), Eigen::Isometry3d::Identity()};
    r.rms_mm = {0.0, 0.0};
    r.object_points = {r.objects[0].size(), r.objects[1].size()};
    r.message = "not registered (no reliable overlap with the others): frames/frame_001.ply";
  }
  ~TwoFrames() { std::filesystem::remove_all(dir); }

  // Pairs at frame 1 points inside the overlap, their model partners `miss_mm` off along x.
  std::vector<PickedPair> Picks(double miss_mm) const {
    std::vector<PickedPair> pairs;
    for (const Eigen::Vector3d model : {Eigen::Vector3d(28, 5, 0), Eigen::Vector3d(45, 10, 0), Eigen::Vector3d(35, 42, 0)}) {
      const Eigen::Vector3d on_surface(model.x(), model.y(), 6.0 * std::sin(model.x() / 9.0) * std::cos(model.y() / 11.0) +
                                                              0.02 * model.x() * model.y());
      pairs.push_back({true_pose.inverse() * on_surface, on_surface + Eigen::Vector3d(miss_mm, 0, 0)});
    }
    return pairs;
  }
};

TEST(ManualAlignment, RefinesRoughPicksToTheTruePoseAndJoinsTheModel) {
  TwoFrames frames;
  const ManualPlacement placement = PlaceFrameByHand(frames.result, 1, frames.Picks(0.6));  // clicks 0.6 mm off
  const Eigen::Isometry3d error = placement.model_from_frame * frames.true_pose.inverse();
  EXPECT_GT(core::RotationAngleDeg(placement.picked.model_from_frame * frames.true_pose.inverse()) +
                core::TranslationAtMm(placement.picked.model_from_frame * frames.true_pose.inverse(), {37, 25, 0}),
            0.3);  // the picks alone are off ...
  EXPECT_LT(core::RotationAngleDeg(error), 0.01);  // ... ICP brings the frame onto the surface
  EXPECT_LT(core::TranslationAtMm(error, {37, 25, 0}), 0.01);

  JoinModel(&frames.result, 1, placement);
  EXPECT_TRUE(frames.result.registration.registered[1]);
  EXPECT_TRUE(frames.result.registration.message.empty());
  std::ifstream in(frames.result.registration_path);
  const nlohmann::json json = nlohmann::json::parse(in);
  EXPECT_TRUE(json["frames"][1]["registered"].get<bool>());
  EXPECT_NEAR(json["frames"][1]["model_from_frame"][0][3].get<double>(), placement.model_from_frame.translation().x(), 1e-9);
  EXPECT_FALSE(json.contains("message"));
  // The model holds both frames: wider than frame 0 alone (x up to 75 mm).
  const core::PointCloud model = core::ReadPly(frames.result.model_path);
  ASSERT_FALSE(model.empty());
  float max_x = 0;
  for (const auto& p : model.positions_mm) max_x = std::max(max_x, p.x());
  EXPECT_GT(max_x, 74.0f);
}

TEST(ManualAlignment, RefusesPicksThatLeaveTheFrameOffTheModelAndChangesNothing) {
  TwoFrames frames;
  // Picks that agree with each other but put the frame 40 mm beside the surface.
  try {
    PlaceFrameByHand(frames.result, 1, frames.Picks(40.0));
    FAIL() << "no error";
  } catch (const core::RuntimeError& error) {
    EXPECT_NE(std::string(error.what()).find("overlaps the model by 0 %"), std::string::npos) << error.what();
  }
  EXPECT_FALSE(frames.result.registration.registered[1]);
  EXPECT_FALSE(std::filesystem::exists(frames.result.registration_path));
  EXPECT_FALSE(std::filesystem::exists(frames.result.model_path));
}

}  // namespace
}  // namespace colorscan::app
