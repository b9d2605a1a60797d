#pragma once
// The simulated turntable (rig file `turntable` with backend "sim", or the `:turntable` option
// of a built-in rig name): a platter turning about an axis in the world frame, driven by a
// stepper. The object (or a calibration target) rests on the platter and turns with it. Like a
// real belt or gear drive, each position it is sent to carries a small angle error of its own
// (the same error whenever the same step is commanded again). All of it is ground truth
// (PROJECT/ground_truth/turntable.json); processing learns the axis only from `calibrate
// turntable`.

#include <string>

#include <Eigen/Geometry>
#include <nlohmann/json_fwd.hpp>

namespace colorscan::core {
class JsonFields;
}

namespace colorscan::hw::sim {

struct SimTurntableConfig {
  // A point of the axis and its direction, world frame (mm). The platter's top is the plane
  // through axis_point_mm perpendicular to the axis, centred on it.
  Eigen::Vector3d axis_point_mm{1.5, -2.0, 0.0};
  Eigen::Vector3d axis_dir = Eigen::Vector3d(0.004, -0.003, 1.0).normalized();
  double deg_per_step = 360.0 / (200 * 16 * 4);  // 200 full steps, 16 microsteps, 4:1 belt
  int steps_per_frame = 800;                     // 22.5 degrees: 16 frames a full turn
  double angle_error_deg = 0.01;                 // standard deviation of a position's angle error
  unsigned error_seed = 7;                       // which errors this drive has
  double platter_radius_mm = 48;

  // The true angle (degrees) the platter reaches when sent to `step` (0 at step 0).
  double TrueAngleDeg(int step) const;
  // World from world: the platter turned from step 0 to `step` (true angle).
  Eigen::Isometry3d MotionAtStep(int step) const;
  // World from platter: z along the axis, origin at axis_point_mm (where the platter's top is).
  Eigen::Isometry3d WorldFromPlatter() const;
};

// The turntable of `sim:...:turntable` rigs.
SimTurntableConfig DefaultSimTurntable();

// The rig file's `turntable` section of a simulated rig (fields left out keep the defaults);
// throws core::InputError naming the field.
SimTurntableConfig ParseSimTurntable(const core::JsonFields& f, const nlohmann::json& section);

// PROJECT/ground_truth/turntable.json: the true axis, angle per step and error, and each
// frame's commanded step and true angle (frame i is at step i * steps_per_frame).
void WriteTurntableTruth(const std::string& path, const SimTurntableConfig& turntable, int frame_count);

}  // namespace colorscan::hw::sim
