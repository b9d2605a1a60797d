#include "app/merge/merge_accuracy.h"

#include <cmath>

#include "core/registration/point_tree.h"
#include "core/registration/pose_graph.h"

namespace colorscan::app {
namespace {

// Points spread over every triangle about sample_mm apart (barycentric grid).
std::vector<Eigen::Vector3f> SampleSurface(const core::TriangleMesh& mesh, float sample_mm) {
  std::vector<Eigen::Vector3f> samples;
  for (const auto& f : mesh.faces) {
    const Eigen::Vector3f a = mesh.vertices_mm[f[0]], b = mesh.vertices_mm[f[1]], c = mesh.vertices_mm[f[2]];
    const float longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const int n = std::max(1, int(std::ceil(longest / sample_mm)));
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) {
        if ((i == 0 && j == 0) || (i == n && j == 0) || (i == 0 && j == n)) continue;  // vertices: shared, once below
        samples.push_back(a + (b - a) * (float(i) / n) + (c - a) * (float(j) / n));
      }
  }
  samples.insert(samples.end(), mesh.vertices_mm.begin(), mesh.vertices_mm.end());
  return samples;
}

}  // namespace

std::vector<Eigen::Vector3f> SampleMeshSurface(const core::TriangleMesh& mesh, float sample_mm) { return SampleSurface(mesh, sample_mm); }

PoseErrors MeasurePoseErrors(const std::vector<Eigen::Isometry3d>& model_from_frame, const std::vector<bool>& registered,
                             const GroundTruth& truth) {
  PoseErrors e;
  // The object's centre in the model frame (the object mesh is centred on its origin).
  const Eigen::Vector3d centre = truth.world_from_object.at(0).translation();
  for (std::size_t f = 0; f < model_from_frame.size() && f < truth.model_from_frame.size(); ++f) {
    if (!registered[f]) {
      e.rotation_deg.push_back(NAN), e.translation_mm.push_back(NAN);
      continue;
    }
    // The residual motion in the model frame; its translation measured at the centre.
    const Eigen::Isometry3d error = model_from_frame[f] * truth.model_from_frame[f].inverse();
    e.rotation_deg.push_back(core::RotationAngleDeg(error));
    e.translation_mm.push_back(core::TranslationAtMm(error, centre));
    e.max_rotation_deg = std::max(e.max_rotation_deg, e.rotation_deg.back());
    e.max_translation_mm = std::max(e.max_translation_mm, e.translation_mm.back());
  }
  return e;
}

core::TriangleMesh ObjectInModel(const GroundTruth& truth) {
  core::TriangleMesh mesh = truth.object;
  const Eigen::Isometry3f pose = truth.world_from_object.at(0).cast<float>();
  for (auto& v : mesh.vertices_mm) v = pose * v;
  return mesh;
}

std::vector<core::PointTree> FrameTreesAtTruePoses(const std::vector<core::PointCloud>& frames, const GroundTruth& truth) {
  std::vector<core::PointTree> trees;
  for (std::size_t f = 0; f < frames.size() && f < truth.model_from_frame.size(); ++f) {
    std::vector<Eigen::Vector3f> moved = frames[f].positions_mm;
    const Eigen::Isometry3f t = truth.model_from_frame[f].cast<float>();
    for (auto& p : moved) p = t * p;
    trees.emplace_back(std::move(moved));
  }
  return trees;
}

double MeasureCoverage(const core::PointCloud& model, const std::vector<core::PointCloud>& frames,
                       const GroundTruth& truth, const CoverageOptions& o) {
  const std::vector<Eigen::Vector3f> samples = SampleSurface(ObjectInModel(truth), o.sample_mm);
  const std::vector<core::PointTree> frame_trees = FrameTreesAtTruePoses(frames, truth);
  const core::PointTree model_tree(model.positions_mm);
  std::size_t seen = 0, covered = 0;
#pragma omp parallel for reduction(+ : seen, covered) schedule(static)
  for (std::int64_t s = 0; s < std::int64_t(samples.size()); ++s) {
    bool is_seen = false;
    for (const auto& tree : frame_trees) {
      float d2 = 0;
      if (tree.Nearest(samples[s], &d2) >= 0 && d2 < o.seen_mm * o.seen_mm) { is_seen = true; break; }
    }
    if (!is_seen) continue;
    ++seen;
    float d2 = 0;
    covered += model_tree.Nearest(samples[s], &d2) >= 0 && d2 < o.covered_mm * o.covered_mm;
  }
  return seen ? double(covered) / double(seen) : 0.0;
}

}  // namespace colorscan::app
