#include "core/registration/features.h"

#include <algorithm>
#include <cmath>

#include "core/registration/cloud_geometry.h"
#include "core/registration/point_tree.h"

namespace colorscan::core {
namespace {

using Histogram = Eigen::Matrix<float, kFpfhBins, 1>;

int Bin(float value, float low, float high, int bins) {
  const int b = int((value - low) / (high - low) * float(bins));
  return std::clamp(b, 0, bins - 1);
}

// The three Darboux-frame angles of the pair (p, q) (Rusu 2009, Eq. 1), ordered so that the
// pair gives the same angles whichever point comes first.
void AddPairAngles(const Eigen::Vector3f& p, const Eigen::Vector3f& np, const Eigen::Vector3f& q,
                   const Eigen::Vector3f& nq, Histogram* h) {
  Eigen::Vector3f d = q - p;
  const float length = d.norm();
  if (length <= 0) return;
  d /= length;
  Eigen::Vector3f u = np, n2 = nq;
  if (std::abs(np.dot(d)) < std::abs(nq.dot(d))) {  // the source is the point whose normal is closer to the line
    u = nq, n2 = np, d = -d;
  }
  Eigen::Vector3f v = d.cross(u);
  const float v_norm = v.norm();
  if (v_norm < 1e-6f) return;
  v /= v_norm;
  const Eigen::Vector3f w = u.cross(v);
  const float alpha = v.dot(n2), phi = u.dot(d), theta = std::atan2(w.dot(n2), u.dot(n2));
  (*h)(Bin(alpha, -1, 1, 11)) += 1;
  (*h)(11 + Bin(phi, -1, 1, 11)) += 1;
  (*h)(22 + Bin(theta, -float(M_PI), float(M_PI), 11)) += 1;
}

void NormalizeBlocks(Histogram* h) {
  for (int b = 0; b < 3; ++b) {
    const float sum = h->segment<11>(11 * b).sum();
    if (sum > 0) h->segment<11>(11 * b) /= sum;
  }
}

Eigen::VectorXf ColorHistogram(const PointCloud& cloud, const std::vector<std::int32_t>& near) {
  Eigen::VectorXf h = Eigen::VectorXf::Zero(kChromaBins + kLumaBins);
  float mean_luma = 0;
  for (const auto j : near) mean_luma += Luminance(cloud.colors[j]);
  mean_luma /= float(std::max<std::size_t>(near.size(), 1));
  for (const auto j : near) {
    const Rgb8& c = cloud.colors[j];
    const float sum = float(c[0]) + float(c[1]) + float(c[2]) + 1e-3f;
    // Chromaticity r and g of a real color lie in [0, 1]; 4 bins each over [0.1, 0.6].
    const int r = Bin(float(c[0]) / sum, 0.1f, 0.6f, 4), g = Bin(float(c[1]) / sum, 0.1f, 0.6f, 4);
    h(r * 4 + g) += 1;
    h(kChromaBins + Bin(mean_luma > 0 ? Luminance(c) / mean_luma : 1.0f, 0.25f, 1.75f, kLumaBins)) += 1;
  }
  if (!near.empty()) {
    h.head<kChromaBins>() /= float(near.size());
    h.tail<kLumaBins>() /= float(near.size());
  }
  return h;
}

// Saliency: surface variation plus the spread of relative luminance in the keypoint radius.
std::vector<float> Saliency(const PointCloud& cloud, const PointTree& tree, const FeatureOptions& o) {
  std::vector<float> saliency(cloud.size(), 0.0f);
#pragma omp parallel for schedule(dynamic, 256)
  for (std::int64_t i = 0; i < std::int64_t(cloud.size()); ++i) {
    float s = cloud.has_curvature() ? cloud.curvature[i] : 0.0f;
    if (cloud.has_colors()) {
      std::vector<std::int32_t> near;
      tree.Radius(cloud.positions_mm[i], o.keypoint_radius_mm, &near);
      float sum = 0, sum_sq = 0;
      for (const auto j : near) {
        const float l = Luminance(cloud.colors[j]);
        sum += l, sum_sq += l * l;
      }
      const float n = float(std::max<std::size_t>(near.size(), 1)), mean = sum / n;
      const float spread = std::sqrt(std::max(0.0f, sum_sq / n - mean * mean));
      s += o.color_variation_weight * (mean > 0.02f ? spread / mean : 0.0f) * 0.05f;
    }
    saliency[i] = s;
  }
  return saliency;
}

std::vector<std::int32_t> PickKeypoints(const PointCloud& cloud, const PointTree& tree, const std::vector<float>& saliency,
                                        const FeatureOptions& o) {
  std::vector<std::int32_t> picked;
  std::vector<std::int32_t> near;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    tree.Radius(cloud.positions_mm[i], o.keypoint_radius_mm, &near);
    bool is_max = true;
    for (const auto j : near)
      if (saliency[j] > saliency[i] || (saliency[j] == saliency[i] && std::size_t(j) < i)) { is_max = false; break; }
    if (is_max) picked.push_back(std::int32_t(i));
  }
  if (picked.size() > std::size_t(o.max_keypoints)) {
    std::nth_element(picked.begin(), picked.begin() + o.max_keypoints, picked.end(),
                     [&](std::int32_t a, std::int32_t b) { return saliency[a] > saliency[b]; });
    picked.resize(o.max_keypoints);
  }
  return picked;
}

}  // namespace

