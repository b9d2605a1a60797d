#include "app/merge/merge_job.h"

#include <chrono>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "app/merge/turntable_project_seed.h"
#include "app/project/project.h"
#include "core/log/session_log.h"
#include "core/calibration/calibration_file.h"
#include "core/common/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/ply.h"

namespace colorscan::app {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
double SecondsSince(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

nlohmann::json MatrixJson(const Eigen::Matrix4d& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({m(r, 0), m(r, 1), m(r, 2), m(r, 3)});
  return rows;
}

// The camera centre in world coordinates, when the project has a readable calibration.
std::optional<Eigen::Vector3d> CameraCentre(const std::string& project_dir, const ProjectManifest& manifest) {
  const std::string path = project_dir + "/" + manifest.calibration_file;
  if (manifest.calibration_file.empty() || !fs::exists(path)) return std::nullopt;
  const core::Calibration calibration = core::ReadCalibration(path);
  return calibration.camera_from_world.inverse().translation();
}

void CheckPlaceByHand(const std::vector<int>& place_by_hand, std::size_t frames) {
  for (const int f : place_by_hand)
    if (f <= 0 || std::size_t(f) >= frames)
      throw core::InputError("merge: place_by_hand: frame " + std::to_string(f) + " is not one of frames 1.." +
                             std::to_string(frames - 1) + " of the merge (frame 0 defines the model frame)");
}

// Frames the user asked to place by hand lose their automatic pose (see MergeOptions).
void LeaveForPlacingByHand(const std::vector<int>& place_by_hand, MergeResult* result) {
  core::FrameRegistrationResult& r = result->registration;
  std::string names;
  for (const int f : place_by_hand) {
    r.registered[std::size_t(f)] = false;
    r.model_from_frame[std::size_t(f)] = Eigen::Isometry3d::Identity();
    names += (names.empty() ? "" : ", ") + result->frame_files[std::size_t(f)];
  }
  if (names.empty()) return;
  r.message += (r.message.empty() ? "" : "; ") + ("left to be placed by hand: " + names);
}

}  // namespace

void WriteRegistrationJson(const std::string& path, const MergeResult& r) {
  nlohmann::json frames = nlohmann::json::array();
  for (std::size_t f = 0; f < r.frame_files.size(); ++f)
    frames.push_back({{"file", r.frame_files[f]},
                      {"registered", bool(r.registration.registered[f])},
                      {"model_from_frame", MatrixJson(r.registration.model_from_frame[f].matrix())},
                      {"rms_mm", r.registration.rms_mm[f]},
                      {"object_points", r.registration.object_points[f]}});
  nlohmann::json pairs = nlohmann::json::array();
  for (const auto& p : r.registration.pairs)
    if (p.fitness > 0)
      pairs.push_back({{"target", p.i}, {"source", p.j}, {"accepted", p.accepted}, {"fitness", p.fitness}, {"rms_mm", p.rms_mm},
                       {"color_rms", p.color_rms}, {"color_agreement", p.color_agreement}, {"kept", p.kept},
                       {"color_agreement_limit", p.color_agreement_limit}, {"rms_limit_mm", p.rms_limit_mm},
                       {"target_from_source", MatrixJson(p.target_from_source.matrix())}});
  nlohmann::json root = {{"format", "colorscan-registration"}, {"version", 1}, {"frames", frames}, {"pairs", pairs},
                         {"edges_kept", r.registration.graph.edges_kept},
                         {"edges_dropped", r.registration.graph.edges_dropped}};
  if (r.registration.support.plane) {
    const Eigen::Vector4d& p = *r.registration.support.plane;
    root["support_plane"] = {p.x(), p.y(), p.z(), p.w()};
  }
  if (!r.registration.message.empty()) root["message"] = r.registration.message;
  if (!r.registration.turntable_warning.empty()) root["turntable_warning"] = r.registration.turntable_warning;
  int seeded = 0;
  for (const auto& p : r.registration.pairs) seeded += p.seeded;
  if (seeded > 0) root["turntable_seeded_pairs"] = seeded;
  core::WriteFileAtomically(path, root.dump(2) + "\n");
}

core::CloudFusionResult FuseRegistered(const MergeResult& result, const core::CloudFusionOptions& fusion) {
  std::vector<core::FusionFrame> fusion_frames;
  for (std::size_t f = 0; f < result.frame_files.size(); ++f)
    if (result.registration.registered[f])
      fusion_frames.push_back({&result.registration.objects[f], result.registration.model_from_frame[f], result.camera_centre_mm});
  return core::FuseClouds(fusion_frames, fusion);
}

MergeResult RunMerge(const MergeOptions& options, core::Progress& progress) {
  if (const std::string bad = options.registration.Validate(); !bad.empty())
    throw core::InputError("merge: registration options: " + bad);
  if (const std::string bad = options.fusion.Validate(); !bad.empty()) throw core::InputError("merge: fusion options: " + bad);
  if (const std::string bad = options.mesh.Validate(); !bad.empty()) throw core::InputError("merge: mesh options: " + bad);
  if (const std::string bad = options.mesh_cleanup.Validate(); !bad.empty()) throw core::InputError("merge: " + bad);
  const ProjectManifest manifest = ReadManifest(options.project_dir);
  if (manifest.frames.empty()) throw core::InputError(options.project_dir + "/project.json: frames: the project has no frames to merge");
  MergeResult result;
  result.model_path = options.model_path.empty() ? options.project_dir + "/model.ply" : options.model_path;
  result.registration_path = options.project_dir + "/registration.json";
  std::vector<FrameRecord> records;
  for (const int index : options.frames) {
    if (index < 0 || std::size_t(index) >= manifest.frames.size())
      throw core::InputError("merge: frame " + std::to_string(index) + " is not in " + options.project_dir +
                             "/project.json (it has " + std::to_string(manifest.frames.size()) + " frames)");
    records.push_back(manifest.frames[std::size_t(index)]);
  }
  if (options.frames.empty()) records = manifest.frames;
  CheckPlaceByHand(options.place_by_hand, records.size());
  std::vector<core::PointCloud> frames;
  for (const FrameRecord& record : records) {
    progress.Report("reading frames", frames.size(), records.size());
    frames.push_back(core::ReadPly(options.project_dir + "/" + record.file));
    if (frames.back().empty()) throw core::InputError(options.project_dir + "/" + record.file + ": the frame has no points");
    result.frame_files.push_back(record.file);
    result.input_points += frames.back().size();
  }
  const std::optional<Eigen::Vector3d> camera = CameraCentre(options.project_dir, manifest);

  core::FrameRegistrationOptions registration = options.registration;
  if (camera) registration.viewpoint_mm = camera->cast<float>();
  if (options.use_turntable && !manifest.calibration_file.empty())
    registration.turntable = TurntableSeedOfProject(options.project_dir + "/" + manifest.calibration_file, records);
  const auto register_start = Clock::now();
  result.registration = core::RegisterFrames(frames, result.frame_files, registration, progress);
  result.seconds_register = SecondsSince(register_start);
  if (!result.registration.turntable_warning.empty()) core::log::Warn("merge: " + result.registration.turntable_warning);
  if (result.registration.cancelled) return result.cancelled = true, result;
  result.camera_centre_mm = camera;
  LeaveForPlacingByHand(options.place_by_hand, &result);
  frames.clear();  // the support-free copies in the registration result are what fusion needs
  WriteRegistrationJson(result.registration_path, result);
  if (options.on_registered) options.on_registered(result);

  const auto fuse_start = Clock::now();
  progress.Report("fusing the model", 0, 1);
  const core::CloudFusionResult fused = FuseRegistered(result, options.fusion);
  core::WritePly(result.model_path, fused.cloud);
  result.model_points = fused.cloud.size();
  result.seconds_fuse = SecondsSince(fuse_start);
  progress.Report("fusing the model", 1, 1);
  if (!options.mesh_path.empty()) {
    const auto mesh_start = Clock::now();
    progress.Report("meshing (volumetric integration)", 0, 1);
    core::TriangleMesh mesh = core::IntegrateAndExtract(fused.cloud, options.mesh);
    result.mesh_report = core::CleanUpMesh(&mesh, options.mesh_cleanup);
    core::WritePlyMesh(options.mesh_path, mesh);
    result.mesh_path = options.mesh_path;
    result.mesh_faces = mesh.faces.size();
    result.seconds_mesh = SecondsSince(mesh_start);
    progress.Report("meshing (volumetric integration)", 1, 1);
  }
  if (!result.registration.message.empty() && !options.allow_unregistered)
    throw core::RuntimeError("merge: " + result.registration.message + "; wrote " + result.registration_path +
                             " and the model of the registered frames to " + result.model_path);
  return result;
}

}  // namespace colorscan::app
