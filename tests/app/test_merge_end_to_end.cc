// Merging on the simulated rig, end to end: scan a small project (frames turned and flipped
// between them, every third laser step), hide its ground truth, merge, then measure poses,
// model and coverage against the truth (docs/merging.md gives the full-size command).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "app/evaluation/ground_truth.h"
#include "app/merge/merge_accuracy.h"
#include "app/merge/merge_job.h"
#include "app/project/project.h"
#include "app/scan/scan_session.h"
#include "core/common/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/ply.h"
#include "hardware/rig.h"
#include "hardware/sim/sim_world.h"
#include "tests/app/small_merge_project.h"

namespace colorscan::app {
namespace {

namespace fs = std::filesystem;

constexpr int kFrames = testing_support::kSmallMergeProjectFrames;  // 0-4 upright, 5-6 flipped

class MergeEndToEnd : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = testing_support::ScanSmallMergeProject("colorscan_merge_e2e");
    project_ = root_ + "/project";
    MergeOptions options;
    options.project_dir = project_;
    core::SilentProgress progress;
    result_ = new MergeResult(RunMerge(options, progress));
    truth_ = new GroundTruth(ReadGroundTruth(root_ + "/ground_truth"));
    frames_ = testing_support::ReadProjectFrames(project_, kFrames);
  }
  static void TearDownTestSuite() {
    delete result_;
    delete truth_;
    frames_.clear();
    fs::remove_all(root_);
  }

  static std::string root_, project_;
  static MergeResult* result_;
  static GroundTruth* truth_;
  static std::vector<core::PointCloud> frames_;
};

std::string MergeEndToEnd::root_, MergeEndToEnd::project_;
MergeResult* MergeEndToEnd::result_ = nullptr;
GroundTruth* MergeEndToEnd::truth_ = nullptr;
std::vector<core::PointCloud> MergeEndToEnd::frames_;

TEST_F(MergeEndToEnd, EveryFrameRegistersFlippedOnesIncluded) {
  ASSERT_EQ(result_->registration.registered.size(), std::size_t(kFrames));
  for (int f = 0; f < kFrames; ++f) EXPECT_TRUE(result_->registration.registered[f]) << "frame " << f;
  EXPECT_TRUE(result_->registration.message.empty()) << result_->registration.message;
}

TEST_F(MergeEndToEnd, PosesAreWithinTheFloorOfTheTruth) {
  const PoseErrors e = MeasurePoseErrors(result_->registration.model_from_frame, result_->registration.registered, *truth_);
  for (int f = 0; f < kFrames; ++f) {
    EXPECT_LT(e.rotation_deg[f], 0.05) << "frame " << f;
    EXPECT_LT(e.translation_mm[f], 0.05) << "frame " << f;
  }
}

TEST_F(MergeEndToEnd, TheSupportIsFoundAndRemoved) {
  ASSERT_TRUE(result_->registration.support.plane.has_value());
  // The plinth's top is the plane z = 0 of the world frame.
  const Eigen::Vector4d plane = *result_->registration.support.plane;
  EXPECT_GT(plane.z(), 0.999);
  EXPECT_LT(std::abs(plane.w()), 0.2);
  for (int f = 0; f < kFrames; ++f) {
    std::size_t below = 0;
    for (const auto& p : result_->registration.objects[f].positions_mm) below += p.z() < 0.2f;
    EXPECT_EQ(below, 0u) << "frame " << f;
  }
}

TEST_F(MergeEndToEnd, TheModelLiesOnTheTrueSurfaceAndCoversWhatTheFramesSaw) {
  const core::PointCloud model = core::ReadPly(result_->model_path);
  ASSERT_TRUE(model.has_colors() && model.has_normals());
  const core::SurfaceAccuracy a = core::MeasureSurfaceAccuracy(model, ObjectInModel(*truth_));
  EXPECT_LT(a.surface_rms_mm, 0.05);
  EXPECT_LT(a.color_rmse, 12.0);
  std::vector<core::PointCloud> objects;
  EXPECT_GE(MeasureCoverage(model, frames_, *truth_), 0.98);
}

TEST_F(MergeEndToEnd, WritesRegistrationJsonAsTheContractSays) {
  const nlohmann::json j = nlohmann::json::parse(core::ReadWholeFile(project_ + "/registration.json"));
  ASSERT_EQ(j["frames"].size(), std::size_t(kFrames));
  for (int f = 0; f < kFrames; ++f) {
    const auto& fr = j["frames"][f];
    EXPECT_EQ(fr["file"], FrameFileName(f));
    EXPECT_TRUE(fr["registered"].get<bool>());
    ASSERT_EQ(fr["model_from_frame"].size(), 4u);
    const Eigen::Matrix4d m = result_->registration.model_from_frame[f].matrix();
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) EXPECT_DOUBLE_EQ(fr["model_from_frame"][r][c].get<double>(), m(r, c));
    EXPECT_GE(fr["rms_mm"].get<double>(), 0.0);
  }
  // Frame 0 defines the model frame.
  EXPECT_LT((result_->registration.model_from_frame[0].matrix() - Eigen::Matrix4d::Identity()).norm(), 1e-12);
}

TEST(MergeInput, AMissingFrameFileIsAnInputErrorAndNothingIsWritten) {
  const std::string dir = (fs::temp_directory_path() / ("colorscan_merge_bad_" + std::to_string(::getpid()))).string();
  fs::remove_all(dir);
  PrepareOutputDirectory(dir, false);
  ProjectManifest manifest;
  manifest.rig = "sim";
  manifest.frames.push_back({0, "frames/frame_000.ply"});
  WriteManifest(dir, manifest);
  MergeOptions options;
  options.project_dir = dir;
  core::SilentProgress progress;
  EXPECT_THROW(RunMerge(options, progress), core::InputError);
  EXPECT_FALSE(fs::exists(dir + "/registration.json"));
  EXPECT_FALSE(fs::exists(dir + "/model.ply"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace colorscan::app