Features ComputeFeatures(const PointCloud& cloud, const FeatureOptions& o) {
  Features out;
  if (cloud.empty() || !cloud.has_normals()) return out;
  const PointTree tree(cloud.positions_mm);
  out.keypoints = PickKeypoints(cloud, tree, Saliency(cloud, tree, o), o);

  // The simplified histograms (SPFH) of every point the keypoints' neighbourhoods reach.
  std::vector<std::vector<std::int32_t>> key_near(out.keypoints.size());
  std::vector<std::int32_t> needs_spfh(cloud.size(), -1);
  std::vector<std::int32_t> spfh_points;
  for (std::size_t k = 0; k < out.keypoints.size(); ++k) {
    tree.Radius(cloud.positions_mm[out.keypoints[k]], o.radius_mm, &key_near[k]);
    key_near[k].push_back(out.keypoints[k]);
    for (const auto j : key_near[k])
      if (needs_spfh[j] < 0) needs_spfh[j] = std::int32_t(spfh_points.size()), spfh_points.push_back(j);
  }
  std::vector<Histogram> spfh(spfh_points.size());
#pragma omp parallel for schedule(dynamic, 64)
  for (std::int64_t s = 0; s < std::int64_t(spfh_points.size()); ++s) {
    const std::int32_t i = spfh_points[s];
    std::vector<std::int32_t> near;
    tree.Radius(cloud.positions_mm[i], o.radius_mm, &near);
    Histogram h = Histogram::Zero();
    for (const auto j : near)
      if (j != i) AddPairAngles(cloud.positions_mm[i], cloud.normals[i], cloud.positions_mm[j], cloud.normals[j], &h);
    NormalizeBlocks(&h);
    spfh[s] = h;
  }
  out.descriptors.resize(Eigen::Index(out.keypoints.size()), kDescriptorSize);
  for (std::size_t k = 0; k < out.keypoints.size(); ++k) {
    const std::int32_t i = out.keypoints[k];
    // FPFH(p) = SPFH(p) + (1/k) sum_j SPFH(p_j) / |p - p_j| (Rusu 2009, Eq. 4).
    Histogram h = spfh[needs_spfh[i]], neighbours = Histogram::Zero();
    int count = 0;
    for (const auto j : key_near[k]) {
      if (j == i) continue;
      const float distance = std::max((cloud.positions_mm[j] - cloud.positions_mm[i]).norm(), 1e-3f);
      neighbours += spfh[needs_spfh[j]] / distance;
      ++count;
    }
    if (count > 0) h += neighbours / float(count);
    NormalizeBlocks(&h);
    out.descriptors.row(Eigen::Index(k)).head<kFpfhBins>() = h.transpose() / 3.0f;
    if (cloud.has_colors())
      out.descriptors.row(Eigen::Index(k)).tail<kChromaBins + kLumaBins>() =
          o.color_weight * 0.5f * ColorHistogram(cloud, key_near[k]).transpose();
    else
      out.descriptors.row(Eigen::Index(k)).tail<kChromaBins + kLumaBins>().setZero();
  }
  return out;
}

std::vector<std::pair<std::int32_t, std::int32_t>> MutualMatches(const Eigen::MatrixXf& a, const Eigen::MatrixXf& b) {
  std::vector<std::pair<std::int32_t, std::int32_t>> matches;
  if (a.rows() == 0 || b.rows() == 0) return matches;
  // Squared distances |a|^2 + |b|^2 - 2 a.b for all pairs at once.
  const Eigen::MatrixXf cross = a * b.transpose();
  const Eigen::VectorXf a2 = a.rowwise().squaredNorm(), b2 = b.rowwise().squaredNorm();
  std::vector<Eigen::Index> best_b(a.rows()), best_a(b.rows());
  Eigen::VectorXf best_a_value = Eigen::VectorXf::Constant(b.rows(), 1e30f);
  for (Eigen::Index i = 0; i < a.rows(); ++i) {
    float best = 1e30f;
    for (Eigen::Index j = 0; j < b.rows(); ++j) {
      const float d = a2(i) + b2(j) - 2 * cross(i, j);
      if (d < best) best = d, best_b[i] = j;
      if (d < best_a_value(j)) best_a_value(j) = d, best_a[j] = i;
    }
  }
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    if (best_a[best_b[i]] == i) matches.emplace_back(std::int32_t(i), std::int32_t(best_b[i]));
  return matches;
}

}  // namespace colorscan::core
