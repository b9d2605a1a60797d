#pragma once
// The organized frame: the points of one scan position on a grid indexed by (laser step,
// image row), so every point knows its neighbours without a search.

#include <vector>

#include <Eigen/Core>

#include "core/geometry/point_cloud.h"

namespace colorscan::core {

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

  // The valid points with colors, quality and their (step, row) index.
  PointCloud ToPointCloud() const;

 private:
  int first_step_, step_count_, rows_;
  std::vector<FramePoint> cells_;  // step-major
};

}  // namespace colorscan::core
