#pragma once
// The simulated world behind the sim devices: the rig, the object and its support, where the
// object lies in each frame, and the state of the laser, filter and stepper. The devices
// (sim_devices.h) change the state; the camera renders what the state shows.
// Ground truth (true calibration, object mesh, support, poses) is written for accuracy
// measurement only; no processing command reads it (docs CLI.md).

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "core/calibration/calibration.h"
#include "core/geometry/point_cloud.h"
#include "core/image/image.h"
#include "hardware/sim/sim_color_chart.h"
#include "hardware/sim/sim_gloss.h"
#include "hardware/sim/sim_rig_config.h"
#include "hardware/sim/sim_targets.h"

namespace colorscan::hw::sim {

class RayScene;
class SimRenderer;

class SimWorld {
 public:
  // `object` is in object coordinates (mm); `seed` picks the object's placement per frame.
  SimWorld(SimRigConfig rig, core::TriangleMesh object, unsigned seed);
  ~SimWorld();

  const SimRigConfig& rig() const { return rig_; }
  const core::Calibration& true_calibration() const { return truth_; }
  const core::TriangleMesh& object() const { return object_; }
  const std::optional<core::TriangleMesh>& support() const { return support_; }

  // Where the object lies in frame i: turned about the vertical, sometimes flipped over,
  // slightly tilted, resting on the support. Deterministic for a seed.
  Eigen::Isometry3d WorldFromObject(int frame_index) const;
  // The object mesh moved into world coordinates for a frame.
  core::TriangleMesh ObjectInWorld(int frame_index) const;

  // Gloss per vertex of the object (sim_gloss.h; empty: matt, the default), e.g. the dark
  // vase's lacquer (BuiltinObjectGloss). Rebuilds the current view.
  void SetObjectGloss(std::vector<Gloss> per_vertex);
  const std::vector<Gloss>& object_gloss() const { return object_gloss_; }

  void PlaceObjectForFrame(int frame_index);
  int current_frame() const;
  void SetLaserOn(bool on);
  bool laser_on() const;
  void SetFilterClosed(bool closed);
  bool filter_closed() const;
  void SetLaserStep(int step);
  int laser_step() const;

  // A picture of the current state, for a camera exposure of exposure_us.
  core::Image8 TakePicture(double exposure_us);
  core::PixelFormat pixel_format() const;

  // PROJECT/ground_truth/: calibration.json, object.ply, support.ply, poses.json.
  void WriteGroundTruth(const std::string& directory, int frame_count) const;

  // The renderer of the current frame (tests read the exact signal and surface points).
  const SimRenderer& renderer() const { return *renderer_; }

  // Calibration: a target stands in front of the camera instead of the object, until
  // ShowTarget(std::nullopt) brings the object back. The placement is ground truth.
  void ShowTarget(const std::optional<TargetPlacement>& placement);
  bool showing_target() const;
  // The renderer of the target shown (tests read true pit pixels); null when none is shown.
  const TargetRenderer* target_renderer() const;
  // Color calibration: the color chart stands in front of the camera (instead of the object
  // or a target) until ShowColorChart(std::nullopt).
  void ShowColorChart(const std::optional<ColorChartPlacement>& placement);
  bool showing_color_chart() const;
  // The turntable (rig().turntable): the step the platter was sent to. A target shown rests on
  // the platter and turns with it; the object's frames are at step frame * steps_per_frame.
  void SetTurntableStep(int step);
  int turntable_step() const;
  // The support in world coordinates in a frame (the platter turns with the object).
  core::TriangleMesh SupportInWorld(int frame_index) const;

 private:
  void RebuildScene();

  SimRigConfig rig_;
  core::Calibration truth_;
  core::TriangleMesh object_;
  std::optional<core::TriangleMesh> support_;
  std::vector<Gloss> object_gloss_;
  unsigned seed_;

  mutable std::mutex mutex_;
  int frame_ = 0;
  bool laser_on_ = false;
  bool filter_closed_ = false;
  int laser_step_ = 0;
  std::uint64_t pictures_taken_ = 0;
  std::unique_ptr<RayScene> scene_;
  std::unique_ptr<SimRenderer> renderer_;
  std::unique_ptr<TargetRenderer> target_renderer_;  // built on first use
  bool showing_target_ = false;
  std::unique_ptr<ColorChartRenderer> chart_renderer_;  // built on first use
  std::optional<ColorChartPlacement> chart_;
  int turntable_step_ = 0;
  std::optional<TargetPlacement> target_home_;  // the target where it stands at turntable step 0
  TargetPlacement OnPlatter(const TargetPlacement& placement) const;
};

// Loads a mesh for the simulator (PLY or OBJ with vertex colors or a texture), checks that it
// has faces and a plausible size. Throws core::InputError naming the file and the problem.
core::TriangleMesh LoadObjectMesh(const std::string& path);

}  // namespace colorscan::hw::sim
