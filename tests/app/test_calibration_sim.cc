// Calibration on the simulated rig, checked against the simulator's ground truth: the drone
// target's detection, both wizards walked (with a refused view retaken), the camera and laser
// figures, and the figure that matters: a scan with the measured calibration. One fixture
// calibrates once (9 camera views; every 2nd laser step at 3 target placements, seed 1 of the
// default rig "sim", with its speckle, microstep errors and filter glass shift). The sim:ideal
// floor of the measured calibration's scan: test_calibration_ideal.cc.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <tuple>

#include "app/calibration/calibration_capture.h"
#include "app/calibration/camera_wizard.h"
#include "app/calibration/laser_wizard.h"
#include "app/calibration/sim_calibration.h"
#include "app/calibration/sim_target_views.h"
#include "app/evaluation/ground_truth.h"
#include "app/project/project.h"
#include "app/scan/scan_session.h"
#include "core/calibration/calibration_file.h"
#include "core/calibration/pit_detection.h"
#include "core/common/errors.h"
#include "core/camera/camera_model.h"
#include "core/io/ply.h"
#include "hardware/rig.h"
#include "hardware/sim/sim_world.h"
#include "tests/app/frame_scan_rms.h"
#include "tests/app/noise_implied_rms.h"

namespace colorscan::app {
namespace {

namespace fs = std::filesystem;

constexpr int kLaserStride = 2;

double AngleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(std::abs(a.normalized().dot(b.normalized())), 0.0, 1.0)) * 180 / M_PI;
}

class CalibrationOnSim : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    rig_ = new hw::Rig(hw::OpenRig("sim"));
    options_.target = core::TwoPlaneTargetByName("drone");
    options_.camera_views = 9;
    options_.laser_step_stride = kLaserStride;
    camera_ = new core::CameraCalibrationResult(CalibrateCameraOnSim(*rig_, options_, &calibration_));
    core::SilentProgress progress;
    laser_ = new core::LaserPlaneCalibrationResult;
    CalibrateLaserOnSim(*rig_, options_, progress, &calibration_, laser_);
    laser_on_after_ = rig_->laser->IsOn();
  }
  static void TearDownTestSuite() {
    delete camera_;
    delete laser_;
    delete rig_;
  }
  const core::Calibration& truth() const { return rig_->simulation->true_calibration(); }

  static hw::Rig* rig_;
  static SimCalibrationOptions options_;
  static core::Calibration calibration_;
  static core::CameraCalibrationResult* camera_;
  static core::LaserPlaneCalibrationResult* laser_;
  static bool laser_on_after_;
};

hw::Rig* CalibrationOnSim::rig_ = nullptr;
SimCalibrationOptions CalibrationOnSim::options_;
core::Calibration CalibrationOnSim::calibration_;
core::CameraCalibrationResult* CalibrationOnSim::camera_ = nullptr;
core::LaserPlaneCalibrationResult* CalibrationOnSim::laser_ = nullptr;
bool CalibrationOnSim::laser_on_after_ = true;

TEST_F(CalibrationOnSim, DetectionIndexesEveryPitAndFindsItsCentre) {
  hw::sim::TargetPlacement home;
  home.target = options_.target;
  rig_->simulation->ShowTarget(home);
  const hw::Picture picture = CaptureTargetPicture(*rig_, std::chrono::milliseconds(2000));
  const core::PitDetection detection = core::DetectTwoPlaneTarget(picture.image, picture.format, options_.target);
  const hw::sim::TargetRenderer* renderer = rig_->simulation->target_renderer();
  ASSERT_NE(renderer, nullptr);
  ASSERT_TRUE(detection.accepted) << detection.reason;
  EXPECT_EQ(int(detection.pits.size()), 2 * options_.target.PitsPerPlane());
  // Right index: each centre lies next to the true image of its own pit (the pitch is ~60 px;
  // what is left is noise plus the small perspective bias the calibration removes).
  for (const auto& pit : detection.pits)
    EXPECT_LT((renderer->TruePixel(pit.x_in_target_mm) - pit.pixel).norm(), 0.2)
        << "plane " << int(pit.plane) << " row " << pit.row << " column " << pit.column;
  rig_->simulation->ShowTarget(std::nullopt);
}

