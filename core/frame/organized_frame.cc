#include "core/frame/organized_frame.h"

#include "core/common/errors.h"
#include "core/frame/frame_geometry.h"

namespace colorscan::core {

OrganizedFrame::OrganizedFrame(int first_step, int step_count, int rows)
    : first_step_(first_step), step_count_(step_count), rows_(rows) {
  if (step_count <= 0 || rows <= 0) throw InputError("an organized frame needs at least one step and one row");
  cells_.resize(std::size_t(step_count) * rows);
}

bool OrganizedFrame::Contains(int step, int row) const {
  return step >= first_step_ && step < first_step_ + step_count_ && row >= 0 && row < rows_;
}

FramePoint& OrganizedFrame::at(int step, int row) {
  return cells_[std::size_t(step - first_step_) * rows_ + row];
}

const FramePoint& OrganizedFrame::at(int step, int row) const {
  return cells_[std::size_t(step - first_step_) * rows_ + row];
}

std::size_t OrganizedFrame::ValidCount() const {
  std::size_t n = 0;
  for (const auto& c : cells_) n += c.valid;
  return n;
}

void OrganizedFrame::set_geometry_options(const FrameGeometryOptions& options) {
  if (const std::string problem = options.Validate(); !problem.empty())
    throw InputError("frame geometry options: " + problem);
  geometry_options_ = std::make_shared<const FrameGeometryOptions>(options);
}

PointCloud OrganizedFrame::ToPointCloud() const {
  if (viewpoint_mm_) return FramePointCloud(*this, *viewpoint_mm_, geometry_options_ ? *geometry_options_ : FrameGeometryOptions{});
  PointCloud cloud;
  const std::size_t n = ValidCount();
  cloud.positions_mm.reserve(n);
  cloud.colors.reserve(n);
  cloud.quality.reserve(n);
  cloud.step.reserve(n);
  cloud.row.reserve(n);
  for (int k = 0; k < step_count_; ++k)
    for (int r = 0; r < rows_; ++r) {
      const FramePoint& p = cells_[std::size_t(k) * rows_ + r];
      if (!p.valid) continue;
      cloud.positions_mm.push_back(p.x_in_world_mm);
      cloud.colors.push_back(p.color);
      cloud.quality.push_back(p.quality);
      cloud.step.push_back(first_step_ + k);
      cloud.row.push_back(r);
    }
  return cloud;
}

}  // namespace colorscan::core
