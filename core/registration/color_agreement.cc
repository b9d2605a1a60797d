#include "core/registration/color_agreement.h"

#include "core/registration/cloud_geometry.h"
#include "core/registration/global_alignment.h"

namespace colorscan::core {

double NeighbourhoodColorAgreement(const IcpTarget& source, const IcpTarget& target, const Eigen::Isometry3d& target_from_source,
                                   float reach_mm, int neighbours) {
  if (!source.cloud.has_colors() || !target.cloud.has_colors()) return 1.0;
  const Eigen::Isometry3f t = target_from_source.cast<float>();
  std::vector<std::pair<std::int32_t, Eigen::Vector3f>> near;  // (source index, its position in the target)
  double source_luma = 0, target_luma = 0;
  for (std::size_t i = 0; i < source.cloud.size(); i += 2) {
    float d2 = 0;
    const Eigen::Vector3f p = t * source.cloud.positions_mm[i];
    const std::int32_t q = target.tree.Nearest(p, &d2);
    if (q < 0 || d2 >= reach_mm * reach_mm) continue;
    near.emplace_back(std::int32_t(i), p);
    source_luma += Luminance(source.cloud.colors[i]), target_luma += Luminance(target.cloud.colors[q]);
  }
  if (near.empty()) return 0.0;
  // One gain for the pair (frames differ in exposure), as in ColorConsistentOverlap.
  const float gain = source_luma > 1e-6 ? float(target_luma / source_luma) : 1.0f;
  std::vector<std::int32_t> indices;
  std::vector<float> distances;
  std::size_t agree = 0;
  for (const auto& [i, p] : near) {
    // A point agrees when any of its nearest target points within reach does: on a paint
    // border the nearest partner may lie across it, the farther the sparser the frames' points.
    target.tree.Knn(p, neighbours, &indices, &distances);
    for (std::size_t k = 0; k < indices.size(); ++k)
      if (distances[k] < reach_mm * reach_mm && ColorsAgree(source.cloud.colors[i], target.cloud.colors[indices[k]], gain)) {
        ++agree;
        break;
      }
  }
  return double(agree) / double(near.size());
}

double SelfColorDisagreement(const IcpTarget& cloud) {
  if (!cloud.cloud.has_colors() || cloud.cloud.size() < 2) return 0.0;
  std::vector<std::int32_t> indices;
  std::vector<float> distances;
  std::size_t disagree = 0, total = 0;
  for (std::size_t i = 0; i < cloud.cloud.size(); i += 2, ++total) {
    cloud.tree.Knn(cloud.cloud.positions_mm[i], 2, &indices, &distances);
    if (indices.size() == 2) disagree += !ColorsAgree(cloud.cloud.colors[i], cloud.cloud.colors[indices[1]], 1.0f);
  }
  return double(disagree) / double(total);
}

}  // namespace colorscan::core