TEST_F(CalibrationOnSim, CameraWizardRefusesAPartViewAndTakesTheRetake) {
  CameraWizardOptions o;
  o.target = options_.target;
  CameraWizard wizard(*rig_, o);
  EXPECT_THROW(wizard.Compute(), core::InputError);  // no view yet
  rig_->simulation->ShowTarget(SimPartlyOutOfView(options_.target));
  const CapturedView& bad = wizard.Capture("view 1");
  EXPECT_EQ(wizard.state(), CameraWizardState::kReviewView);
  EXPECT_FALSE(bad.detection.accepted);
  EXPECT_FALSE(bad.detection.reason.empty());
  EXPECT_THROW(wizard.Accept(), core::InputError);
  wizard.Retake();
  EXPECT_TRUE(wizard.accepted_views().empty());
  const auto placements =
      SimCameraViewPlacements(options_.target, truth().camera_from_world, 3);
  for (const auto& placement : placements) {
    rig_->simulation->ShowTarget(placement);
    ASSERT_TRUE(wizard.Capture("view").detection.accepted);
    wizard.Accept();
  }
  EXPECT_EQ(wizard.accepted_views().size(), 3u);
  const auto& result = wizard.Compute();
  EXPECT_EQ(wizard.state(), CameraWizardState::kReviewResult);
  EXPECT_EQ(result.views.size(), 3u);
  for (const auto& v : result.views) EXPECT_FALSE(v.flagged) << v.name;
  wizard.RetakeView(2);  // the engineer may drop any view and take another
  EXPECT_EQ(wizard.state(), CameraWizardState::kPlaceTarget);
  rig_->simulation->ShowTarget(placements[2]);
  wizard.Capture("view 3 again");
  wizard.Accept();
  wizard.Compute();
  const std::string path = (fs::temp_directory_path() / ("colorscan_cam_" + std::to_string(::getpid()) + ".json")).string();
  const core::Calibration saved = wizard.Save(path);
  EXPECT_EQ(wizard.state(), CameraWizardState::kSaved);
  const core::Calibration read = core::ReadCalibration(path);
  EXPECT_TRUE(read.laser.empty());  // camera only, until the laser wizard
  EXPECT_DOUBLE_EQ(read.camera.fx_px, saved.camera.fx_px);
  fs::remove(path);
  rig_->simulation->ShowTarget(std::nullopt);
}

TEST_F(CalibrationOnSim, FocalLengthsWithinFiveHundredthsOfAPercent) {
  EXPECT_LT(std::abs(camera_->camera.fx_px / truth().camera.fx_px - 1), 0.0005);
  EXPECT_LT(std::abs(camera_->camera.fy_px / truth().camera.fy_px - 1), 0.0005);
}

TEST_F(CalibrationOnSim, PrincipalPointWithinHalfAPixel) {
  EXPECT_LT(std::abs(camera_->camera.cx_px - truth().camera.cx_px), 0.5);
  EXPECT_LT(std::abs(camera_->camera.cy_px - truth().camera.cy_px), 0.5);
}

TEST_F(CalibrationOnSim, DistortionReprojectsWithinFiveHundredthsOfAPixelOverTheWholeImage) {
  // The measured and the true distortion, applied to the same ideal rays of every part of
  // the picture (corners included), in pixels.
  const auto& t = truth().camera;
  double worst = 0;
  for (int v = 0; v < t.height_px; v += 16)
    for (int u = 0; u < t.width_px; u += 16) {
      const Eigen::Vector2d ideal_px = core::UndistortPixel(t, {double(u), double(v)});
      const Eigen::Vector2d ideal((ideal_px.x() - t.cx_px) / t.fx_px, (ideal_px.y() - t.cy_px) / t.fy_px);
      const Eigen::Vector2d difference = core::Distort(camera_->camera, ideal) - core::Distort(t, ideal);
      worst = std::max(worst, difference.norm() * t.fx_px);
    }
  std::cout << "distortion vs the truth, worst over the whole image: " << worst << " px\n";
  EXPECT_LT(worst, 0.05);
}

