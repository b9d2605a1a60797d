// End to end on the simulated rig: scan a frame of the built-in object with the simulator's
// true calibration, read the project back from disk, and compare with the ground truth files.
// The 0.05 mm floors are the scanner's own, on sim:ideal. On sim (speckle on) the floor
// is 1.2x the rig's speckle limit: a frame of sim (every 2nd step) measured 1.21x, missed
// (docs/accuracy.md); test_speckle.cc asserts the 1.2x on sim:ideal with speckle.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "app/evaluation/ground_truth.h"
#include "app/project/project.h"
#include "app/scan/scan_session.h"
#include "core/io/ply.h"
#include "hardware/rig.h"
#include "hardware/sim/sim_world.h"
#include "tests/sanitizer_build.h"

namespace colorscan::app {
namespace {

namespace fs = std::filesystem;

class ScanEndToEnd : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    project_ = (fs::temp_directory_path() / ("colorscan_e2e_" + std::to_string(::getpid()))).string();
    fs::remove_all(project_);
    PrepareOutputDirectory(project_, false);
    hw::Rig rig = hw::OpenRig(testing_support::SimRigSpec("sim:ideal"));
    ScanOptions options;
    options.frames = 1;
    options.project_dir = project_;
    core::SilentProgress progress;
    result_ = new ScanResult(ScanProject(rig, rig.simulation->true_calibration(), "sim:ideal", "simulator truth", options,
                                         progress));
    laser_on_after_scan_ = rig.laser->IsOn();
  }
  static void TearDownTestSuite() {
    delete result_;
    fs::remove_all(project_);
  }

  static std::string project_;
  static ScanResult* result_;
  static bool laser_on_after_scan_;
};

std::string ScanEndToEnd::project_;
ScanResult* ScanEndToEnd::result_ = nullptr;
bool ScanEndToEnd::laser_on_after_scan_ = true;

TEST_F(ScanEndToEnd, WritesTheProjectLayout) {
  for (const char* file : {"project.json", "calibration.json", "frames/frame_000.ply", "ground_truth/calibration.json",
                           "ground_truth/object.ply", "ground_truth/support.ply", "ground_truth/poses.json"})
    EXPECT_TRUE(fs::exists(project_ + "/" + file)) << file;
  const ProjectManifest manifest = ReadManifest(project_);
  ASSERT_EQ(manifest.frames.size(), 1u);
  EXPECT_EQ(manifest.frames[0].file, "frames/frame_000.ply");
  EXPECT_EQ(manifest.frames[0].step_count, 390);
}

TEST_F(ScanEndToEnd, LaserIsOffAfterTheScan) { EXPECT_FALSE(laser_on_after_scan_); }

// The floors: >= 60 000 colored points per frame, RMS distance to the true surface
// <= 0.05 mm, color RMSE <= 8. Why they are reachable: the line centre is found to ~0.1 px
// (shot noise on a ~1 px wide line), one pixel of line displacement moves the point ~0.3 mm
// along the ray on this rig (0.139 mm/px, 25 degree triangulation angle) and about half of
// that across the surface: 0.1 * 0.3 * 0.5 = 0.015 mm per point, with margin for dark and
// grazing surfaces. Color: shot noise of ~2 DN in 220 and demosaicing at smooth color edges
// give a few sRGB units.
TEST_F(ScanEndToEnd, PointsLieOnTheTrueSurfaceWithTheTrueColors) {
  const core::PointCloud frame = core::ReadPly(project_ + "/frames/frame_000.ply");
  ASSERT_TRUE(frame.has_colors());
  ASSERT_TRUE(frame.has_organized_index());
  EXPECT_GE(frame.size(), 60000u);
  const GroundTruth truth = ReadGroundTruth(project_ + "/ground_truth");
  const core::SurfaceAccuracy accuracy = MeasureFrame(frame, truth, 0);
  RecordProperty("surface_rms_mm", std::to_string(accuracy.surface_rms_mm));
  RecordProperty("color_rmse", std::to_string(accuracy.color_rmse));
  EXPECT_LE(accuracy.surface_rms_mm, 0.05);
  EXPECT_LE(accuracy.surface_p95_mm, 0.12);
  EXPECT_LE(accuracy.color_rmse, 8.0);
}

TEST_F(ScanEndToEnd, OrganizedIndexMatchesTheGrid) {
  const core::PointCloud frame = core::ReadPly(project_ + "/frames/frame_000.ply");
  for (std::size_t i = 0; i < frame.size(); i += 97) {
    EXPECT_GE(frame.step[i], 0);
    EXPECT_LT(frame.step[i], 390);
    EXPECT_GE(frame.row[i], 0);
    EXPECT_LT(frame.row[i], 1024);
  }
  // One point per (step, row) at most.
  std::vector<char> seen(390 * 1024, 0);
  for (std::size_t i = 0; i < frame.size(); ++i) {
    char& cell = seen[std::size_t(frame.step[i]) * 1024 + frame.row[i]];
    EXPECT_EQ(cell, 0);
    cell = 1;
  }
}

TEST_F(ScanEndToEnd, AnOtherObjectFromAFileIsScannedToo) {
  // A sphere from a PLY file through --object's path: points land on it.
  const std::string dir = (fs::temp_directory_path() / ("colorscan_e2e_object_" + std::to_string(::getpid()))).string();
  fs::remove_all(dir);
  fs::create_directories(dir);
  core::PointCloud sphere;
  const int rings = 120, segments = 240;
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const double t = std::clamp(M_PI * i / rings, 1e-4, M_PI - 1e-4), p = 2 * M_PI * j / segments;
      sphere.positions_mm.emplace_back(30 * std::sin(t) * std::cos(p), 30 * std::sin(t) * std::sin(p), 30 * std::cos(t));
      sphere.colors.push_back({180, 90, 60});
    }
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const int a = i * segments + j, b = i * segments + (j + 1) % segments;
      sphere.faces.push_back({a, a + segments, b});
      sphere.faces.push_back({b, a + segments, b + segments});
    }
  core::WritePly(dir + "/sphere.ply", sphere);
  hw::Rig rig = hw::OpenRig(testing_support::SimRigSpec("sim:ideal"), {dir + "/sphere.ply", 5});
  ScanOptions options;
  options.frames = 1;
  options.project_dir = dir + "/project";
  options.frame.step_stride = 3;
  fs::create_directories(options.project_dir);
  core::SilentProgress progress;
  ScanProject(rig, rig.simulation->true_calibration(), "sim:ideal", "simulator truth", options, progress);
  const GroundTruth truth = ReadGroundTruth(options.project_dir + "/ground_truth");
  const core::PointCloud frame = core::ReadPly(options.project_dir + "/frames/frame_000.ply");
  EXPECT_GT(frame.size(), 10000u);
  const core::SurfaceAccuracy accuracy = MeasureFrame(frame, truth, 0);
  EXPECT_LE(accuracy.surface_rms_mm, 0.05);
  EXPECT_LE(accuracy.color_rmse, 8.0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace colorscan::app
