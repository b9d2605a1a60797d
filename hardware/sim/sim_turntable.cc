#include "hardware/sim/sim_turntable.h"

#include <cmath>
#include <random>

#include "core/calibration/turntable_axis.h"
#include "core/io/atomic_file.h"
#include "core/io/json_fields.h"

namespace colorscan::hw::sim {

double SimTurntableConfig::TrueAngleDeg(int step) const {
  if (step == 0) return 0.0;  // the home position the angles count from
  // A position's own error, the same each time it is commanded (a gear tooth's or a belt
  // pitch's error): drawn from the drive's seed and the step.
  std::mt19937 random(error_seed * 2654435761u ^ static_cast<unsigned>(step));
  std::normal_distribution<double> error(0.0, angle_error_deg);
  return deg_per_step * step + error(random);
}

Eigen::Isometry3d SimTurntableConfig::MotionAtStep(int step) const {
  return core::RotationAboutAxis(axis_point_mm, axis_dir, TrueAngleDeg(step));
}

Eigen::Isometry3d SimTurntableConfig::WorldFromPlatter() const {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis_dir.normalized()).toRotationMatrix();
  pose.translation() = axis_point_mm;
  return pose;
}

SimTurntableConfig DefaultSimTurntable() { return SimTurntableConfig{}; }

SimTurntableConfig ParseSimTurntable(const core::JsonFields& f, const nlohmann::json& s) {
  SimTurntableConfig t;
  core::CheckKnownKeys(f, s, "turntable",
                       {"backend", "axis_point_mm", "axis_dir", "deg_per_step", "steps_per_frame", "angle_error_deg",
                        "error_seed", "platter_radius_mm"});
  if (s.contains("axis_point_mm")) {
    const auto p = f.Numbers(s["axis_point_mm"], "turntable.axis_point_mm", 3);
    for (int i = 0; i < 3; ++i)
      if (std::abs(p[i]) > 100) f.Fail("turntable.axis_point_mm", "3 numbers from -100 to 100 (mm, near the rig's centre)");
    t.axis_point_mm = {p[0], p[1], p[2]};
  }
  if (s.contains("axis_dir")) {
    const auto d = f.Numbers(s["axis_dir"], "turntable.axis_dir", 3);
    const Eigen::Vector3d dir(d[0], d[1], d[2]);
    // The platter carries the object: its axis must stand within 10 degrees of upright.
    if (dir.norm() < 1e-9 || dir.normalized().z() < std::cos(10 * M_PI / 180))
      f.Fail("turntable.axis_dir", "a direction within 10 degrees of +z (the platter carries the object)");
    t.axis_dir = dir.normalized();
  }
  t.deg_per_step = core::NumberOr(f, s, "turntable", "deg_per_step", t.deg_per_step, 1e-5, 10);
  t.steps_per_frame = core::IntegerOr(f, s, "turntable", "steps_per_frame", t.steps_per_frame, 1, 10000000);
  t.angle_error_deg = core::NumberOr(f, s, "turntable", "angle_error_deg", t.angle_error_deg, 0, 1);
  t.error_seed = unsigned(core::IntegerOr(f, s, "turntable", "error_seed", int(t.error_seed), 0, 1000000));
  t.platter_radius_mm = core::NumberOr(f, s, "turntable", "platter_radius_mm", t.platter_radius_mm, 20, 150);
  return t;
}

void WriteTurntableTruth(const std::string& path, const SimTurntableConfig& t, int frame_count) {
  nlohmann::json frames = nlohmann::json::array();
  for (int i = 0; i < frame_count; ++i)
    frames.push_back({{"step", i * t.steps_per_frame}, {"angle_deg", t.TrueAngleDeg(i * t.steps_per_frame)}});
  const nlohmann::json root = {
      {"axis_point_mm", {t.axis_point_mm.x(), t.axis_point_mm.y(), t.axis_point_mm.z()}},
      {"axis_dir", {t.axis_dir.x(), t.axis_dir.y(), t.axis_dir.z()}},
      {"deg_per_step", t.deg_per_step},
      {"angle_error_deg", t.angle_error_deg},
      {"steps_per_frame", t.steps_per_frame},
      {"frames", frames}};
  core::WriteFileAtomically(path, root.dump(2) + "\n");
}

}  // namespace colorscan::hw::sim
