#include "ui/io/cloud_edit.h"

namespace colorscan::ui {
namespace {

template <typename T>
void KeepSome(const std::vector<T>& from, const std::vector<std::int32_t>& new_index,
              std::vector<T>& to) {
  if (from.empty()) return;
  for (std::size_t i = 0; i < from.size(); ++i) {
    if (new_index[i] >= 0) to.push_back(from[i]);
  }
}

}  // namespace

EditedCloud CropToBox(const core::PointCloud& cloud,
                      const std::vector<std::uint16_t>& frame_of_point,
                      const Eigen::AlignedBox3f& box_mm) {
  std::vector<bool> keep(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) keep[i] = box_mm.contains(cloud.positions_mm[i]);
  return KeepPoints(cloud, frame_of_point, keep);
}

EditedCloud KeepPoints(const core::PointCloud& cloud, const std::vector<std::uint16_t>& frame_of_point,
                       const std::vector<bool>& keep) {
  // new_index[i]: where point i goes, -1 when it is cut away.
  std::vector<std::int32_t> new_index(cloud.size(), -1);
  std::int32_t kept = 0;
  for (std::size_t i = 0; i < cloud.size() && i < keep.size(); ++i) {
    if (keep[i]) new_index[i] = kept++;
  }
  EditedCloud out;
  core::PointCloud& c = out.cloud;
  KeepSome(cloud.positions_mm, new_index, c.positions_mm);
  KeepSome(cloud.colors, new_index, c.colors);
  KeepSome(cloud.normals, new_index, c.normals);
  KeepSome(cloud.curvature, new_index, c.curvature);
  KeepSome(cloud.quality, new_index, c.quality);
  KeepSome(cloud.step, new_index, c.step);
  KeepSome(cloud.row, new_index, c.row);
  if (frame_of_point.size() == cloud.size()) KeepSome(frame_of_point, new_index, out.frame_of_point);
  for (const auto& face : cloud.faces) {
    const std::int32_t a = new_index[face[0]], b = new_index[face[1]], d = new_index[face[2]];
    if (a >= 0 && b >= 0 && d >= 0) c.faces.push_back({a, b, d});
  }
  return out;
}

}  // namespace colorscan::ui
