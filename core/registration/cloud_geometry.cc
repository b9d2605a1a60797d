#include "core/registration/cloud_geometry.h"

#include <cmath>
#include <unordered_map>

#include <Eigen/Eigenvalues>

#include "core/registration/point_tree.h"

namespace colorscan::core {
namespace {

std::uint64_t VoxelKey(const Eigen::Vector3f& p, float inverse_voxel) {
  // 21 bits per axis around the origin: +-1 million voxels, enough for any scan volume.
  auto cell = [&](float v) { return std::uint64_t(std::int64_t(std::floor(v * inverse_voxel)) + (1 << 20)) & 0x1FFFFF; };
  return (cell(p.x()) << 42) | (cell(p.y()) << 21) | cell(p.z());
}

struct VoxelSum {
  Eigen::Vector3d position = Eigen::Vector3d::Zero(), color = Eigen::Vector3d::Zero(), normal = Eigen::Vector3d::Zero();
  double quality = 0, curvature = 0;
  int count = 0;
};

}  // namespace

PointCloud VoxelDownsample(const PointCloud& cloud, float voxel_mm) {
  std::unordered_map<std::uint64_t, std::int32_t> slot;
  slot.reserve(cloud.size() / 2 + 1);
  std::vector<VoxelSum> sums;
  const float inverse = 1.0f / voxel_mm;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const auto [it, added] = slot.try_emplace(VoxelKey(cloud.positions_mm[i], inverse), std::int32_t(sums.size()));
    if (added) sums.emplace_back();
    VoxelSum& s = sums[it->second];
    s.position += cloud.positions_mm[i].cast<double>();
    if (cloud.has_colors()) s.color += Eigen::Vector3d(cloud.colors[i][0], cloud.colors[i][1], cloud.colors[i][2]);
    if (cloud.has_normals()) {
      // Keep one orientation inside a voxel (its first normal's side).
      const Eigen::Vector3d n = cloud.normals[i].cast<double>();
      s.normal += (s.count > 0 && s.normal.dot(n) < 0) ? -n : n;
    }
    if (cloud.has_quality()) s.quality += cloud.quality[i];
    if (cloud.has_curvature()) s.curvature += cloud.curvature[i];
    ++s.count;
  }
  PointCloud out;
  out.positions_mm.reserve(sums.size());
  for (const VoxelSum& s : sums) {
    out.positions_mm.push_back((s.position / s.count).cast<float>());
    if (cloud.has_colors()) {
      const Eigen::Vector3d c = s.color / s.count;
      out.colors.push_back({std::uint8_t(std::lround(c.x())), std::uint8_t(std::lround(c.y())), std::uint8_t(std::lround(c.z()))});
    }
    if (cloud.has_normals()) out.normals.push_back(s.normal.normalized().cast<float>());
    if (cloud.has_quality()) out.quality.push_back(float(s.quality / s.count));
    if (cloud.has_curvature()) out.curvature.push_back(float(s.curvature / s.count));
  }
  return out;
}

void EstimateNormals(PointCloud* cloud, const NormalOptions& options) {
  const std::size_t n = cloud->size();
  if (n == 0) return;
  const PointTree tree(cloud->positions_mm);
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& p : cloud->positions_mm) centroid += p.cast<double>();
  centroid /= double(n);
  std::vector<Eigen::Vector3f> normals(n, Eigen::Vector3f::UnitZ());
  std::vector<float> curvature(n, 0.0f);
  const int k = std::max(options.neighbours, 5);
#pragma omp parallel for schedule(dynamic, 256)
  for (std::int64_t i = 0; i < std::int64_t(n); ++i) {
    std::vector<std::int32_t> near;
    tree.Knn(cloud->positions_mm[i], k, &near, nullptr);
    if (near.size() < 3) continue;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const auto j : near) mean += cloud->positions_mm[j].cast<double>();
    mean /= double(near.size());
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (const auto j : near) {
      const Eigen::Vector3d d = cloud->positions_mm[j].cast<double>() - mean;
      covariance += d * d.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
    Eigen::Vector3d normal = eigen.eigenvectors().col(0);  // smallest eigenvalue first
    const double trace = eigen.eigenvalues().sum();
    curvature[i] = trace > 0 ? float(eigen.eigenvalues()(0) / trace) : 0.0f;
    const Eigen::Vector3d p = cloud->positions_mm[i].cast<double>();
    if (options.viewpoint_mm) {
      if (normal.dot(options.viewpoint_mm->cast<double>() - p) < 0) normal = -normal;
    } else if (cloud->has_normals()) {
      if (normal.dot(cloud->normals[i].cast<double>()) < 0) normal = -normal;
    } else if (normal.dot(p - centroid) < 0) {
      normal = -normal;
    }
    normals[i] = normal.cast<float>();
  }
  cloud->normals = std::move(normals);
  cloud->curvature = std::move(curvature);
}

PointCloud Transformed(const PointCloud& cloud, const Eigen::Isometry3d& to_from_cloud) {
  PointCloud out = cloud;
  const Eigen::Isometry3f t = to_from_cloud.cast<float>();
  const Eigen::Matrix3f r = t.linear();
  for (auto& p : out.positions_mm) p = t * p;
  for (auto& nrm : out.normals) nrm = r * nrm;
  return out;
}

PointCloud Subset(const PointCloud& cloud, const std::vector<bool>& keep) {
  PointCloud out;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!keep[i]) continue;
    out.positions_mm.push_back(cloud.positions_mm[i]);
    if (cloud.has_colors()) out.colors.push_back(cloud.colors[i]);
    if (cloud.has_normals()) out.normals.push_back(cloud.normals[i]);
    if (cloud.has_curvature()) out.curvature.push_back(cloud.curvature[i]);
    if (cloud.has_quality()) out.quality.push_back(cloud.quality[i]);
    if (cloud.has_organized_index()) {
      out.step.push_back(cloud.step[i]);
      out.row.push_back(cloud.row[i]);
    }
  }
  return out;
}

}  // namespace colorscan::core
