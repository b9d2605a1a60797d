// Merging the two objects issue 5 names as hard on the simulated rig: the nearly symmetric
// pebble (an upright and a flipped frame fit each other geometrically, the wrong way round as
// well as the right one) and the vase with large dark areas (little laser light comes back).
// A small scan of each (8 frames, 5-7 flipped over, every third laser step, true calibration),
// its ground truth hidden while it merges, then every frame's pose against the truth.
// docs/merging.md gives the 16-frame commands and figures.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <map>

#include "app/evaluation/ground_truth.h"
#include "app/merge/merge_accuracy.h"
#include "app/merge/merge_job.h"
#include "app/project/project.h"
#include "app/scan/scan_session.h"
#include "hardware/rig.h"
#include "hardware/sim/sim_world.h"

namespace colorscan::app {
namespace {

namespace fs = std::filesystem;

constexpr int kFrames = 8;  // frames 5-7 flipped over (hardware/sim/sim_world.cc)

struct Merged {
  MergeResult result;
  GroundTruth truth;
};

// One scan and merge per object, shared by that object's tests.
const Merged& MergeOf(const std::string& object) {
  static std::map<std::string, Merged> done;
  if (const auto it = done.find(object); it != done.end()) return it->second;
  const std::string root =
      (fs::temp_directory_path() / ("colorscan_merge_hard_" + object + "_" + std::to_string(::getpid()))).string();
  fs::remove_all(root);
  const std::string project = root + "/project";
  PrepareOutputDirectory(project, false);
  const std::string rig_spec = "sim:ideal:" + object;
  hw::Rig rig = hw::OpenRig(rig_spec, {"", 2});
  ScanOptions scan;
  scan.frames = kFrames;
  scan.project_dir = project;
  scan.frame.step_stride = 3;
  core::SilentProgress progress;
  ScanProject(rig, rig.simulation->true_calibration(), rig_spec, "simulator truth", scan, progress);
  fs::rename(project + "/ground_truth", root + "/ground_truth");  // no processing may read it
  MergeOptions options;
  options.project_dir = project;
  options.allow_unregistered = true;  // the tests below name the frames that did not register
  Merged merged{RunMerge(options, progress), ReadGroundTruth(root + "/ground_truth")};
  fs::remove_all(root);
  return done.emplace(object, std::move(merged)).first->second;
}

class HardObject : public ::testing::TestWithParam<std::string> {};

TEST_P(HardObject, EveryFrameRegistersFlippedOnesIncluded) {
  const Merged& m = MergeOf(GetParam());
  ASSERT_EQ(m.result.registration.registered.size(), std::size_t(kFrames));
  for (int f = 0; f < kFrames; ++f) EXPECT_TRUE(m.result.registration.registered[f]) << "frame " << f;
  EXPECT_TRUE(m.result.registration.message.empty()) << m.result.registration.message;
}

TEST_P(HardObject, PosesAreWithinTheFloorOfTheTruth) {
  const Merged& m = MergeOf(GetParam());
  const PoseErrors e = MeasurePoseErrors(m.result.registration.model_from_frame, m.result.registration.registered, m.truth);
  for (int f = 0; f < kFrames; ++f) {
    if (!m.result.registration.registered[f]) continue;  // named by the test above
    EXPECT_LT(e.rotation_deg[f], 0.05) << "frame " << f;
    EXPECT_LT(e.translation_mm[f], 0.05) << "frame " << f;
  }
}

INSTANTIATE_TEST_SUITE_P(Merge, HardObject, ::testing::Values("pebble", "dark-vase"),
                         [](const auto& info) { return info.param == "dark-vase" ? std::string("dark_vase") : info.param; });

}  // namespace
}  // namespace colorscan::app