TEST_F(CalibrationOnSim, ReportsResidualsUncertaintiesAndCoverage) {
  EXPECT_EQ(camera_->views.size(), 9u);
  EXPECT_GT(camera_->rms_px, 0);
  EXPECT_LT(camera_->rms_px, 0.05);
  for (const auto& v : camera_->views) {
    EXPECT_EQ(v.residuals_px.size(), std::size_t(2 * options_.target.PitsPerPlane()));
    EXPECT_FALSE(v.flagged) << v.name;
  }
  // The standard deviations must cover the actual errors (within 3 sigma).
  EXPECT_LT(std::abs(camera_->camera.fx_px - truth().camera.fx_px), 3 * camera_->intrinsics_std[0]);
  EXPECT_LT(std::abs(camera_->camera.cx_px - truth().camera.cx_px), 3 * camera_->intrinsics_std[2]);
  EXPECT_GT(camera_->coverage, 0.7);
  // The paper's linear method alone (no distortion) is already within a fraction of a pixel.
  EXPECT_LT(camera_->linear_rms_px, 0.5);
}

// What the sensor's noise does to the detected pit centres at the camera placements. Each
// placement is pictured twice (consecutive pictures carry independent shot and read noise) and
// its pits detected in both: per pit d = c1 - c2 cancels every deterministic error (a circle
// centre's perspective bias, the detector's own bias, a misfit of the lens model), so one
// detection's noise is RMS|d| / sqrt(2). Also each detection against the simulator's true
// projection of the pit's centre (noise plus bias).
struct PitCentreNoise {
  double noise_rms_px = 0;  // one detection, RMS of the 2D error's length (the calibration's convention)
  double truth_rms_px = 0;  // the detections against the true projections, same convention
  std::size_t pairs = 0;    // pits found in both pictures, over all placements
};

using PitKey = std::tuple<int, int, int>;  // plane, row, column

std::map<PitKey, Eigen::Vector2d> DetectPitCentres(hw::Rig& rig, const core::TwoPlaneTarget& target) {
  const hw::Picture picture = CaptureTargetPicture(rig, std::chrono::milliseconds(2000));
  const core::PitDetection detection = core::DetectTwoPlaneTarget(picture.image, picture.format, target);
  EXPECT_TRUE(detection.accepted) << detection.reason;
  std::map<PitKey, Eigen::Vector2d> centres;
  for (const auto& pit : detection.pits) centres[{int(pit.plane), pit.row, pit.column}] = pit.pixel;
  return centres;
}

PitCentreNoise MeasurePitCentreNoise(hw::Rig& rig, const core::TwoPlaneTarget& target,
                                     const std::vector<hw::sim::TargetPlacement>& placements) {
  double difference_sq = 0, truth_sq = 0;
  PitCentreNoise noise;
  for (const auto& placement : placements) {
    rig.simulation->ShowTarget(placement);
    const auto first = DetectPitCentres(rig, target), second = DetectPitCentres(rig, target);
    const hw::sim::TargetRenderer& renderer = *rig.simulation->target_renderer();
    for (const auto& [key, c1] : first) {
      const auto c2 = second.find(key);
      if (c2 == second.end()) continue;
      const auto& [plane, row, column] = key;
      const Eigen::Vector2d truth = renderer.TruePixel(target.PitCenter(core::TargetPlane(plane), row, column));
      difference_sq += (c1 - c2->second).squaredNorm();
      truth_sq += (c1 - truth).squaredNorm() + (c2->second - truth).squaredNorm();
      ++noise.pairs;
    }
  }
  rig.simulation->ShowTarget(std::nullopt);
  const double pairs = double(std::max<std::size_t>(noise.pairs, 1));
  noise.noise_rms_px = std::sqrt(difference_sq / pairs / 2);
  noise.truth_rms_px = std::sqrt(truth_sq / pairs / 2);
  return noise;
}

