// The rotating plane model's microstep correction (calibration.h): the angle it gives, and
// its terms fitted on points of a known sweep. (Its file fields: test_calibration_file.cc.)
#include <gtest/gtest.h>

#include <random>

#include "core/calibration/rotating_plane_fit.h"
#include "tests/core/rotating_model_fixture.h"

namespace colorscan::core {
namespace {

RotatingPlaneModel SweepWithMicrostepError() {
  RotatingPlaneModel m = testing_support::MakeRotatingModel();
  m.microsteps_per_full_step = 16;
  m.microstep_terms_deg = {0.006, -0.004, 0.002, 0.001, 0.012, 0.011, -0.005, 0.003};
  return m;
}

TEST(MicrostepModel, AngleIsTheStepAnglePlusTheFourHarmonics) {
  const RotatingPlaneModel m = SweepWithMicrostepError();
  // Step 8: half a full step, an eighth of the electrical cycle (64).
  const double expected = 8 * 0.05625 + 0.006 * std::cos(M_PI / 4) - 0.004 * std::sin(M_PI / 4) +
                          0.002 * std::cos(M_PI / 2) + 0.001 * std::sin(M_PI / 2) + 0.012 * std::cos(M_PI) +
                          0.011 * std::sin(M_PI) - 0.005 * std::cos(2 * M_PI) + 0.003 * std::sin(2 * M_PI);
  EXPECT_NEAR(m.AngleDegAtStep(8), expected, 1e-12);
  // The pattern repeats with the electrical cycle.
  EXPECT_NEAR(m.AngleDegAtStep(200 + 64) - m.AngleDegAtStep(200), 64 * 0.05625, 1e-12);
}

TEST(MicrostepModel, FitRecoversTheTermsFromEveryStepsLine) {
  const RotatingPlaneModel truth = SweepWithMicrostepError();
  std::vector<StepPoints> steps;
  std::mt19937 random(5);
  std::normal_distribution<double> noise(0, 0.005);
  for (int k = 0; k < 390; ++k) {
    const Eigen::Vector4d plane = truth.PlaneAtStep(k);
    StepPoints s;
    s.step = k;
    // Two lines per step, as on two target placements: at 300 and 500 mm from the axis.
    for (int i = 0; i < 20; ++i)
      for (double r : {300.0, 500.0})
        s.points_mm.push_back(testing_support::PointOnStepPlane(truth, k, r + i * 0.4, 2.0 * (i - 10)) +
                              noise(random) * plane.head<3>());
    steps.push_back(s);
  }
  RotatingPlaneModel guess = truth;  // the geometry roughly right, no microstep terms yet
  guess.axis_point_mm += Eigen::Vector3d(2, -1, 0);
  guess.step_deg = 0.05626;
  guess.microstep_terms_deg = {};
  double rms = 1;
  const RotatingPlaneModel fitted = FitRotatingPlane(steps, guess, &rms);
  EXPECT_LT(rms, 0.006);
  for (int i = 0; i < 8; ++i) EXPECT_NEAR(fitted.microstep_terms_deg[i], truth.microstep_terms_deg[i], 2e-4) << i;
  const Eigen::Vector3d middle(45, 45, 45);
  for (int k = 0; k < 390; ++k) {
    const Eigen::Vector4d t = truth.PlaneAtStep(k), f = fitted.PlaneAtStep(k);
    EXPECT_NEAR(f.head<3>().dot(middle) + f[3], t.head<3>().dot(middle) + t[3], 0.002) << k;
  }
}

}  // namespace
}  // namespace colorscan::core
