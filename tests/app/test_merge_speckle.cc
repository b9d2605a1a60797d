// Issue 5's model figure on `sim`, speckle on: the merged model within 1.2x the speckle limit
// of the true surface (ground_truth/speckle.json), and better than any of its frames. A small
// project: 4 frames about 47 degrees apart, every laser step (the fusion's fit must span
// several steps, docs/merging.md "Speckle"); its ground truth hidden while the merge runs.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "app/evaluation/ground_truth.h"
#include "app/merge/merge_accuracy.h"
#include "app/merge/merge_job.h"
#include "app/project/project.h"
#include "app/scan/scan_session.h"
#include "core/io/atomic_file.h"
#include "core/io/ply.h"
#include "core/registration/cloud_geometry.h"
#include "hardware/rig.h"
#include "hardware/sim/sim_world.h"

namespace colorscan::app {
namespace {

namespace fs = std::filesystem;

constexpr int kFrames = 4;

class MergeSpeckle : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = (fs::temp_directory_path() / ("colorscan_merge_speckle_" + std::to_string(::getpid()))).string();
    fs::remove_all(root_);
    const std::string project = root_ + "/project";
    PrepareOutputDirectory(project, false);
    hw::Rig rig = hw::OpenRig("sim", {"", 1});
    ScanOptions scan;
    scan.frames = kFrames;
    scan.project_dir = project;
    core::SilentProgress progress;
    ScanProject(rig, rig.simulation->true_calibration(), "sim", "simulator truth", scan, progress);
    fs::rename(project + "/ground_truth", root_ + "/ground_truth");  // no processing reads it
    MergeOptions options;
    options.project_dir = project;
    result_ = new MergeResult(RunMerge(options, progress));
    truth_ = new GroundTruth(ReadGroundTruth(root_ + "/ground_truth"));
    for (int f = 0; f < kFrames; ++f) frames_.push_back(core::ReadPly(project + "/" + FrameFileName(f)));
    const nlohmann::json speckle = nlohmann::json::parse(core::ReadWholeFile(root_ + "/ground_truth/speckle.json"));
    speckle_on_ = speckle.at("speckle").get<bool>();
    speckle_limit_mm_ = speckle.at("speckle_limit_mm").get<double>();
  }
  static void TearDownTestSuite() {
    delete result_;
    delete truth_;
    frames_.clear();
    fs::remove_all(root_);
  }

  static std::string root_;
  static MergeResult* result_;
  static GroundTruth* truth_;
  static std::vector<core::PointCloud> frames_;
  static bool speckle_on_;
  static double speckle_limit_mm_;
};

std::string MergeSpeckle::root_;
MergeResult* MergeSpeckle::result_ = nullptr;
GroundTruth* MergeSpeckle::truth_ = nullptr;
std::vector<core::PointCloud> MergeSpeckle::frames_;
bool MergeSpeckle::speckle_on_ = false;
double MergeSpeckle::speckle_limit_mm_ = 0;

TEST_F(MergeSpeckle, TheModelIsWithinOnePointTwoTimesTheSpeckleLimit) {
  ASSERT_TRUE(speckle_on_);
  ASSERT_GT(speckle_limit_mm_, 0.03);  // the default rig's 0.0505 mm
  for (int f = 0; f < kFrames; ++f) ASSERT_TRUE(result_->registration.registered[f]) << "frame " << f;
  const core::PointCloud model = core::ReadPly(result_->model_path);
  const core::SurfaceAccuracy a = core::MeasureSurfaceAccuracy(model, ObjectInModel(*truth_));
  EXPECT_LT(a.surface_rms_mm, 1.2 * speckle_limit_mm_);
  EXPECT_LT(a.color_rmse, 8.0);
  EXPECT_GE(MeasureCoverage(model, frames_, *truth_), 0.98);
}

TEST_F(MergeSpeckle, TheModelIsBetterThanEveryFrameAlone) {
  const core::PointCloud model = core::ReadPly(result_->model_path);
  const double model_rms = core::MeasureSurfaceAccuracy(model, ObjectInModel(*truth_)).surface_rms_mm;
  for (int f = 0; f < kFrames; ++f) {
    // The frame's object points at their true pose, against the object (the model has no support).
    const core::PointCloud object = core::Transformed(result_->registration.objects[f], truth_->model_from_frame[f]);
    const double frame_rms = core::MeasureSurfaceAccuracy(object, ObjectInModel(*truth_)).surface_rms_mm;
    EXPECT_LT(model_rms, 0.9 * frame_rms) << "frame " << f;
  }
}

}  // namespace
}  // namespace colorscan::app