// Issue 3's floor: a calibration that models the rig fully leaves only the centres' noise,
// noise * sqrt(1 - parameters / measurements); a bias it does not remove would show above it.
TEST_F(CalibrationOnSim, ReprojectionRmsIsWithinTwentyPercentOfWhatThePitNoiseImplies) {
  const auto placements = SimCameraViewPlacements(options_.target, truth().camera_from_world, options_.camera_views);
  const PitCentreNoise noise = MeasurePitCentreNoise(*rig_, options_.target, placements);
  ASSERT_EQ(noise.pairs, placements.size() * std::size_t(2 * options_.target.PitsPerPlane()));
  std::size_t points = 0;
  for (const auto& view : camera_->views) points += view.residuals_px.size();
  const double implied_px = colorscan::testing::NoiseImpliedRmsPx(noise.noise_rms_px, camera_->views.size(), points);
  std::cout << "pit centres: noise " << noise.noise_rms_px << " px (repeated pictures), against the truth "
            << noise.truth_rms_px << " px; calibration RMS " << camera_->rms_px << " px, the noise implies "
            << implied_px << " px (ratio " << camera_->rms_px / implied_px << ")\n";
  EXPECT_NEAR(camera_->rms_px, implied_px, 0.2 * implied_px);
}

// The plane's offset from the truth at the target's middle, where the object will stand (mm),
// and the angle between the normals (degrees).
struct PlaneError {
  double normal_deg = 0, offset_mm = 0;
};
PlaneError ErrorOf(const Eigen::Vector4d& p, const Eigen::Vector4d& t) {
  const Eigen::Vector3d middle(45, 45, 45);
  const double sign = p.head<3>().dot(t.head<3>()) < 0 ? -1 : 1;
  return {AngleDeg(p.head<3>(), t.head<3>()),
          std::abs(sign * (p.head<3>().dot(middle) + p[3]) - (t.head<3>().dot(middle) + t[3]))};
}

TEST_F(CalibrationOnSim, PerStepPlanesMatchTheTruth) {
  ASSERT_GE(laser_->per_step.size(), 100u);  // 3 placements: most steps get a plane of their own
  PlaneError crossing, others;
  int crossing_steps = 0;
  for (const auto& p : laser_->per_step) {
    const PlaneError e = ErrorOf(p.plane, *truth().laser.PlaneAtStep(p.step));
    PlaneError& worst = p.crosses_both ? crossing : others;
    crossing_steps += p.crosses_both;
    worst.normal_deg = std::max(worst.normal_deg, e.normal_deg);
    worst.offset_mm = std::max(worst.offset_mm, e.offset_mm);
    // The floor for the steps whose line crosses both plates at one placement (the
    // paper's steps); lines of several placements lie closer together, so a looser one there.
    EXPECT_LT(e.normal_deg, p.crosses_both ? 0.005 : 0.03) << "step " << p.step;
    EXPECT_LT(e.offset_mm, p.crosses_both ? 0.01 : 0.015) << "step " << p.step;
  }
  EXPECT_GE(crossing_steps, 5);
  std::cout << laser_->per_step.size() << " per-step planes; " << crossing_steps << " crossing both plates: worst normal "
            << crossing.normal_deg << " deg, offset " << crossing.offset_mm << " mm; the others: "
            << others.normal_deg << " deg, " << others.offset_mm << " mm\n";
}

