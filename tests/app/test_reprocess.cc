// Raw pictures kept with a frame let it be re-triangulated after a recalibration: a frame
// scanned with a wrong laser calibration, reprocessed with the true one, lies on the true
// surface, and matches a frame scanned with the true calibration from the same pictures.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <map>

#include "app/evaluation/ground_truth.h"
#include "app/project/reprocess.h"
#include "app/scan/scan_session.h"
#include "core/common/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/ply.h"
#include "hardware/rig.h"
#include "hardware/sim/sim_world.h"

namespace colorscan::app {
namespace {

namespace fs = std::filesystem;

// Scans one frame (every 8th step) into `dir` on a fresh sim:ideal rig (the 0.05 mm floor is the
// scanner's own, without speckle): the same seed gives
// the same pictures, whatever the calibration.
void ScanOneFrame(const std::string& dir, const core::Calibration* calibration, bool keep_raw) {
  fs::remove_all(dir);
  PrepareOutputDirectory(dir, false);
  hw::Rig rig = hw::OpenRig("sim:ideal");
  ScanOptions options;
  options.frames = 1;
  options.project_dir = dir;
  options.frame.step_stride = 8;
  options.plan.keep_raw = keep_raw;
  core::SilentProgress progress;
  ScanProject(rig, calibration ? *calibration : rig.simulation->true_calibration(), "sim:ideal", "test", options, progress);
}

// Every laser plane moved 1 mm along its normal: a calibration that is plainly wrong.
core::Calibration Shifted(core::Calibration c) {
  for (auto& plane : c.laser.planes) plane[3] += 1.0;
  if (c.laser.rotating) c.laser.rotating->plane_at_zero[3] += 1.0;
  return c;
}

class Reprocess : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    base_ = (fs::temp_directory_path() / ("colorscan_reprocess_" + std::to_string(::getpid()))).string();
    const core::Calibration truth = hw::OpenRig("sim:ideal").simulation->true_calibration();
    const core::Calibration wrong = Shifted(truth);
    ScanOneFrame(base_ + "/wrong", &wrong, true);
    ScanOneFrame(base_ + "/direct", &truth, false);
    wrong_frame_ = new core::PointCloud(core::ReadPly(base_ + "/wrong/frames/frame_000.ply"));
    core::SilentProgress progress;
    result_ = new ReprocessResult(ReprocessProject(base_ + "/wrong", truth, "truth.json", {}, progress));
  }
  static void TearDownTestSuite() {
    delete wrong_frame_;
    delete result_;
    fs::remove_all(base_);
  }
  static std::string base_;
  static core::PointCloud* wrong_frame_;
  static ReprocessResult* result_;
};
std::string Reprocess::base_;
core::PointCloud* Reprocess::wrong_frame_ = nullptr;
ReprocessResult* Reprocess::result_ = nullptr;

TEST_F(Reprocess, TheReprocessedFrameLiesOnTheTrueSurface) {
  const GroundTruth truth = ReadGroundTruth(base_ + "/wrong/ground_truth");
  const double wrong_rms = MeasureFrame(*wrong_frame_, truth, 0).surface_rms_mm;
  const core::PointCloud fixed = core::ReadPly(base_ + "/wrong/frames/frame_000.ply");
  const double fixed_rms = MeasureFrame(fixed, truth, 0).surface_rms_mm;
  RecordProperty("wrong_rms_mm", std::to_string(wrong_rms));
  RecordProperty("reprocessed_rms_mm", std::to_string(fixed_rms));
  EXPECT_GT(wrong_rms, 0.3);    // the 1 mm plane shift shows
  EXPECT_LE(fixed_rms, 0.05);   // the floor of a frame scanned with the true calibration
}

TEST_F(Reprocess, TheReprocessedFrameMatchesADirectScanOfTheSamePictures) {
  const core::PointCloud fixed = core::ReadPly(base_ + "/wrong/frames/frame_000.ply");
  const core::PointCloud direct = core::ReadPly(base_ + "/direct/frames/frame_000.ply");
  std::map<std::pair<int, int>, Eigen::Vector3f> direct_at;
  for (std::size_t i = 0; i < direct.size(); ++i) direct_at[{direct.step[i], direct.row[i]}] = direct.positions_mm[i];
  std::size_t same = 0;
  for (std::size_t i = 0; i < fixed.size(); ++i) {
    const auto it = direct_at.find({fixed.step[i], fixed.row[i]});
    if (it != direct_at.end() && (it->second - fixed.positions_mm[i]).norm() < 1e-4f) ++same;
  }
  RecordProperty("direct_points", std::to_string(direct.size()));
  RecordProperty("identical_points", std::to_string(same));
  // The kept region holds everything the line extractor reads, so (nearly) every point comes
  // back bit for bit; rows whose reflection lay outside the region may differ.
  EXPECT_GE(double(same), 0.99 * double(direct.size()));
  EXPECT_LE(double(fixed.size()), 1.01 * double(direct.size()));
}

TEST_F(Reprocess, TheProjectRecordsTheNewCalibration) {
  const ProjectManifest m = ReadManifest(base_ + "/wrong");
  EXPECT_EQ(m.calibration_source, "truth.json");
  EXPECT_EQ(m.frames[0].points, result_->points_after);
  EXPECT_TRUE(fs::exists(base_ + "/wrong/" + m.frames[0].raw_file));
}

TEST_F(Reprocess, AProjectWithoutRawPicturesIsRefusedUnchanged) {
  const std::string before = core::ReadWholeFile(base_ + "/direct/project.json");
  core::SilentProgress progress;
  EXPECT_THROW(ReprocessProject(base_ + "/direct", hw::OpenRig("sim:ideal").simulation->true_calibration(), "x", {}, progress),
               core::InputError);
  EXPECT_EQ(core::ReadWholeFile(base_ + "/direct/project.json"), before);
}

}  // namespace
}  // namespace colorscan::app
