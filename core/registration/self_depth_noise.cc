#include "core/registration/self_depth_noise.h"

#include <algorithm>
#include <cmath>

namespace colorscan::core {

double SelfDepthNoiseMm(const IcpTarget& target, int neighbours) {
  const PointCloud& cloud = target.cloud;
  if (!cloud.has_normals() || cloud.size() <= std::size_t(neighbours)) return 0.0;
  std::vector<std::int32_t> indices;
  std::vector<float> distances;
  std::vector<double> offsets;
  offsets.reserve(cloud.size() / 4 + 1);
  for (std::size_t i = 0; i < cloud.size(); i += 4) {
    target.tree.Knn(cloud.positions_mm[i], neighbours + 1, &indices, &distances);
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    int count = 0;
    for (const std::int32_t q : indices)
      if (q != std::int32_t(i)) centroid += cloud.positions_mm[q].cast<double>(), ++count;
    if (count < 3) continue;
    centroid /= count;
    offsets.push_back(std::abs(cloud.normals[i].cast<double>().dot(cloud.positions_mm[i].cast<double>() - centroid)));
  }
  if (offsets.empty()) return 0.0;
  auto middle = offsets.begin() + offsets.size() / 2;
  std::nth_element(offsets.begin(), middle, offsets.end());
  return 1.4826 * *middle;
}

}  // namespace colorscan::core