TEST_F(CalibrationOnSim, RotatingModelServesEveryStepOfTheSweep) {
  ASSERT_TRUE(laser_->laser.rotating.has_value());
  PlaneError worst;
  for (int step = 0; step < rig_->sweep.step_count; ++step) {
    const PlaneError e = ErrorOf(*calibration_.laser.PlaneAtStep(step), *truth().laser.PlaneAtStep(step));
    worst.normal_deg = std::max(worst.normal_deg, e.normal_deg);
    worst.offset_mm = std::max(worst.offset_mm, e.offset_mm);
    // The floor, met by the model over the whole sweep.
    EXPECT_LT(e.normal_deg, 0.005) << step;
    EXPECT_LT(e.offset_mm, 0.01) << step;
  }
  std::cout << "every step (" << laser_->chosen << "): worst normal " << worst.normal_deg << " deg, offset "
            << worst.offset_mm << " mm; model " << laser_->laser.rotating->step_deg << " deg per step, truth "
            << truth().laser.rotating->step_deg << "\n";
  EXPECT_TRUE(laser_->chosen == "per-step" || laser_->chosen == "rotating");
  EXPECT_GT(laser_->holdout_per_step_mm, 0);
  EXPECT_GT(laser_->holdout_rotating_mm, 0);
}

TEST_F(CalibrationOnSim, LaserIsOffAfterTheSweep) { EXPECT_FALSE(laser_on_after_); }

TEST_F(CalibrationOnSim, TheRigHasMicrostepErrorsAndTheFilterShiftOn) {
  // The floors above are met with both effects on: the true planes wander off the even sweep.
  ASSERT_EQ(truth().laser.rotating->microsteps_per_full_step, 16);
  ASSERT_GT(truth().filter_shift_px.norm(), 1.0);
}

TEST_F(CalibrationOnSim, FilterShiftIsRecoveredWithinAHundredthOfAPixel) {
  const Eigen::Vector2d error = calibration_.filter_shift_px - truth().filter_shift_px;
  std::cout << "filter shift: measured " << calibration_.filter_shift_px.transpose() << " px, truth "
            << truth().filter_shift_px.transpose() << " px\n";
  EXPECT_LT(error.norm(), 0.01);
}

TEST_F(CalibrationOnSim, ModelIsChosenOnlyWhenItPredictsHeldOutStepsBetter) {
  EXPECT_EQ(laser_->chosen == "rotating", laser_->holdout_rotating_mm <= laser_->holdout_per_step_mm);
  // The rotating model's microstep correction follows the true error pattern.
  ASSERT_TRUE(calibration_.laser.rotating.has_value());
  const auto& fitted = *calibration_.laser.rotating;
  const auto& truth_model = *truth().laser.rotating;
  ASSERT_EQ(fitted.microsteps_per_full_step, 16);
  for (int k = 0; k < 64; ++k) {
    const double fitted_error = fitted.AngleDegAtStep(k) - k * fitted.step_deg;
    const double true_error = truth_model.AngleDegAtStep(k) - k * truth_model.step_deg;
    EXPECT_NEAR(fitted_error - fitted.AngleDegAtStep(0), true_error - truth_model.AngleDegAtStep(0), 0.002) << k;
  }
}

TEST_F(CalibrationOnSim, ScanWithTheMeasuredCalibrationIsWithinTwentyPercentOfTheTrueOne) {
  const std::string base = (fs::temp_directory_path() / ("colorscan_calscan_" + std::to_string(::getpid()))).string();
  const double measured = colorscan::testing::ScanSurfaceRmsMm(*rig_, calibration_, "sim", base + "_measured");
  const double true_calibration = colorscan::testing::ScanSurfaceRmsMm(*rig_, truth(), "sim", base + "_truth");
  std::cout << "surface RMS: measured calibration " << measured << " mm, true calibration " << true_calibration
            << " mm\n";
  RecordProperty("measured_over_true", std::to_string(measured / true_calibration));
  // "sim" has speckle, the microstep errors and the filter shift on: the floor for sim
  // is the ratio (0.05 mm is sim:ideal's, test_calibration_ideal.cc; the speckle limit of this
  // rig, 0.0505 mm, leaves no scan of sim within it).
  EXPECT_LT(measured, 1.2 * true_calibration);
}

