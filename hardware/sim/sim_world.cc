#include "hardware/sim/sim_world.h"

#include <filesystem>
#include <random>

#include <nlohmann/json.hpp>

#include "core/calibration/calibration_file.h"
#include "core/common/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/mesh_file.h"
#include "core/io/ply.h"
#include "hardware/sim/builtin_objects.h"
#include "hardware/sim/builtin_artifacts.h"
#include "hardware/sim/ray_scene.h"
#include "hardware/sim/sim_renderer.h"
#include "hardware/sim/speckle.h"

namespace colorscan::hw::sim {
namespace {

constexpr double kPlinthRadiusMm = 48, kPlinthHeightMm = 30;

nlohmann::json MatrixJson(const Eigen::Matrix4d& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({m(r, 0), m(r, 1), m(r, 2), m(r, 3)});
  return rows;
}

}  // namespace

SimWorld::SimWorld(SimRigConfig rig, core::TriangleMesh object, unsigned seed)
    : rig_(std::move(rig)), truth_(rig_.TrueCalibration()), object_(std::move(object)), seed_(seed) {
  if (rig_.support)
    support_ = MakePlinth(rig_.camera.look_at_mm[0], rig_.camera.look_at_mm[1], kPlinthRadiusMm, kPlinthHeightMm);
  if (rig_.support && rig_.turntable) {  // the platter: a disc about the turntable's axis, top through its point
    support_ = MakePlinth(0, 0, rig_.turntable->platter_radius_mm, kPlinthHeightMm);
    const Eigen::Isometry3f world_from_platter = rig_.turntable->WorldFromPlatter().cast<float>();
    for (auto& v : support_->vertices_mm) v = world_from_platter * v;
  }
  renderer_ = std::make_unique<SimRenderer>(rig_, truth_);
  RebuildScene();
}

SimWorld::~SimWorld() = default;

Eigen::Isometry3d SimWorld::WorldFromObject(int frame_index) const {
  // On a turntable the object stays as it was put down for frame 0 and turns with the platter.
  if (rig_.turntable && frame_index != 0)
    return rig_.turntable->MotionAtStep(frame_index * rig_.turntable->steps_per_frame) * WorldFromObject(0);
  std::mt19937 random(seed_ * 7919u + static_cast<unsigned>(frame_index));
  std::uniform_real_distribution<double> jitter(-1.0, 1.0);
  // Frames 0-4 upright, 5-7 flipped over, and so on; turned by about 47 degrees each time.
  const bool flipped = frame_index % 8 >= 5;
  const double yaw_deg = frame_index == 0 ? 0.0 : frame_index * 47.0 + 6.0 * jitter(random);
  const double tilt_deg = frame_index == 0 ? 0.0 : 6.0 * jitter(random);
  const double tilt_axis = M_PI * jitter(random);
  Eigen::Matrix3d rotation = Eigen::AngleAxisd(yaw_deg * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  rotation = Eigen::AngleAxisd(tilt_deg * M_PI / 180,
                               Eigen::Vector3d(std::cos(tilt_axis), std::sin(tilt_axis), 0)) * rotation;
  if (flipped) rotation = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()) * rotation;

  // Rest the lowest point on the support's top (z = 0), centred over it.
  double lowest = 1e300;
  Eigen::Vector3d low = Eigen::Vector3d::Constant(1e300), high = -low;
  for (const auto& v : object_.vertices_mm) {
    const Eigen::Vector3d p = rotation * v.cast<double>();
    lowest = std::min(lowest, p.z());
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = rotation;
  const Eigen::Vector2d center_xy = 0.5 * (low + high).head<2>();
  pose.translation() << rig_.camera.look_at_mm[0] - center_xy.x() + 3.0 * jitter(random),
      rig_.camera.look_at_mm[1] - center_xy.y() + 3.0 * jitter(random), -lowest;
  return pose;
}

core::TriangleMesh SimWorld::ObjectInWorld(int frame_index) const {
  const Eigen::Isometry3f pose = WorldFromObject(frame_index).cast<float>();
  core::TriangleMesh moved = object_;
  for (auto& v : moved.vertices_mm) v = pose * v;
  return moved;
}

void SimWorld::RebuildScene() {
  auto scene = std::make_unique<RayScene>();
  const int object_surface = scene->AddMesh(ObjectInWorld(frame_));
  if (!object_gloss_.empty()) scene->SetVertexGloss(object_surface, object_gloss_);
  if (support_) scene->AddMesh(rig_.turntable ? SupportInWorld(frame_) : *support_);
  scene->Commit();
  renderer_->PrepareView(*scene);
  scene_ = std::move(scene);
}

void SimWorld::SetObjectGloss(std::vector<Gloss> per_vertex) {
  std::lock_guard lock(mutex_);
  if (per_vertex.empty() && object_gloss_.empty()) return;  // matt stays matt: no new view
  if (!per_vertex.empty() && per_vertex.size() != object_.vertices_mm.size())
    throw core::InputError("simulator: " + std::to_string(per_vertex.size()) + " gloss values for an object of " +
                           std::to_string(object_.vertices_mm.size()) + " vertices");
  object_gloss_ = std::move(per_vertex);
  RebuildScene();
}

void SimWorld::PlaceObjectForFrame(int frame_index) {
  std::lock_guard lock(mutex_);
  if (frame_index == frame_ && scene_) return;
  frame_ = frame_index;
  RebuildScene();
}

int SimWorld::current_frame() const { std::lock_guard lock(mutex_); return frame_; }
void SimWorld::SetLaserOn(bool on) { std::lock_guard lock(mutex_); laser_on_ = on; }
bool SimWorld::laser_on() const { std::lock_guard lock(mutex_); return laser_on_; }
void SimWorld::SetFilterClosed(bool closed) { std::lock_guard lock(mutex_); filter_closed_ = closed; }
bool SimWorld::filter_closed() const { std::lock_guard lock(mutex_); return filter_closed_; }
void SimWorld::SetLaserStep(int step) { std::lock_guard lock(mutex_); laser_step_ = step; }
int SimWorld::laser_step() const { std::lock_guard lock(mutex_); return laser_step_; }
core::PixelFormat SimWorld::pixel_format() const { return renderer_->Format(); }

core::Image8 SimWorld::TakePicture(double exposure_us) {
  std::lock_guard lock(mutex_);
  Lighting lighting;
  lighting.laser_on = laser_on_;
  lighting.laser_step = laser_step_;
  lighting.filter_closed = filter_closed_;
  lighting.exposure_scale = exposure_us / rig_.camera.exposure_us;
  const std::uint64_t index = (std::uint64_t(seed_) << 40) + pictures_taken_++;
  if (chart_) return chart_renderer_->Render(*chart_, lighting, index);
  if (showing_target_) return target_renderer_->Render(lighting, index);
  return renderer_->Render(lighting, index);
}

void SimWorld::ShowTarget(const std::optional<TargetPlacement>& placement) {
  std::lock_guard lock(mutex_);
  showing_target_ = placement.has_value();
  target_home_ = placement;
  if (!placement) return;
  if (!target_renderer_) target_renderer_ = std::make_unique<TargetRenderer>(rig_, truth_);
  target_renderer_->PrepareView(OnPlatter(*placement));
}

TargetPlacement SimWorld::OnPlatter(const TargetPlacement& placement) const {
  if (!rig_.turntable) return placement;
  TargetPlacement turned = placement;
  turned.world_from_target = rig_.turntable->MotionAtStep(turntable_step_) * placement.world_from_target;
  return turned;
}

void SimWorld::SetTurntableStep(int step) {
  std::lock_guard lock(mutex_);
  turntable_step_ = step;
  if (showing_target_ && target_home_) target_renderer_->PrepareView(OnPlatter(*target_home_));
}

int SimWorld::turntable_step() const { std::lock_guard lock(mutex_); return turntable_step_; }

core::TriangleMesh SimWorld::SupportInWorld(int frame_index) const {
  core::TriangleMesh moved = *support_;
  if (!rig_.turntable) return moved;
  const Eigen::Isometry3f motion = rig_.turntable->MotionAtStep(frame_index * rig_.turntable->steps_per_frame).cast<float>();
  for (auto& v : moved.vertices_mm) v = motion * v;
  return moved;
}

void SimWorld::ShowColorChart(const std::optional<ColorChartPlacement>& placement) {
  std::lock_guard lock(mutex_);
  chart_ = placement;
  if (placement && !chart_renderer_) chart_renderer_ = std::make_unique<ColorChartRenderer>(rig_, truth_);
}

bool SimWorld::showing_color_chart() const { std::lock_guard lock(mutex_); return chart_.has_value(); }

bool SimWorld::showing_target() const { std::lock_guard lock(mutex_); return showing_target_; }

const TargetRenderer* SimWorld::target_renderer() const {
  std::lock_guard lock(mutex_);
  return showing_target_ ? target_renderer_.get() : nullptr;
}

void SimWorld::WriteGroundTruth(const std::string& directory, int frame_count) const {
  std::filesystem::create_directories(directory);
  core::WriteCalibration(directory + "/calibration.json", truth_);
  core::WritePlyMesh(directory + "/object.ply", object_);
  if (support_) core::WritePlyMesh(directory + "/support.ply", *support_);
  WriteSpeckleTruth(directory + "/speckle.json", rig_, truth_);
  if (rig_.turntable) WriteTurntableTruth(directory + "/turntable.json", *rig_.turntable, frame_count);
  if (IsBuiltinArtifact(rig_.object)) WriteArtifactTruth(directory + "/artifact.json", BuiltinArtifactTruth(rig_.object));
  nlohmann::json frames = nlohmann::json::array();
  const Eigen::Isometry3d world_from_object_0 = WorldFromObject(0);
  for (int i = 0; i < frame_count; ++i) {
    const Eigen::Isometry3d world_from_object = WorldFromObject(i);
    // A frame's points are in world coordinates; the model frame is frame 0's.
    const Eigen::Isometry3d model_from_frame = world_from_object_0 * world_from_object.inverse();
    frames.push_back({{"world_from_object", MatrixJson(world_from_object.matrix())},
                      {"model_from_frame", MatrixJson(model_from_frame.matrix())}});
  }
  core::WriteFileAtomically(directory + "/poses.json", nlohmann::json{{"frames", frames}}.dump(2) + "\n");
}

core::TriangleMesh LoadObjectMesh(const std::string& path) {
  core::TriangleMesh mesh = core::ReadMesh(path);
  if (mesh.faces.empty()) throw core::InputError(path + ": the object has no faces (the simulator needs a surface)");
  Eigen::Vector3f low = mesh.vertices_mm.front(), high = low;
  for (const auto& v : mesh.vertices_mm) {
    if (!v.allFinite()) throw core::InputError(path + ": the object has a vertex that is not a finite number");
    low = low.cwiseMin(v);
    high = high.cwiseMax(v);
  }
  const float size = (high - low).maxCoeff();
  if (size < 5 || size > 170)
    throw core::InputError(path + ": the object is " + std::to_string(size) +
                           " mm across; the simulated rig's field takes objects from 5 to 170 mm (units are mm)");
  return mesh;
}

}  // namespace colorscan::hw::sim
