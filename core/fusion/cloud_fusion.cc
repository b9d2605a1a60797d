#include "core/fusion/cloud_fusion.h"

#include <cmath>
#include <unordered_map>

#include "core/common/errors.h"
#include "core/registration/cloud_geometry.h"
#include "core/registration/point_tree.h"

namespace colorscan::core {
namespace {

std::uint64_t VoxelKey(const Eigen::Vector3f& p, float inverse_voxel) {
  auto cell = [&](float v) { return std::uint64_t(std::int64_t(std::floor(v * inverse_voxel)) + (1 << 20)) & 0x1FFFFF; };
  return (cell(p.x()) << 42) | (cell(p.y()) << 21) | cell(p.z());
}

// Every input point's voxel (index into the fused cloud), and the fused positions.
std::vector<std::vector<std::int32_t>> AssignVoxels(const std::vector<FusionFrame>& frames, float voxel_mm,
                                                    std::vector<Eigen::Vector3f>* positions) {
  std::unordered_map<std::uint64_t, std::int32_t> slot;
  std::vector<Eigen::Vector3d> sums;
  std::vector<int> counts;
  std::vector<std::vector<std::int32_t>> voxel_of(frames.size());
  const float inverse = 1.0f / voxel_mm;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const Eigen::Isometry3f t = frames[f].model_from_frame.cast<float>();
    voxel_of[f].resize(frames[f].points->size());
    for (std::size_t i = 0; i < frames[f].points->size(); ++i) {
      const Eigen::Vector3f p = t * frames[f].points->positions_mm[i];
      const auto [it, added] = slot.try_emplace(VoxelKey(p, inverse), std::int32_t(sums.size()));
      if (added) sums.push_back(Eigen::Vector3d::Zero()), counts.push_back(0);
      sums[it->second] += p.cast<double>();
      ++counts[it->second];
      voxel_of[f][i] = it->second;
    }
  }
  positions->resize(sums.size());
  for (std::size_t v = 0; v < sums.size(); ++v) (*positions)[v] = (sums[v] / counts[v]).cast<float>();
  return voxel_of;
}

// How many frames have a point in each voxel.
std::vector<std::uint16_t> FramesPerVoxel(const std::vector<std::vector<std::int32_t>>& voxel_of, std::size_t voxels) {
  std::vector<std::uint16_t> count(voxels, 0);
  std::vector<std::int32_t> last_frame(voxels, -1);
  for (std::size_t f = 0; f < voxel_of.size(); ++f)
    for (const auto v : voxel_of[f])
      if (last_frame[v] != std::int32_t(f)) last_frame[v] = std::int32_t(f), ++count[v];
  return count;
}

// Every frame's points in the model frame, in one tree.
PointTree AllPointsInModel(const std::vector<FusionFrame>& frames) {
  std::vector<Eigen::Vector3f> all;
  std::size_t total = 0;
  for (const auto& f : frames) total += f.points->size();
  all.reserve(total);
  for (const auto& f : frames) {
    const Eigen::Isometry3f t = f.model_from_frame.cast<float>();
    for (const auto& p : f.points->positions_mm) all.push_back(t * p);
  }
  return PointTree(std::move(all));
}

Eigen::Vector3d LogColor(const Rgb8& c) {
  return Eigen::Vector3d(std::log(c[0] + 1.0), std::log(c[1] + 1.0), std::log(c[2] + 1.0));
}

// Per-frame log gains g_f minimising sum over (frame, voxel) of (log c_fv + g_f - m_v)^2, by
// alternating the voxel means m_v and the gains, with g_0 = 0.
std::vector<Eigen::Vector3d> SolveGains(const std::vector<FusionFrame>& frames,
                                        const std::vector<std::vector<std::int32_t>>& voxel_of, std::size_t voxels,
                                        int iterations) {
  const std::size_t n = frames.size();
  // Each frame's mean log color per voxel it saw.
  std::vector<std::vector<std::pair<std::int32_t, Eigen::Vector3d>>> seen(n);
  std::vector<Eigen::Vector3d> sum(voxels);
  std::vector<int> count(voxels, 0);
  std::vector<int> frames_at(voxels, 0);
  for (std::size_t f = 0; f < n; ++f) {
    std::vector<std::int32_t> touched;
    for (std::size_t i = 0; i < voxel_of[f].size(); ++i) {
      const std::int32_t v = voxel_of[f][i];
      if (count[v] == 0) touched.push_back(v), sum[v].setZero();
      sum[v] += LogColor(frames[f].points->colors[i]);
      ++count[v];
    }
    for (const auto v : touched) {
      seen[f].emplace_back(v, sum[v] / count[v]);
      count[v] = 0;
      ++frames_at[v];
    }
  }
  std::vector<Eigen::Vector3d> gain(n, Eigen::Vector3d::Zero()), mean(voxels);
  for (int it = 0; it < iterations; ++it) {
    std::fill(mean.begin(), mean.end(), Eigen::Vector3d::Zero());
    for (std::size_t f = 0; f < n; ++f)
      for (const auto& [v, c] : seen[f]) mean[v] += (c + gain[f]) / frames_at[v];
    for (std::size_t f = 1; f < n; ++f) {
      Eigen::Vector3d s = Eigen::Vector3d::Zero();
      int shared = 0;
      for (const auto& [v, c] : seen[f])
        if (frames_at[v] > 1) s += mean[v] - c, ++shared;
      if (shared > 0) gain[f] = s / shared;
    }
  }
  std::vector<Eigen::Vector3d> out(n);
  for (std::size_t f = 0; f < n; ++f) out[f] = gain[f].array().exp();
  return out;
}

}  // namespace

