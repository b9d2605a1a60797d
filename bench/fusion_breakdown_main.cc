// colorscan-fusion-breakdown: where a merged model's surface error comes from (docs/merging.md,
// "Speckle"). Fuses a merged simulated project's frames (support removed as the merge does) at
// the merge's poses and at the true ones, then breaks the model's distances to the true object
// down by how many frames fed each point, by the best view's incidence angle and by height
// above the support. Evaluation only; run after `colorscan-cli merge PROJECT`.
// Usage: colorscan-fusion-breakdown PROJECT GROUND_TRUTH_DIR [VOXEL_MM [RADIUS_MM (0: no projection)]]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <functional>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "app/evaluation/ground_truth.h"
#include "app/merge/merge_accuracy.h"
#include "core/fusion/cloud_fusion.h"
#include "core/io/atomic_file.h"
#include "core/io/ply.h"
#include "core/registration/cloud_geometry.h"
#include "core/registration/frame_registration.h"

namespace {

using namespace colorscan;

struct Bin {
  std::string name;
  double sum_sq = 0;
  std::size_t n = 0;
};

void PrintBins(const char* title, const std::vector<Bin>& bins) {
  std::printf("  by %s:\n", title);
  for (const Bin& b : bins)
    if (b.n > 0) std::printf("    %-14s points %8zu rms %.4f mm\n", b.name.c_str(), b.n, std::sqrt(b.sum_sq / b.n));
}

struct Project {
  std::vector<core::PointCloud> objects;  // support removed, frame coordinates
  std::vector<Eigen::Isometry3d> estimated;
};

Project ReadProject(const std::string& dir) {
  const nlohmann::json reg = nlohmann::json::parse(core::ReadWholeFile(dir + "/registration.json"));
  Project p;
  std::vector<core::PointCloud> frames;
  for (const auto& f : reg["frames"]) {
    Eigen::Matrix4d m;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) m(r, c) = f["model_from_frame"][r][c].get<double>();
    p.estimated.emplace_back(m);
    frames.push_back(core::ReadPly(dir + "/" + f["file"].get<std::string>()));
  }
  p.objects = core::ObjectPoints(frames, {});
  return p;
}

// The model's distances to the object, overall and per bin.
void Report(const char* title, const core::CloudFusionResult& fused, const std::vector<Eigen::Vector3f>& cameras,
            const app::GroundTruth& truth) {
  const core::TriangleMesh object = app::ObjectInModel(truth);
  const core::MeshDistance distance(object);
  const core::SurfaceAccuracy all = core::MeasureSurfaceAccuracy(fused.cloud, object);
  std::printf("%s: %zu points, surface rms %.4f mm, p95 %.4f mm, color rmse %.2f\n", title, fused.cloud.size(),
              all.surface_rms_mm, all.surface_p95_mm, all.color_rmse);
  std::vector<Bin> by_frames = {{"1 frame"}, {"2 frames"}, {"3 frames"}, {"4-5 frames"}, {"6+ frames"}};
  std::vector<Bin> by_angle = {{"0-30 deg"}, {"30-50 deg"}, {"50-65 deg"}, {"65-75 deg"}, {"75-90 deg"}};
  std::vector<Bin> by_distance = {{"< 0.05 mm"}, {"0.05-0.1"}, {"0.1-0.2"}, {"0.2-0.5"}, {">= 0.5"}};
  std::vector<Bin> by_height = {{"z < 2 mm"}, {"z 2-5 mm"}, {"z >= 5 mm"}};
  for (std::size_t i = 0; i < fused.cloud.size(); ++i) {
    const Eigen::Vector3f p = fused.cloud.positions_mm[i];
    const double d = distance.Closest(p).distance_mm, d2 = d * d;
    const int k = fused.frames_per_point[i];
    Bin& f = by_frames[k <= 3 ? k - 1 : k <= 5 ? 3 : 4];
    f.sum_sq += d2, ++f.n;
    float best_cos = 0;
    for (const auto& c : cameras) best_cos = std::max(best_cos, std::abs(fused.cloud.normals[i].dot((c - p).normalized())));
    const double angle_deg = std::acos(std::min(1.0f, best_cos)) * 180 / M_PI;
    Bin& a = by_angle[angle_deg < 30 ? 0 : angle_deg < 50 ? 1 : angle_deg < 65 ? 2 : angle_deg < 75 ? 3 : 4];
    a.sum_sq += d2, ++a.n;
    Bin& s = by_distance[d < 0.05 ? 0 : d < 0.1 ? 1 : d < 0.2 ? 2 : d < 0.5 ? 3 : 4];
    s.sum_sq += d2, ++s.n;
    Bin& h = by_height[p.z() < 2 ? 0 : p.z() < 5 ? 1 : 2];
    h.sum_sq += d2, ++h.n;
  }
  PrintBins("frames that fed the point", by_frames);
  PrintBins("best view's incidence angle", by_angle);
  PrintBins("distance", by_distance);
  PrintBins("height above frame 0's support", by_height);
}

