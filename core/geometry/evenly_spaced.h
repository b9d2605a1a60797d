#pragma once
// At most a given number of points, taken evenly along the list: the RANSAC searches and the
// laser-plane fits need a bounded number of points, spread over the whole line or surface.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

namespace colorscan::core {

// All of `points` if there are at most `at_most` (the copy is the caller's), else `at_most` of
// them at indices floor(k * size / at_most), k = 0 .. at_most - 1, in their order.
inline std::vector<Eigen::Vector3d> EvenlySpaced(const std::vector<Eigen::Vector3d>& points, std::size_t at_most) {
  if (points.size() <= at_most) return points;
  std::vector<Eigen::Vector3d> kept;
  kept.reserve(at_most);
  const double stride = double(points.size()) / double(at_most);
  for (std::size_t k = 0; k < at_most; ++k) kept.push_back(points[std::size_t(double(k) * stride)]);
  return kept;
}

}  // namespace colorscan::core
