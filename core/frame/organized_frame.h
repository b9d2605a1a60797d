#pragma once
// The organized frame: the points of one scan position on a grid indexed by (laser step,
// image row), so every point knows its neighbours without a search.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/geometry/point_cloud.h"

namespace colorscan::core {

struct FrameGeometryOptions;

struct FramePoint {
  Eigen::Vector3f x_in_world_mm = Eigen::Vector3f::Zero();
  Rgb8 color{0, 0, 0};
  float quality = 0;  // of the line sample, 0..1
  float u_px = 0;     // where the line crossed the row
  bool valid = false;
};

class OrganizedFrame {
 public:
  OrganizedFrame(int first_step, int step_count, int rows);

  int first_step() const { return first_step_; }
  int step_count() const { return step_count_; }
  int rows() const { return rows_; }
  bool Contains(int step, int row) const;
  FramePoint& at(int step, int row);
  const FramePoint& at(int step, int row) const;
  std::size_t ValidCount() const;

  // The valid points with colors, quality and their (step, row) index. When a viewpoint is
  // set (FramePipeline sets the camera centre), also the frame geometry of
  // core/frame/frame_geometry.h with the options set: isolated outliers left out, normals,
  // curvature and faces.
  PointCloud ToPointCloud() const;

  // The camera centre in the world frame, in mm: normals and faces face it.
  void set_viewpoint_mm(const Eigen::Vector3f& viewpoint_mm) { viewpoint_mm_ = viewpoint_mm; }
  const std::optional<Eigen::Vector3f>& viewpoint_mm() const { return viewpoint_mm_; }
  void set_geometry_options(const FrameGeometryOptions& options);

 private:
  int first_step_, step_count_, rows_;
  std::optional<Eigen::Vector3f> viewpoint_mm_;
  std::shared_ptr<const FrameGeometryOptions> geometry_options_;
  std::vector<FramePoint> cells_;  // step-major
};

}  // namespace colorscan::core
