// The turntable end to end on the simulated rig (issues 3 and 5): the simulated turntable and
// its ground truth, `calibrate turntable`'s axis against the truth, a turntable scan whose
// frames record their steps, the merge seeded by the calibrated axis against the true poses,
// and a wrong axis detected (the merge then falls back to the features).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "app/calibration/turntable_calibration.h"
#include "app/evaluation/ground_truth.h"
#include "app/merge/merge_accuracy.h"
#include "app/merge/merge_job.h"
#include "app/project/project.h"
#include "app/scan/scan_session.h"
#include "core/calibration/calibration_file.h"
#include "core/common/errors.h"
#include "core/io/atomic_file.h"
#include "hardware/rig.h"
#include "core/io/ply.h"
#include "hardware/sim/sim_world.h"
#include "tests/app/support_truth.h"

namespace colorscan::app {
namespace {

namespace fs = std::filesystem;

constexpr int kFrames = 6;  // 22.5 degrees apart (the default turntable's 800 steps per frame)

double AngleBetweenDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * 180 / M_PI;
}

class TurntableScan : public ::testing::Test {
 protected:
  // Calibrates the axis on the noisy rig (true camera: the camera's own calibration has its
  // tests), then scans and merges on the ideal one with that axis.
  static void SetUpTestSuite() {
    root_ = (fs::temp_directory_path() / ("colorscan_turntable_" + std::to_string(::getpid()))).string();
    fs::remove_all(root_);
    fs::create_directories(root_);
    core::SilentProgress progress;
    {
      hw::Rig rig = hw::OpenRig("sim:turntable", {"", 2});
      calibration_ = new TurntableCalibrationResult(
          CalibrateTurntableOnSim(rig, rig.simulation->true_calibration(), {}, progress));
      true_axis_ = *rig.simulation->rig().turntable;
      platter_step_after_ = rig.positioner->TurntableStep().value_or(-1);
    }
    project_ = root_ + "/project";
    PrepareOutputDirectory(project_, false);
    hw::Rig rig = hw::OpenRig("sim:ideal:turntable", {"", 3});
    core::Calibration calibration = rig.simulation->true_calibration();
    calibration.turntable = calibration_->fit.axis;
    ScanOptions scan;
    scan.frames = kFrames;
    scan.project_dir = project_;
    scan.frame.step_stride = 3;
    ScanProject(rig, calibration, "sim:ideal:turntable", "simulator truth + calibrated turntable", scan, progress);
    fs::rename(project_ + "/ground_truth", root_ + "/ground_truth");  // no processing reads it
    MergeOptions options;
    options.project_dir = project_;
    merge_ = new MergeResult(RunMerge(options, progress));
    truth_ = new GroundTruth(ReadGroundTruth(root_ + "/ground_truth"));
  }
  static void TearDownTestSuite() {
    delete calibration_;
    delete merge_;
    delete truth_;
    fs::remove_all(root_);
  }

