// The calibration check on the simulated rig's artifacts (app/calibration/artifact_check.h):
// the figures against the simulator's truth, with the true calibration and with calibrations
// made wrong on purpose, whose effect on the sphere spacing the test predicts.
#include <iostream>

#include <gtest/gtest.h>

#include "app/calibration/artifact_check.h"
#include "hardware/sim/builtin_artifacts.h"
#include "hardware/sim/sim_world.h"

namespace colorscan::app {
namespace {

// Every other laser step: a frame at half the cost, the spheres still have thousands of points.
ArtifactCheckOptions OnePosition() {
  ArtifactCheckOptions options;
  options.positions = 1;
  options.frame.step_stride = 2;
  return options;
}

ArtifactCheckReport Check(hw::Rig& rig, const core::Calibration& calibration) {
  core::SilentProgress progress;
  const auto artifact = BuiltinArtifactOfRig(rig);
  if (!artifact) throw std::logic_error("the rig scans no artifact");
  return RunArtifactCheck(rig, calibration, *artifact, OnePosition(), progress);
}

// The true sphere centres of position 0 in the world.
std::vector<Eigen::Vector3d> TrueCenters(const hw::Rig& rig) {
  const Eigen::Isometry3d world_from_object = rig.simulation->WorldFromObject(0);
  std::vector<Eigen::Vector3d> centers;
  for (const auto& c : hw::sim::BuiltinArtifactTruth("sphere-bar").sphere_centers_mm)
    centers.push_back(world_from_object * c);
  return centers;
}

double DistanceToNearest(const Eigen::Vector3d& p, const std::vector<Eigen::Vector3d>& candidates) {
  double nearest = 1e300;
  for (const auto& c : candidates) nearest = std::min(nearest, (p - c).norm());
  return nearest;
}

TEST(ArtifactCheck, TrueCalibrationMeasuresTheSphereBarAsItIs) {
  hw::Rig rig = hw::OpenRig("sim:ideal:sphere-bar");
  const ArtifactCheckReport r = Check(rig, rig.simulation->true_calibration());
  ASSERT_EQ(r.sphere_bar.size(), 1u);
  const auto& bar = r.sphere_bar[0];
  for (const auto& s : bar.spheres) {
    EXPECT_LT(DistanceToNearest(s.fit.center_mm, TrueCenters(rig)), 0.03);
    EXPECT_LT(std::abs(s.size_error_mm), 0.03);
    EXPECT_LT(s.rms_mm, 0.02);
    EXPECT_GT(s.points_used, 1000u);
  }
  EXPECT_LT(std::abs(bar.spacing_error_mm), 0.03);
  ASSERT_EQ(r.figures.size(), 3u);
  EXPECT_EQ(r.figures[2].symbol, "SD");
  EXPECT_EQ(r.figures[2].value_mm, bar.spacing_error_mm);
}

TEST(ArtifactCheck, AScaledCalibrationScalesTheSpacingAndTheSize) {
  // Moving the camera centre and every laser plane away from the world origin by a factor s
  // scales every triangulated point by s exactly (ray O + t v against n.x + d = 0: both O and d
  // scale). The same pictures (a fresh rig, the same seed) then give a distance s times the
  // true calibration's: SD' = s (90 + SD) - 90, about (s - 1) 90 = 0.18 mm, and likewise PS.
  const double s = 1.002;
  hw::Rig rig = hw::OpenRig("sim:ideal:sphere-bar");
  const core::Calibration truth = rig.simulation->true_calibration();
  core::Calibration scaled = truth;
  Eigen::Isometry3d world_from_camera = scaled.camera_from_world.inverse();
  world_from_camera.translation() *= s;
  scaled.camera_from_world = world_from_camera.inverse();
  for (auto& plane : scaled.laser.planes) plane(3) *= s;
  scaled.laser.rotating.reset();
  const ArtifactCheckReport reference = Check(rig, truth);
  hw::Rig same_rig = hw::OpenRig("sim:ideal:sphere-bar");
  const ArtifactCheckReport r = Check(same_rig, scaled);
  ASSERT_EQ(r.sphere_bar.size(), 1u);
  ASSERT_EQ(reference.sphere_bar.size(), 1u);
  const auto& bar = r.sphere_bar[0];
  const auto& true_bar = reference.sphere_bar[0];
  EXPECT_NEAR(bar.spacing_error_mm, s * (90 + true_bar.spacing_error_mm) - 90, 0.002);
  EXPECT_NEAR(bar.spacing_error_mm, (s - 1) * 90, 0.03);
  for (int i = 0; i < 2; ++i)
    EXPECT_NEAR(bar.spheres[i].size_error_mm, s * (25 + true_bar.spheres[i].size_error_mm) - 25, 0.002);
  EXPECT_FALSE(r.figures[2].Passed());  // SD 0.18 mm against sim:ideal's limit of 0.10
  EXPECT_TRUE(reference.figures[2].Passed());
}

// The plane of a fractional step of a rotating model.
Eigen::Vector4d PlaneAt(core::RotatingPlaneModel model, double step) {
  model.step_deg *= step;
  return model.PlaneAtStep(1);
}

// Where a calibration with the wrong laser model puts the true point x: the camera ray through x
// meets the wrong plane of the step whose true plane holds x (to first order, a sphere's centre
// moves as its surface does).
Eigen::Vector3d Distorted(const Eigen::Vector3d& x, const core::RotatingPlaneModel& truth,
                          const core::RotatingPlaneModel& wrong, const Eigen::Vector3d& camera_center) {
  const auto side = [&](double step) { return PlaneAt(truth, step).head<3>().dot(x) + PlaneAt(truth, step)(3); };
  double low = -200, high = 600;  // bisection for the step of x
  for (int i = 0; i < 80; ++i) ((side(low) < 0) == (side(0.5 * (low + high)) < 0) ? low : high) = 0.5 * (low + high);
  const Eigen::Vector4d plane = PlaneAt(wrong, 0.5 * (low + high));
  const Eigen::Vector3d ray = x - camera_center;
  const double t = -(plane.head<3>().dot(camera_center) + plane(3)) / plane.head<3>().dot(ray);
  return camera_center + t * ray;
}

TEST(ArtifactCheck, ALaserAngleErrorGivesThePredictedSpacingError) {
  // The calibration believes each step turns the laser 0.3 % more than it does (a wrong
  // microstep angle): the planes drift away from the true ones along the sweep.
  hw::Rig rig = hw::OpenRig("sim:ideal:sphere-bar");
  const core::Calibration truth = rig.simulation->true_calibration();
  core::Calibration wrong = truth;
  wrong.laser.rotating->step_deg *= 1.003;
  for (std::size_t i = 0; i < wrong.laser.planes.size(); ++i)
    wrong.laser.planes[i] = wrong.laser.rotating->PlaneAtStep(wrong.laser.first_step + int(i));
  const Eigen::Vector3d camera_center = truth.camera_from_world.inverse().translation();
  const std::vector<Eigen::Vector3d> centers = TrueCenters(rig);
  const double predicted_sd_mm =
      (Distorted(centers[0], *truth.laser.rotating, *wrong.laser.rotating, camera_center) -
       Distorted(centers[1], *truth.laser.rotating, *wrong.laser.rotating, camera_center)).norm() -
      (centers[0] - centers[1]).norm();
  ASSERT_GT(std::abs(predicted_sd_mm), 0.05) << "the error must be large enough to see";
  std::cout << "predicted SD " << predicted_sd_mm << " mm\n";
  const ArtifactCheckReport r = Check(rig, wrong);
  ASSERT_EQ(r.sphere_bar.size(), 1u);
  const double sd_mm = r.sphere_bar[0].spacing_error_mm;
  std::cout << "measured SD " << sd_mm << " mm\n";
  EXPECT_GT(sd_mm * predicted_sd_mm, 0) << "measured " << sd_mm << ", predicted " << predicted_sd_mm;
  EXPECT_NEAR(sd_mm, predicted_sd_mm, 0.1 * std::abs(predicted_sd_mm) + 0.01);
}

TEST(ArtifactCheck, TrueCalibrationFindsThePlateFlatWhereItIs) {
  hw::Rig rig = hw::OpenRig("sim:ideal:flat-plate");
  const ArtifactCheckReport r = Check(rig, rig.simulation->true_calibration());
  ASSERT_EQ(r.plate.size(), 1u);
  const auto truth = hw::sim::BuiltinArtifactTruth("flat-plate");
  const Eigen::Isometry3d world_from_object = rig.simulation->WorldFromObject(0);
  const Eigen::Vector3d normal = world_from_object.linear() * truth.plane_normal;
  const Eigen::Vector3d point = world_from_object * truth.plane_point_mm;
  const Eigen::Vector4d& fit = r.plate[0].plane;
  EXPECT_LT(std::acos(std::min(1.0, std::abs(fit.head<3>().dot(normal)))) * 180 / M_PI, 0.02);
  EXPECT_LT(std::abs(fit.head<3>().dot(point) + fit(3)), 0.02);
  EXPECT_LT(r.plate[0].flatness_error_mm, 0.1);
  EXPECT_GT(r.plate[0].flatness_error_mm, 0.0);
  EXPECT_GT(r.plate[0].points_used, 5000u);
  ASSERT_EQ(r.figures.size(), 1u);
  EXPECT_EQ(r.figures[0].symbol, "F");
}

// The rig's acceptance limits judge the figures; an artifact file's limit counts only for a
// figure the rig states none for; a figure without any limit is reported without a verdict.
TEST(ArtifactCheck, TheRigsLimitsComeBeforeTheArtifactsAndEachNamesItsSource) {
  ArtifactCheckReport r;
  r.rig_name = "lab";
  r.rig_limits.flatness_mm = 0.05;
  r.artifact.name = "my-plate";
  r.artifact.mpe.flatness_mm = 0.5;
  r.plate.resize(2);
  r.plate[0].flatness_error_mm = 0.03, r.plate[1].flatness_error_mm = 0.07;
  SummarizeCheck(r);
  ASSERT_EQ(r.figures.size(), 1u);
  EXPECT_EQ(r.figures[0].value_mm, 0.07);
  EXPECT_EQ(*r.figures[0].mpe_mm, 0.05);
  EXPECT_EQ(r.figures[0].limit_source, "rig lab");
  EXPECT_FALSE(r.Passed());  // 0.07 against the rig's 0.05, though the artifact file allows 0.5
  r.rig_limits.flatness_mm.reset();
  SummarizeCheck(r);
  EXPECT_EQ(r.figures[0].limit_source, "artifact my-plate");
  EXPECT_TRUE(r.Passed());
  r.artifact.mpe.flatness_mm.reset();
  SummarizeCheck(r);
  EXPECT_FALSE(r.figures[0].mpe_mm.has_value());
  EXPECT_NE(CheckReportText(r).find("no limit stated"), std::string::npos);
}

TEST(ArtifactCheck, AFigurineIsNoArtifact) {
  hw::Rig rig = hw::OpenRig("sim:ideal");
  EXPECT_FALSE(BuiltinArtifactOfRig(rig).has_value());
  EXPECT_TRUE(BuiltinArtifactOfRig(hw::OpenRig("sim:flat-plate")).has_value());
}

}  // namespace
}  // namespace colorscan::app
