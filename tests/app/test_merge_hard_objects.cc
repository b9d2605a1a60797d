// Merging the hard objects of issue 5 on the simulated rig: the nearly symmetric pebble (a
// half turn fits as well as the right pose) and the dark vase (about 45 % near-black). Small
// scans (8 frames, every third laser step, frames 5-7 flipped over), ground truth hidden while
// the merge runs, poses measured against it; and the pebble's half-turned poses, refined by
// ICP, must fail the color test that right pairs pass (docs/merging.md gives the 16-frame runs).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "app/evaluation/ground_truth.h"
#include "app/merge/merge_accuracy.h"
#include "app/merge/merge_job.h"
#include "app/project/project.h"
#include "app/scan/scan_session.h"
#include "core/registration/cloud_geometry.h"
#include "core/registration/color_agreement.h"
#include "core/registration/frame_registration.h"
#include "core/registration/icp.h"
#include "hardware/rig.h"
#include "hardware/sim/sim_world.h"

namespace colorscan::app {
namespace {

namespace fs = std::filesystem;

constexpr int kFrames = 8;

struct HardScan {
  std::string root;
  MergeResult merge;
  GroundTruth truth;
};

// Scans `rig_name` (seed 2), hides the ground truth, merges with the default options.
HardScan ScanAndMerge(const std::string& rig_name, const std::string& tag) {
  HardScan s;
  s.root = (fs::temp_directory_path() / ("colorscan_merge_hard_" + tag + "_" + std::to_string(::getpid()))).string();
  fs::remove_all(s.root);
  const std::string project = s.root + "/project";
  PrepareOutputDirectory(project, false);
  hw::Rig rig = hw::OpenRig(rig_name, {"", 2});
  ScanOptions scan;
  scan.frames = kFrames;
  scan.project_dir = project;
  scan.frame.step_stride = 3;
  core::SilentProgress progress;
  ScanProject(rig, rig.simulation->true_calibration(), rig_name, "simulator truth", scan, progress);
  fs::rename(project + "/ground_truth", s.root + "/ground_truth");
  MergeOptions options;
  options.project_dir = project;
  options.allow_unregistered = true;  // so that a frame left out is counted, not an exception
  s.merge = RunMerge(options, progress);
  s.truth = ReadGroundTruth(s.root + "/ground_truth");
  return s;
}

void ExpectEveryFrameWithinTheFloors(const HardScan& s) {
  ASSERT_EQ(s.merge.registration.registered.size(), std::size_t(kFrames));
  for (int f = 0; f < kFrames; ++f) EXPECT_TRUE(s.merge.registration.registered[f]) << "frame " << f;
  const PoseErrors e = MeasurePoseErrors(s.merge.registration.model_from_frame, s.merge.registration.registered, s.truth);
  for (int f = 0; f < kFrames; ++f) {
    EXPECT_LT(e.rotation_deg[f], 0.05) << "frame " << f;
    EXPECT_LT(e.translation_mm[f], 0.05) << "frame " << f;
  }
}

class MergeHardObjects : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    pebble_ = new HardScan(ScanAndMerge("sim:ideal:pebble", "pebble"));
    vase_ = new HardScan(ScanAndMerge("sim:ideal:dark-vase", "vase"));
  }
  static void TearDownTestSuite() {
    for (HardScan* s : {pebble_, vase_}) fs::remove_all(s->root), delete s;
  }
  static HardScan *pebble_, *vase_;
};

HardScan* MergeHardObjects::pebble_ = nullptr;
HardScan* MergeHardObjects::vase_ = nullptr;

TEST_F(MergeHardObjects, EveryPebbleFrameRegistersRightWayUpWithinTheFloors) { ExpectEveryFrameWithinTheFloors(*pebble_); }

TEST_F(MergeHardObjects, EveryDarkVaseFrameRegistersWithinTheFloors) { ExpectEveryFrameWithinTheFloors(*vase_); }

// A pebble frame prepared as the merge's finest ICP level prepares it.
core::IcpTarget FinestLevel(const core::PointCloud& object) {
  const core::FrameRegistrationOptions o;
  core::PointCloud cloud = core::VoxelDownsample(object, o.icp.levels.back().voxel_mm);
  core::EstimateNormals(&cloud, {});
  return core::IcpTarget(std::move(cloud));
}

// For every pair of pebble frames and every half turn about the pebble's own axes: ICP from the
// true pose so turned (a flipped match of a symmetric body). Every such pose that fits the
// geometry well enough to be an edge must fail the color agreement, and every true pose that
// overlaps must pass it.
TEST_F(MergeHardObjects, HalfTurnedPebblePairsAreRejectedAndTruePairsAccepted) {
  const core::FrameRegistrationOptions o;
  const auto& objects = pebble_->merge.registration.objects;
  std::vector<core::IcpTarget> levels;
  for (const auto& object : objects) levels.push_back(FinestLevel(object));
  const float reach_mm = o.icp.levels.back().max_distance_mm;
  int flipped_that_fit = 0, true_pairs = 0;
  for (int i = 0; i < kFrames; ++i)
    for (int j = i + 1; j < kFrames; ++j) {
      const auto& w = pebble_->truth.world_from_object;
      const Eigen::Isometry3d truth = w[i] * w[j].inverse();
      const std::vector<const core::IcpTarget*> source{&levels[j]}, target{&levels[i]};
      core::IcpOptions icp = o.icp;
      icp.levels = {o.icp.levels.back()};
      icp.levels[0].max_iterations = 15;
      const core::IcpResult right = core::RefineIcpPrepared(source, target, truth, icp);
      if (right.fitness >= o.min_overlap) {
        ++true_pairs;
        EXPECT_GE(core::NeighbourhoodColorAgreement(levels[j], levels[i], right.target_from_source, reach_mm,
                                                    o.color_agreement_neighbours),
                  o.min_edge_color_agreement)
            << "true pair " << i << "-" << j;
      }
      for (int axis = 0; axis < 3; ++axis) {
        const Eigen::Isometry3d half_turn(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::Unit(axis)));
        const core::IcpResult r = core::RefineIcpPrepared(source, target, w[i] * half_turn * w[j].inverse(), icp);
        if (r.fitness < o.min_overlap || r.rms_mm > o.max_edge_rms_mm) continue;
        ++flipped_that_fit;
        EXPECT_LT(core::NeighbourhoodColorAgreement(levels[j], levels[i], r.target_from_source, reach_mm,
                                                    o.color_agreement_neighbours),
                  o.min_edge_color_agreement)
            << "half turn about axis " << axis << " of pair " << i << "-" << j;
      }
    }
  // The test means something only when flips that fit the geometry occur.
  EXPECT_GE(flipped_that_fit, 3);
  EXPECT_GE(true_pairs, 5);
}

}  // namespace
}  // namespace colorscan::app