// How a frame's residuals correlate with its neighbours' along the laser steps and the rows:
// noise that is independent per point averages out in the fit, a stripe per step does not.
void FrameCorrelations(const core::PointCloud& frame, const Eigen::Isometry3d& model_from_frame,
                       const Eigen::Vector3d& camera_mm, const app::GroundTruth& truth) {
  if (!frame.has_organized_index()) return;
  const core::TriangleMesh object = app::ObjectInModel(truth);  // MeshDistance keeps a reference
  const core::MeshDistance distance(object);
  std::map<std::pair<int, int>, double> signed_at;
  const Eigen::Vector3f camera = (model_from_frame * camera_mm).cast<float>();
  for (std::size_t i = 0; i < frame.size(); ++i) {
    const Eigen::Vector3f p = (model_from_frame * frame.positions_mm[i].cast<double>()).cast<float>();
    const core::ClosestPoint c = distance.Closest(p);
    const double sign = (p - c.point_mm).dot(camera - p) > 0 ? 1.0 : -1.0;  // + toward the camera
    signed_at[{frame.step[i], frame.row[i]}] = sign * c.distance_mm;
  }
  double mean = 0, sq = 0;
  for (const auto& [key, r] : signed_at) mean += r, sq += r * r;
  mean /= signed_at.size();
  const double variance = sq / signed_at.size() - mean * mean;
  std::printf("frame 0 signed residuals: mean %.4f mm, sd %.4f mm\n", mean, std::sqrt(variance));
  std::vector<Eigen::Vector3f> moved;
  for (const auto& p : frame.positions_mm) moved.push_back((model_from_frame * p.cast<double>()).cast<float>());
  for (const float r : {0.3f, 0.5f, 0.8f, 1.2f}) {
    core::SurfaceProjectionOptions o;
    o.radius_mm = r;
    core::PointCloud projected;
    projected.positions_mm = core::ProjectOntoLocalSurface(moved, core::PointTree(moved), {}, o).positions_mm;
    o.robust_iterations = 0;
    core::PointCloud plain;
    plain.positions_mm = core::ProjectOntoLocalSurface(moved, core::PointTree(moved), {}, o).positions_mm;
    std::printf("frame 0 projected onto its own plane fits, radius %.1f mm: rms %.4f mm (no Tukey: %.4f mm)\n", r,
                core::MeasureSurfaceAccuracy(projected, object).surface_rms_mm, core::MeasureSurfaceAccuracy(plain, object).surface_rms_mm);
  }
  for (const auto& [ds, dr] : std::vector<std::pair<int, int>>{{1, 0}, {2, 0}, {3, 0}, {4, 0}, {6, 0}, {8, 0}, {0, 1}, {0, 2}, {0, 4}, {0, 8}}) {
    double sum = 0;
    std::size_t n = 0;
    for (const auto& [key, r] : signed_at) {
      const auto other = signed_at.find({key.first + ds, key.second + dr});
      if (other != signed_at.end()) sum += (r - mean) * (other->second - mean), ++n;
    }
    if (n > 0) std::printf("  correlation at %d steps, %d rows: %.3f (%zu pairs)\n", ds, dr, sum / n / variance, n);
  }
}

core::CloudFusionResult Fuse(const Project& p, const std::vector<Eigen::Isometry3d>& poses, const Eigen::Vector3d& camera,
                             const core::CloudFusionOptions& options) {
  std::vector<core::FusionFrame> frames;
  for (std::size_t f = 0; f < p.objects.size(); ++f) frames.push_back({&p.objects[f], poses[f], camera});
  return core::FuseClouds(frames, options);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3 || argc > 5) {
    std::fprintf(stderr, "usage: colorscan-fusion-breakdown PROJECT GROUND_TRUTH_DIR [VOXEL_MM [RADIUS_MM]]\n");
    return 2;
  }
  try {
    const app::GroundTruth truth = app::ReadGroundTruth(argv[2]);
    const Project project = ReadProject(argv[1]);
    core::CloudFusionOptions options;
    if (argc >= 4) options.voxel_mm = std::strtof(argv[3], nullptr);
    if (argc >= 5) options.surface.radius_mm = std::strtof(argv[4], nullptr);
    options.project_onto_surface = options.surface.radius_mm > 0;
    if (!options.project_onto_surface) options.surface.radius_mm = 1;
    const Eigen::Vector3d camera = truth.calibration.camera_from_world.inverse().translation();
    const core::TriangleMesh object = app::ObjectInModel(truth);
    for (std::size_t f = 0; f < project.objects.size(); ++f) {
      const core::PointCloud moved = core::Transformed(project.objects[f], truth.model_from_frame[f]);
      const core::SurfaceAccuracy a = core::MeasureSurfaceAccuracy(moved, object);
      std::printf("frame %2zu alone (true pose, support removed): %zu points, rms %.4f mm, p95 %.4f mm\n", f,
                  moved.size(), a.surface_rms_mm, a.surface_p95_mm);
    }
    FrameCorrelations(project.objects[0], truth.model_from_frame[0], camera, truth);
    for (const auto* poses : {&project.estimated, &truth.model_from_frame}) {
      std::vector<Eigen::Vector3f> cameras;
      for (const auto& t : *poses) cameras.push_back((t * camera).cast<float>());
      const auto start = std::chrono::steady_clock::now();
      const std::clock_t cpu_start = std::clock();
      const core::CloudFusionResult fused = Fuse(project, *poses, camera, options);
      std::printf("fusion %.2f s wall, %.2f s CPU\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
                  double(std::clock() - cpu_start) / CLOCKS_PER_SEC);
      Report(poses == &project.estimated ? "fused at the merge's poses" : "fused at the true poses", fused, cameras, truth);
    }
    return 0;
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "colorscan-fusion-breakdown: %s\n", ex.what());
    return 1;
  }
}
