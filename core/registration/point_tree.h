#pragma once
// A k-d tree over 3D points (nanoflann behind a small interface, so its header stays in one
// .cc file). The tree keeps a copy of the points; indices refer to the order given.

#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

namespace colorscan::core {

class PointTree {
 public:
  explicit PointTree(std::vector<Eigen::Vector3f> points_mm);
  ~PointTree();
  PointTree(PointTree&&) noexcept;
  PointTree& operator=(PointTree&&) noexcept;

  std::size_t size() const;
  const std::vector<Eigen::Vector3f>& points() const;
  // The nearest point: its index, and the squared distance in mm^2. -1 when the tree is empty.
  std::int32_t Nearest(const Eigen::Vector3f& query_mm, float* distance_sq_mm2) const;
  // The k nearest points, nearest first (fewer when the tree holds fewer).
  void Knn(const Eigen::Vector3f& query_mm, int k, std::vector<std::int32_t>* indices,
           std::vector<float>* distances_sq_mm2) const;
  // Every point within radius_mm (unsorted).
  void Radius(const Eigen::Vector3f& query_mm, float radius_mm, std::vector<std::int32_t>* indices) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace colorscan::core