  static std::string root_, project_;
  static TurntableCalibrationResult* calibration_;
  static hw::sim::SimTurntableConfig true_axis_;
  static int platter_step_after_;
  static MergeResult* merge_;
  static GroundTruth* truth_;
};

std::string TurntableScan::root_, TurntableScan::project_;
TurntableCalibrationResult* TurntableScan::calibration_ = nullptr;
hw::sim::SimTurntableConfig TurntableScan::true_axis_;
int TurntableScan::platter_step_after_ = -1;
MergeResult* TurntableScan::merge_ = nullptr;
GroundTruth* TurntableScan::truth_ = nullptr;

TEST_F(TurntableScan, TheCalibratedAxisMeetsItsFloorOnTheNoisyRig) {
  const core::TurntableAxis& a = calibration_->fit.axis;
  const Eigen::Vector3d dir = true_axis_.axis_dir.normalized();
  const Eigen::Vector3d point_error = a.axis_point_mm - true_axis_.axis_point_mm;
  const double across_mm = (point_error - point_error.dot(dir) * dir).norm();
  EXPECT_LT(AngleBetweenDeg(a.axis_dir, dir), 0.01);
  EXPECT_LT(across_mm, 0.05);
  EXPECT_LT(100 * std::abs(a.deg_per_step - true_axis_.deg_per_step) / true_axis_.deg_per_step, 0.01);
  EXPECT_EQ(a.views, 10);
  EXPECT_TRUE(calibration_->fit.bad_views.empty());
  EXPECT_EQ(platter_step_after_, 0);  // the platter is home again
}

TEST_F(TurntableScan, FramesRecordTheirTurntableStepsAndTheTruthTurnsAboutTheAxis) {
  const ProjectManifest m = ReadManifest(project_);
  ASSERT_EQ(m.frames.size(), std::size_t(kFrames));
  const nlohmann::json truth = nlohmann::json::parse(core::ReadWholeFile(root_ + "/ground_truth/turntable.json"));
  for (int f = 0; f < kFrames; ++f) {
    ASSERT_TRUE(m.frames[f].turntable_step.has_value()) << "frame " << f;
    EXPECT_EQ(*m.frames[f].turntable_step, f * true_axis_.steps_per_frame);
    EXPECT_EQ(truth["frames"][f]["step"].get<int>(), f * true_axis_.steps_per_frame);
    // The true pose of frame f is frame 0's turned about the true axis by the true angle.
    const double angle = truth["frames"][f]["angle_deg"].get<double>();
    const Eigen::Isometry3d expected =
        core::RotationAboutAxis(true_axis_.axis_point_mm, true_axis_.axis_dir, -angle);
    EXPECT_LT((truth_->model_from_frame[f].matrix() - expected.matrix()).norm(), 1e-6) << "frame " << f;
    if (f > 0) {
      EXPECT_NE(angle, f * true_axis_.steps_per_frame * true_axis_.deg_per_step);  // the drive's error
    }
  }
}

TEST_F(TurntableScan, TheSeededMergePlacesEveryFrameWithinTheFloor) {
  for (int f = 0; f < kFrames; ++f) EXPECT_TRUE(merge_->registration.registered[f]) << "frame " << f;
  EXPECT_TRUE(merge_->registration.turntable_warning.empty()) << merge_->registration.turntable_warning;
  int seeded_consecutive = 0;
  for (const auto& p : merge_->registration.pairs) seeded_consecutive += p.seeded && p.j == p.i + 1;
  EXPECT_EQ(seeded_consecutive, kFrames - 1);
  const PoseErrors e = MeasurePoseErrors(merge_->registration.model_from_frame, merge_->registration.registered, *truth_);
  for (int f = 0; f < kFrames; ++f) {
    EXPECT_LT(e.rotation_deg[f], 0.05) << "frame " << f;
    EXPECT_LT(e.translation_mm[f], 0.05) << "frame " << f;
  }
  const nlohmann::json j = nlohmann::json::parse(core::ReadWholeFile(project_ + "/registration.json"));
  EXPECT_GE(j["turntable_seeded_pairs"].get<int>(), kFrames - 1);
}

TEST_F(TurntableScan, TheSupportTurningWithTheObjectIsStillRemoved) {
  // The platter is a disc about the turntable's axis: turned, it covers the same place, so the
  // support test finds it static like the fixed plinth.
  ASSERT_TRUE(merge_->registration.support.plane.has_value());
  EXPECT_GT(merge_->registration.support.plane->z(), 0.999);
  for (int f = 0; f < kFrames; ++f) {
    std::size_t below = 0;
    for (const auto& p : merge_->registration.objects[f].positions_mm) below += p.z() < 0.0f;
    EXPECT_EQ(below, 0u) << "frame " << f;
  }
}

TEST_F(TurntableScan, TheObjectTurningWithThePlatterIsKeptAndThePlatterRemoved) {
  // Against the truth (each frame point is the object's when closer to the posed object than
  // to the platter): the merge's support removal, told by the calibrated turntable that the
  // object turns with the platter, keeps the object and leaves none of the platter.
  std::vector<core::PointCloud> frames;
  for (int f = 0; f < kFrames; ++f) frames.push_back(core::ReadPly(project_ + "/" + FrameFileName(f)));
  const testing_support::SupportTally t =
      testing_support::TallyKept(frames, testing_support::ObjectLabels(frames, *truth_), merge_->registration.objects);
  ASSERT_GT(t.support, 10000u);
  EXPECT_GE(double(t.object_kept), 0.998 * double(t.object));
  EXPECT_LE(double(t.support_kept), 0.001 * double(t.support));
}

TEST_F(TurntableScan, AWrongAxisIsReportedAndTheFeaturesPlaceTheFrames) {
  const std::string wrong = root_ + "/wrong";
  fs::copy(project_, wrong, fs::copy_options::recursive);
  core::Calibration calibration = core::ReadCalibration(wrong + "/calibration.json");
  ASSERT_TRUE(calibration.turntable.has_value());
  calibration.turntable->axis_point_mm += Eigen::Vector3d(6, -4, 0);  // the axis 7 mm off
  core::WriteCalibration(wrong + "/calibration.json", calibration);
  MergeOptions options;
  options.project_dir = wrong;
  core::SilentProgress progress;
  const MergeResult r = RunMerge(options, progress);
  EXPECT_NE(r.registration.turntable_warning.find("calibrate turntable"), std::string::npos)
      << r.registration.turntable_warning;
  for (int f = 0; f < kFrames; ++f) EXPECT_TRUE(r.registration.registered[f]) << "frame " << f;
  const PoseErrors e = MeasurePoseErrors(r.registration.model_from_frame, r.registration.registered, *truth_);
  EXPECT_LT(e.max_rotation_deg, 0.05);
  EXPECT_LT(e.max_translation_mm, 0.05);
}

TEST(Turntable, ARigWithoutATurntableIsRefusedByName) {
  hw::Rig rig = hw::OpenRig("sim:ideal", {"", 1});
  core::SilentProgress progress;
  try {
    CalibrateTurntableOnSim(rig, rig.simulation->true_calibration(), {}, progress);
    ADD_FAILURE() << "calibrated a turntable on a rig without one";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no turntable"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(rig.simulation->showing_target());  // the target was taken away again
}

TEST(Turntable, RigNamesComposeAndTheRigFileSectionIsChecked) {
  EXPECT_TRUE(hw::sim::SimRigByName("sim:ideal:turntable").turntable.has_value());
  EXPECT_FALSE(hw::sim::SimRigByName("sim:ideal:turntable").speckle);
  EXPECT_EQ(hw::sim::SimRigByName("sim:turntable:pebble").object, "pebble");
  EXPECT_FALSE(hw::sim::SimRigByName("sim:pebble").turntable.has_value());
  const std::string rig = R"({"format": "colorscan-rig", "version": 1,
      "turntable": {"backend": "sim", "axis_dir": [0.5, 0, 1], "steps_per_frame": 400}})";
  try {
    hw::sim::ParseSimRig(rig, "tilted.json");
    ADD_FAILURE() << "a turntable tilted by 27 degrees was accepted";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("turntable.axis_dir"), std::string::npos) << e.what();
  }
  const hw::sim::SimRigConfig parsed = hw::sim::ParseSimRig(
      R"({"format": "colorscan-rig", "version": 1, "turntable": {"backend": "sim", "steps_per_frame": 400}})", "ok.json");
  ASSERT_TRUE(parsed.turntable.has_value());
  EXPECT_EQ(parsed.turntable->steps_per_frame, 400);
}

}  // namespace
}  // namespace colorscan::app