std::string CloudFusionOptions::Validate() const {
  if (!(voxel_mm > 0.01f && voxel_mm < 50)) return "voxel_mm must be in (0.01, 50) mm";
  if (normal_neighbours < 5) return "normal_neighbours must be at least 5";
  if (gain_iterations < 1) return "gain_iterations must be at least 1";
  if (const std::string bad = surface.Validate(); !bad.empty()) return "surface: " + bad;
  return {};
}

CloudFusionResult FuseClouds(const std::vector<FusionFrame>& frames, const CloudFusionOptions& o) {
  if (const std::string bad = o.Validate(); !bad.empty()) throw InputError("fusion options: " + bad);
  CloudFusionResult result;
  bool colored = !frames.empty();
  for (const auto& f : frames) {
    result.input_points += f.points->size();
    colored = colored && f.points->has_colors();
  }
  const auto voxel_of = AssignVoxels(frames, o.voxel_mm, &result.cloud.positions_mm);
  const std::size_t voxels = result.cloud.size();
  result.frames_per_point = FramesPerVoxel(voxel_of, voxels);
  // The voxel averages only average what shares a cell; the fit averages over all frames'
  // points around each (surface_projection.h), which is what beats one frame's speckle.
  if (o.project_onto_surface && voxels > 0) {
    const PointTree all_points = AllPointsInModel(frames);
    result.cloud.positions_mm = ProjectOntoLocalSurface(result.cloud.positions_mm, all_points, {}, o.surface).positions_mm;
  }
  // Normals face the cameras that saw each voxel.
  std::vector<Eigen::Vector3f> toward_camera(voxels, Eigen::Vector3f::Zero());
  for (std::size_t f = 0; f < frames.size(); ++f) {
    if (!frames[f].camera_centre_mm) continue;
    const Eigen::Vector3f c = (frames[f].model_from_frame * *frames[f].camera_centre_mm).cast<float>();
    for (const auto v : voxel_of[f]) toward_camera[v] += (c - result.cloud.positions_mm[v]).normalized();
  }
  result.cloud.normals = toward_camera;  // a hint for the sign; EstimateNormals keeps it
  EstimateNormals(&result.cloud, {o.normal_neighbours, std::nullopt});
  result.gains.assign(frames.size(), Eigen::Vector3d::Ones());
  if (!colored) return result;
  if (o.compensate_exposure) result.gains = SolveGains(frames, voxel_of, voxels, o.gain_iterations);

  std::vector<Eigen::Vector3d> color(voxels, Eigen::Vector3d::Zero());
  std::vector<double> weight(voxels, 0.0);
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const PointCloud& pts = *frames[f].points;
    const Eigen::Isometry3f t = frames[f].model_from_frame.cast<float>();
    std::optional<Eigen::Vector3f> camera;
    if (frames[f].camera_centre_mm) camera = (frames[f].model_from_frame * *frames[f].camera_centre_mm).cast<float>();
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const std::int32_t v = voxel_of[f][i];
      double w = pts.has_quality() ? std::max(0.05f, pts.quality[i]) : 1.0;
      if (camera) {
        const Eigen::Vector3f p = t * pts.positions_mm[i];
        const double cos_angle = std::max(0.0f, result.cloud.normals[v].dot((*camera - p).normalized()));
        w *= cos_angle * cos_angle + 1e-3;
      }
      const Rgb8& c = pts.colors[i];
      color[v] += w * Eigen::Vector3d(c[0], c[1], c[2]).cwiseProduct(result.gains[f]);
      weight[v] += w;
    }
  }
  result.cloud.colors.resize(voxels);
  for (std::size_t v = 0; v < voxels; ++v) {
    const Eigen::Vector3d c = weight[v] > 0 ? Eigen::Vector3d(color[v] / weight[v]) : Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) result.cloud.colors[v][k] = std::uint8_t(std::clamp(std::lround(c(k)), 0L, 255L));
  }
  return result;
}

}  // namespace colorscan::core