TEST_F(CalibrationOnSim, LaserWizardWalksItsStepsAndSaves) {
  LaserWizardOptions o;
  o.target = options_.target;
  o.sweep.step_stride = 8;  // a quick pass: the figures are checked above
  core::Calibration camera_only;  // the camera part only, as the camera wizard saves it
  camera_only.camera = calibration_.camera;
  camera_only.camera_from_world = calibration_.camera_from_world;
  LaserWizard wizard(*rig_, camera_only, o);
  EXPECT_THROW(wizard.Fit(), core::InputError);  // not swept yet
  core::SilentProgress progress;
  // A placement whose pits cannot all be told apart is refused with the reason, nothing swept.
  rig_->simulation->ShowTarget(SimPartlyOutOfView(options_.target));
  try {
    wizard.Sweep(progress);
    ADD_FAILURE() << "a target partly out of view was swept";
  } catch (const core::RuntimeError& e) {
    EXPECT_NE(std::string(e.what()).find("placement 1"), std::string::npos) << e.what();
  }
  EXPECT_EQ(wizard.state(), LaserWizardState::kReadyToSweep);
  EXPECT_FALSE(rig_->laser->IsOn());
  const auto placements = SimLaserPlacements(options_.target, truth().camera_from_world, 2);
  for (const auto& placement : placements) {
    rig_->simulation->ShowTarget(placement);
    ASSERT_TRUE(wizard.Sweep(progress));
    EXPECT_EQ(wizard.state(), LaserWizardState::kSwept);
    EXPECT_FALSE(rig_->laser->IsOn());
  }
  // Each placement's pose is measured from its pits: within 0.02 mm of where the target stands.
  ASSERT_EQ(wizard.placements().size(), 2u);
  const Eigen::Vector3d corners[] = {{0, 0, 0}, {100, 0, 90}, {0, 100, 90}};
  for (std::size_t i = 0; i < 2; ++i)
    for (const auto& corner : corners)
      EXPECT_LT((wizard.placements()[i].world_from_target * corner - placements[i].world_from_target * corner).norm(),
                0.02)
          << "placement " << i + 1;
  const auto& fit = wizard.Fit();
  EXPECT_EQ(wizard.state(), LaserWizardState::kReviewFit);
  EXPECT_GE(fit.per_step.size(), 2u);
  wizard.Resweep();
  EXPECT_TRUE(wizard.placements().empty());
  for (const auto& placement : placements) {
    rig_->simulation->ShowTarget(placement);
    ASSERT_TRUE(wizard.Sweep(progress));
  }
  wizard.Fit();
  const std::string path = (fs::temp_directory_path() / ("colorscan_laser_" + std::to_string(::getpid()) + ".json")).string();
  wizard.Save(path);
  EXPECT_EQ(wizard.state(), LaserWizardState::kSaved);
  EXPECT_FALSE(core::ReadCalibration(path).laser.empty());
  fs::remove(path);
  rig_->simulation->ShowTarget(std::nullopt);
}

TEST_F(CalibrationOnSim, CancelledSweepStopsWithTheLaserOff) {
  hw::sim::TargetPlacement home;
  home.target = options_.target;
  rig_->simulation->ShowTarget(home);
  LaserWizardOptions o;
  o.target = options_.target;
  LaserWizard wizard(*rig_, calibration_, o);
  core::SilentProgress progress;
  progress.RequestCancel();
  EXPECT_FALSE(wizard.Sweep(progress));
  EXPECT_EQ(wizard.state(), LaserWizardState::kReadyToSweep);
  EXPECT_FALSE(rig_->laser->IsOn());
  rig_->simulation->ShowTarget(std::nullopt);
}

}  // namespace
}  // namespace colorscan::app
