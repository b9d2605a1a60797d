#include "core/geometry/model_frame.h"

namespace colorscan::core {

Eigen::Isometry3f ModelFrameTransform(const PointCloud& cloud, const ModelFrameOptions& options) {
  Eigen::Isometry3f out_from_world = Eigen::Isometry3f::Identity();
  // +y up: world (x, y, z) becomes (x, z, -y), a right-handed turn of -90 degrees about x.
  if (options.up == UpAxis::kY) out_from_world.linear() << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  if (!options.recenter || cloud.empty()) return out_from_world;
  Eigen::Vector3f low = Eigen::Vector3f::Constant(std::numeric_limits<float>::max()), high = -low;
  for (const auto& p : cloud.positions_mm) {
    const Eigen::Vector3f q = out_from_world.linear() * p;
    low = low.cwiseMin(q);
    high = high.cwiseMax(q);
  }
  Eigen::Vector3f shift = -(low + high) / 2;
  const int up = options.up == UpAxis::kY ? 1 : 2;
  shift[up] = -low[up];  // the lowest point on the ground
  out_from_world.translation() = shift;
  return out_from_world;
}

void ToModelFrame(PointCloud& cloud, const ModelFrameOptions& options) {
  const Eigen::Isometry3f out_from_world = ModelFrameTransform(cloud, options);
  for (auto& p : cloud.positions_mm) p = out_from_world * p;
  for (auto& n : cloud.normals) n = out_from_world.linear() * n;
}

}  // namespace colorscan::core
