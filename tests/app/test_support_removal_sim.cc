// Support removal against the simulator's ground truth (issue 5, step 1): the dark vase, a round
// object on the plinth (frames 0-4 upright and turned about their own axis, 5 flipped over).
// Every frame point is labelled by the truth (closer to the posed object than to the support:
// object). The removal must leave none of the support, and with its static parts kept the whole
// object. (The foot
// of a wall standing on the support, and a body of revolution on a turntable: synthetic cases
// in tests/core/test_support_removal.cc; the turntable's sim scan: test_turntable.)
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <iostream>

#include "app/evaluation/ground_truth.h"
#include "app/project/project.h"
#include "app/scan/scan_session.h"
#include "core/io/ply.h"
#include "core/registration/support_removal.h"
#include "hardware/rig.h"
#include "hardware/sim/sim_world.h"
#include "tests/app/support_truth.h"

namespace colorscan::app {
namespace {

namespace fs = std::filesystem;

constexpr int kFrames = 6;  // frames 0-4 upright, 5 flipped over

using testing_support::SupportTally;

class SupportRemovalSim : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = (fs::temp_directory_path() / ("colorscan_support_sim_" + std::to_string(::getpid()))).string();
    fs::remove_all(root_);
    const std::string project = root_ + "/project";
    PrepareOutputDirectory(project, false);
    hw::Rig rig = hw::OpenRig("sim:ideal:dark-vase", {"", 2});
    ScanOptions scan;
    scan.frames = kFrames;
    scan.project_dir = project;
    scan.frame.step_stride = 3;
    core::SilentProgress progress;
    ScanProject(rig, rig.simulation->true_calibration(), "sim:ideal:dark-vase", "simulator truth", scan, progress);
    truth_ = new GroundTruth(ReadGroundTruth(project + "/ground_truth"));
    for (int f = 0; f < kFrames; ++f) frames_.push_back(core::ReadPly(project + "/" + FrameFileName(f)));
    labels_ = testing_support::ObjectLabels(frames_, *truth_);
  }
  static void TearDownTestSuite() {
    delete truth_;
    frames_.clear();
    fs::remove_all(root_);
  }

  // Removes the support with `options` and counts what the truth says was kept.
  static SupportTally Tally(const core::SupportRemovalOptions& options) {
    std::vector<core::PointCloud> kept = frames_;
    core::RemoveSupport(&kept, options);
    const SupportTally t = testing_support::TallyKept(frames_, labels_, kept);
    std::cout << "object kept " << t.object_kept << " of " << t.object << ", support kept " << t.support_kept << " of " << t.support << "\n";
    return t;
  }

  static std::string root_;
  static GroundTruth* truth_;
  static std::vector<core::PointCloud> frames_;
  static std::vector<std::vector<bool>> labels_;
};

std::string SupportRemovalSim::root_;
GroundTruth* SupportRemovalSim::truth_ = nullptr;
std::vector<core::PointCloud> SupportRemovalSim::frames_;
std::vector<std::vector<bool>> SupportRemovalSim::labels_;

TEST_F(SupportRemovalSim, TheDefaultLeavesNoSupportButCutsTheStaticLookingRim) {
  // The vase is nearly a body of revolution about its upright axis and is turned about it
  // between the upright frames: its rim lands where it was and looks static, and by default
  // goes with the support (kept, such parts pull frames together: docs/merging.md).
  const SupportTally t = Tally({});
  ASSERT_GT(t.support, 10000u);
  EXPECT_LE(double(t.support_kept), 0.001 * double(t.support));
  EXPECT_GE(double(t.object_kept), 0.9 * double(t.object));
  EXPECT_LT(double(t.object_kept), 0.95 * double(t.object));
}

TEST_F(SupportRemovalSim, WithItsStaticPartsTheWholeObjectIsKeptAndNoneOfTheSupport) {
  core::SupportRemovalOptions options;
  options.keep_static_parts_of_object = true;
  const SupportTally t = Tally(options);
  EXPECT_GE(double(t.object_kept), 0.998 * double(t.object));
  EXPECT_LE(double(t.support_kept), 0.001 * double(t.support));
}

}  // namespace
}  // namespace colorscan::app
