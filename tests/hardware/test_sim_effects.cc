// The simulator's microstep angle errors and filter glass shift (effects.microstep_error,
// effects.filter_shift; hardware/sim/sim_rig_config.h): the true planes carry the documented
// error pattern, the closed filter shifts the target's and the object's pictures by the
// plate's shift, and sim:ideal has neither.
#include <gtest/gtest.h>

#include <cmath>

#include "core/calibration/pit_detection.h"
#include "core/calibration/two_plane_target.h"
#include "hardware/sim/builtin_objects.h"
#include "hardware/sim/line_truth.h"
#include "hardware/sim/sim_renderer.h"
#include "hardware/sim/sim_world.h"

namespace colorscan::hw::sim {
namespace {

// The signed angle (degrees) from plane a's normal to plane b's about `axis`.
double SignedAngleDeg(const Eigen::Vector4d& a, const Eigen::Vector4d& b, const Eigen::Vector3d& axis) {
  const Eigen::Vector3d na = a.head<3>(), nb = b.head<3>();
  return std::atan2(na.cross(nb).dot(axis), na.dot(nb)) * 180 / M_PI;
}

// The documented pattern, written out again: amplitude (percent of a full step) times
// sin(2 pi h k / period + phase), for the full step (period 16) and the electrical cycle (64).
double DocumentedErrorDeg(const SimStepperConfig& s, int k) {
  const double full_step_deg = 0.05625 * 16;
  const auto& e = s.microstep_error;
  double error = 0;
  for (int h = 1; h <= 2; ++h) {
    error += e.full_step_pct[h - 1] / 100 * full_step_deg * std::sin(2 * M_PI * h * k / 16 + e.full_step_phase_deg[h - 1] * M_PI / 180);
    error += e.electrical_pct[h - 1] / 100 * full_step_deg * std::sin(2 * M_PI * h * k / 64 + e.electrical_phase_deg[h - 1] * M_PI / 180);
  }
  return error;
}

TEST(SimEffects, SimTurnsEveryEffectOnAndSimIdealNone) {
  const SimRigConfig sim = SimRigByName("sim"), ideal = SimRigByName("sim:ideal");
  EXPECT_TRUE(sim.speckle && sim.microstep_error && sim.filter_shift);
  EXPECT_FALSE(ideal.speckle || ideal.microstep_error || ideal.filter_shift);
  const core::Calibration truth = ideal.TrueCalibration();
  EXPECT_TRUE(truth.filter_shift_px.isZero());
  EXPECT_EQ(truth.laser.rotating->microsteps_per_full_step, 0);
}

TEST(SimEffects, TruePlanesCarryTheDocumentedMicrostepErrorPattern) {
  const SimRigConfig sim = SimRigByName("sim");
  const core::Calibration truth = sim.TrueCalibration(), ideal = SimRigByName("sim:ideal").TrueCalibration();
  const Eigen::Vector3d axis = truth.laser.rotating->axis_dir;
  double largest_deg = 0;
  for (int k = 0; k < sim.stepper.step_count; ++k) {
    const double error_deg = SignedAngleDeg(*ideal.laser.PlaneAtStep(k), *truth.laser.PlaneAtStep(k), axis);
    EXPECT_NEAR(error_deg, DocumentedErrorDeg(sim.stepper, k), 1e-9) << "step " << k;
    // The true plane still holds the rotation axis.
    const Eigen::Vector4d p = *truth.laser.PlaneAtStep(k);
    EXPECT_NEAR(p.head<3>().dot(truth.laser.rotating->axis_point_mm) + p[3], 0, 1e-9);
    largest_deg = std::max(largest_deg, std::abs(error_deg));
  }
  // A few percent of a full step (0.9 degrees at the laser): 2 to 5 %.
  EXPECT_GT(largest_deg, 0.02 * 0.9);
  EXPECT_LT(largest_deg, 0.05 * 0.9);
}

TEST(SimEffects, FilterShiftIsThePlateShiftOfTheRigsGlass) {
  const SimRigConfig sim = SimRigByName("sim");
  // 1 mm of n = 1.52 glass tilted 2 degrees: 1 * sin 2 (1 - cos 2 / sqrt(1.52^2 - sin^2 2))
  // = 0.011947 mm = 2.254 px of 5.3 um, toward 30 degrees.
  const Eigen::Vector2d shift = sim.TrueCalibration().filter_shift_px;
  EXPECT_NEAR(shift.norm(), 2.2541, 0.001);
  EXPECT_NEAR(std::atan2(shift.y(), shift.x()) * 180 / M_PI, 30, 1e-9);
}

TEST(SimEffects, ClosedFilterShiftsTheTargetPicture) {
  SimRigConfig rig = SimRigByName("sim");
  rig.camera.noise = false;
  SimWorld world(rig, MakeSphere({45, 45, 40}, 20, 24, {200, 200, 200}), 1);
  TargetPlacement home;
  home.target = core::TwoPlaneTargetByName("drone");
  world.ShowTarget(home);
  world.SetFilterClosed(false);
  const core::Image8 open = world.TakePicture(rig.camera.exposure_us);
  world.SetFilterClosed(true);
  // The filter passes 1 % of the ambient light: 100 times the exposure.
  const core::Image8 closed = world.TakePicture(rig.camera.exposure_us / rig.filter.ambient_transmission);
  const auto a = core::DetectTwoPlaneTarget(open, world.pixel_format(), home.target);
  const auto b = core::DetectTwoPlaneTarget(closed, world.pixel_format(), home.target);
  ASSERT_TRUE(a.accepted && b.accepted) << a.reason << b.reason;
  ASSERT_EQ(a.pits.size(), b.pits.size());
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < a.pits.size(); ++i) mean += b.pits[i].pixel - a.pits[i].pixel;
  mean /= double(a.pits.size());
  const Eigen::Vector2d truth = world.true_calibration().filter_shift_px;
  EXPECT_LT((mean - truth).norm(), 0.01) << mean.transpose() << " against " << truth.transpose();
}

TEST(SimEffects, ClosedFilterShiftsTheObjectsLaserLine) {
  SimRigConfig shifted = SimRigByName("sim");
  shifted.speckle = false;  // the exact centres need a smooth line
  SimRigConfig plain = shifted;
  plain.filter_shift = false;
  const auto sphere = MakeSphere({45, 45, 40}, 35, 60, {200, 200, 200});
  SimWorld a(shifted, sphere, 1), b(plain, sphere, 1);
  const Eigen::Vector2d shift = a.true_calibration().filter_shift_px;
  const auto with = ExactLineCentres(a.renderer(), shifted, 195), without = ExactLineCentres(b.renderer(), plain, 195);
  // Row v through the glass shows row v - dy of the plain picture, moved by dx.
  int rows = 0;
  double worst = 0;
  for (int v = 4; v + 4 < int(with.size()); ++v) {
    const double source = v - shift.y();
    const int v0 = int(std::floor(source));
    const double f = source - v0;
    const double expected = (1 - f) * without[v0] + f * without[v0 + 1] + shift.x();
    if (std::isnan(with[v]) || std::isnan(expected)) continue;
    // Linear between rows holds where the line does not bend (the sphere's mesh has facets).
    const double bend = std::abs(without[v0 + 1] - 2 * without[v0] + without[v0 - 1]) +
                        std::abs(without[v0 + 2] - 2 * without[v0 + 1] + without[v0]);
    if (!(bend < 0.01)) continue;
    worst = std::max(worst, std::abs(with[v] - expected));
    ++rows;
  }
  EXPECT_GT(rows, 200);
  EXPECT_LT(worst, 0.02);
}

}  // namespace
}  // namespace colorscan::hw::sim
