#include "app/calibration/sim_planar_views.h"

#include <cmath>

#include "core/calibration/zhang_calibration.h"
#include "core/camera/camera_model.h"
#include "core/common/errors.h"
#include "hardware/sim/sim_planar_target.h"

namespace colorscan::app {
namespace {

// Strongly tilted boards (Zhang's method learns the focal length and the principal point from
// the perspective of tilted planes), in the middle, at the edges and in the corners (the
// distortion is strongest there and must be pinned down by points, not extrapolated).
constexpr PlanarPose kPoses[] = {
    {0, 0, 0, 0, 0},           {0, 60, 0, 0, 0},           {0, -60, 10, 0, 0},        {90, 60, -10, 0, 0},
    {90, -60, 5, 0, 0},        {45, 55, 20, 0.3, 0.3},     {135, 55, -20, -0.3, 0.3}, {45, -55, 30, -0.3, -0.3},
    {135, -55, -30, 0.3, -0.3}, {0, 60, 90, 0, 0.32},      {0, -60, 90, 0, -0.32},    {90, 60, 0, 0.34, 0},
    {90, -60, 0, -0.34, 0},    {30, 50, 45, 0.15, -0.15},  {120, 50, -60, -0.15, 0.15}, {60, -50, 75, 0.15, 0.15},
    // More of the same kind (the principal point and the distortion improve with the square root
    // of the number of views): tilted 40-50 degrees about the axes in between, towards the edges
    // and the corners, turned in the board's plane.
    {22.5, 50, 15, 0.3, 0},     {112.5, -50, -15, -0.3, 0}, {67.5, 50, 60, 0, 0.3},    {157.5, -50, -60, 0, -0.3},
    {0, 45, 30, 0.3, 0.3},      {90, 45, -30, -0.3, -0.3},  {45, -40, 120, 0.3, -0.3}, {135, 40, -120, -0.3, 0.3}};

double Radians(double deg) { return deg * M_PI / 180; }

bool WhollyInView(const core::PlanarTarget& target, const core::CameraIntrinsics& camera,
                  const Eigen::Isometry3d& camera_from_target) {
  const Eigen::Vector4d e = target.Extent();
  const double margin_px = 8;
  for (double x : {e[0], e[1]})
    for (double y : {e[2], e[3]}) {
      const Eigen::Vector3d p = camera_from_target * Eigen::Vector3d(x, y, 0);
      if (p.z() <= 0) return false;
      const Eigen::Vector2d px = core::ProjectToPixel(camera, p);
      if (px.x() < margin_px || px.y() < margin_px || px.x() > camera.width_px - 1 - margin_px ||
          px.y() > camera.height_px - 1 - margin_px)
        return false;
    }
  return true;
}

}  // namespace

std::vector<Eigen::Isometry3d> SimPlanarPlacements(const core::PlanarTarget& target, const core::Calibration& truth,
                                                   int count) {
  if (count < 2 || count > int(std::size(kPoses)))
    throw core::InputError("planar views: from 2 to " + std::to_string(std::size(kPoses)) + " views");
  return PlanarPlacements(target, truth, std::vector<PlanarPose>(kPoses, kPoses + count));
}

std::vector<Eigen::Isometry3d> PlanarPlacements(const core::PlanarTarget& target, const core::Calibration& truth,
                                                const std::vector<PlanarPose>& poses) {
  const core::CameraIntrinsics& camera = truth.camera;
  const Eigen::Vector4d e = target.Extent();
  const Eigen::Vector3d board_centre((e[0] + e[1]) / 2, (e[2] + e[3]) / 2, 0);
  // The board fills about 70 % of the picture's width when it faces the camera.
  std::vector<Eigen::Isometry3d> placements;
  for (const PlanarPose& pose : poses) {
    const Eigen::Vector3d axis(std::cos(Radians(pose.tilt_axis_deg)), std::sin(Radians(pose.tilt_axis_deg)), 0);
    Eigen::Isometry3d camera_from_target = Eigen::Isometry3d::Identity();
    // Circles seen at grazing angles become thin ellipses the grid finder loses: tilted less.
    const double tilt_deg = target.type == core::PlanarTargetType::kAsymmetricCircles ? pose.tilt_deg * 0.6 : pose.tilt_deg;
    camera_from_target.linear() = (Eigen::AngleAxisd(Radians(tilt_deg), axis) *
                                   Eigen::AngleAxisd(Radians(pose.turn_deg), Eigen::Vector3d::UnitZ()))
                                      .toRotationMatrix();
    const Eigen::Vector3d direction(pose.shift_x * camera.width_px / camera.fx_px,
                                    pose.shift_y * camera.height_px / camera.fy_px, 1);
    // From close (the board as wide as the picture) backwards along the same direction until
    // the board is wholly in view.
    double distance_mm = camera.fx_px * (e[1] - e[0]) / camera.width_px;
    for (int step = 0; step < 60; ++step, distance_mm *= 1.04) {
      camera_from_target.translation() = distance_mm * direction - camera_from_target.linear() * board_centre;
      if (WhollyInView(target, camera, camera_from_target)) break;
    }
    placements.push_back(truth.camera_from_world.inverse() * camera_from_target);
  }
  return placements;
}

SimPlanarCalibration CalibratePlanarOnSim(const hw::sim::SimRigConfig& rig, const core::Calibration& truth,
                                          const core::PlanarTarget& target, int count, std::uint64_t seed) {
  hw::sim::PlanarTargetRenderer renderer(rig, truth);
  SimPlanarCalibration out;
  const auto placements = SimPlanarPlacements(target, truth, count);
  for (std::size_t i = 0; i < placements.size(); ++i) {
    const std::string name = "view " + std::to_string(i + 1);
    renderer.PrepareView({target, placements[i]});
    const core::Image8 picture = renderer.Render(seed * 1000 + i);
    const core::PlanarDetection detection = core::DetectPlanarTarget(picture, renderer.format(), target, name);
    if (!detection.accepted) throw core::RuntimeError(detection.reason);
    out.views.push_back(core::ToCalibrationView(name, detection));
  }
  core::CameraCalibrationOptions options;
  options.width_px = truth.camera.width_px, options.height_px = truth.camera.height_px;
  out.result = core::CalibratePlanarCamera(out.views, options);
  return out;
}

}  // namespace colorscan::app
