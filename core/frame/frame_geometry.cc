#include "core/frame/frame_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Eigenvalues>

#include "core/common/errors.h"

namespace colorscan::core {
namespace {

// The frame's filled steps as grid columns, the kept points, and the connection rule.
class Grid {
 public:
  Grid(const OrganizedFrame& frame, double max_edge_factor) : frame_(frame), rows_(frame.rows()) {
    for (int k = 0; k < frame.step_count(); ++k)
      for (int r = 0; r < rows_; ++r)
        if (frame.at(frame.first_step() + k, r).valid) {
          steps_.push_back(frame.first_step() + k);
          break;
        }
    keep_.assign(steps_.size() * rows_, 1);
    MeasureSpacing(max_edge_factor);
  }

  int columns() const { return int(steps_.size()); }
  int rows() const { return rows_; }
  int step(int c) const { return steps_[c]; }
  const FramePoint* At(int c, int r) const {
    if (c < 0 || r < 0 || c >= columns() || r >= rows_ || !keep_[std::size_t(c) * rows_ + r]) return nullptr;
    const FramePoint& p = frame_.at(steps_[c], r);
    return p.valid ? &p : nullptr;
  }
  void Drop(int c, int r) { keep_[std::size_t(c) * rows_ + r] = 0; }
  // The longest distance, in mm, at which points dc columns and dr rows apart count as neighbours.
  double Limit(int dc, int dr) const { return std::hypot(dc * limit_column_mm_, dr * limit_row_mm_); }
  bool Connected(int c, int r, int dc, int dr) const {
    const FramePoint* a = At(c, r);
    const FramePoint* b = At(c + dc, r + dr);
    return a && b && (a->x_in_world_mm - b->x_in_world_mm).norm() < Limit(std::abs(dc), std::abs(dr));
  }

 private:
  static double Median(std::vector<float>& values) {
    if (values.empty()) return 0;
    std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
    return values[values.size() / 2];
  }

  void MeasureSpacing(double factor) {
    std::vector<float> along_columns, along_rows;
    for (int c = 0; c < columns(); ++c)
      for (int r = 0; r < rows_; ++r) {
        const FramePoint* p = At(c, r);
        if (!p) continue;
        if (const FramePoint* q = At(c + 1, r)) along_columns.push_back((p->x_in_world_mm - q->x_in_world_mm).norm());
        if (const FramePoint* q = At(c, r + 1)) along_rows.push_back((p->x_in_world_mm - q->x_in_world_mm).norm());
      }
    double column_mm = Median(along_columns), row_mm = Median(along_rows);
    if (column_mm == 0) column_mm = row_mm;
    if (row_mm == 0) row_mm = column_mm;
    limit_column_mm_ = factor * column_mm;
    limit_row_mm_ = factor * row_mm;
  }

  const OrganizedFrame& frame_;
  int rows_;
  std::vector<int> steps_;
  std::vector<char> keep_;
  double limit_column_mm_ = 0, limit_row_mm_ = 0;
};

void RemoveIsolated(Grid& grid, int min_connected) {
  std::vector<std::pair<int, int>> isolated;
  for (int c = 0; c < grid.columns(); ++c)
    for (int r = 0; r < grid.rows(); ++r) {
      if (!grid.At(c, r)) continue;
      int connected = 0;
      for (int dc = -1; dc <= 1; ++dc)
        for (int dr = -1; dr <= 1; ++dr) connected += (dc || dr) && grid.Connected(c, r, dc, dr);
      if (connected < min_connected) isolated.emplace_back(c, r);
    }
  for (const auto& [c, r] : isolated) grid.Drop(c, r);
}

// Normal (facing the viewpoint) and surface variation of the neighbourhood of (c, r).
void NormalAndCurvature(const Grid& grid, int c, int r, int radius, const Eigen::Vector3f& viewpoint,
                        Eigen::Vector3f* normal, float* curvature) {
  const Eigen::Vector3f p = grid.At(c, r)->x_in_world_mm;
  Eigen::Vector3f mean = Eigen::Vector3f::Zero();
  Eigen::Matrix3f scatter = Eigen::Matrix3f::Zero();
  int n = 0;
  for (int dc = -radius; dc <= radius; ++dc)
    for (int dr = -radius; dr <= radius; ++dr) {
      const FramePoint* q = grid.At(c + dc, r + dr);
      if (!q || (q->x_in_world_mm - p).norm() >= grid.Limit(std::abs(dc), std::abs(dr)) + 1e-6) continue;
      const Eigen::Vector3f d = q->x_in_world_mm - p;  // relative to p: no loss of precision
      mean += d;
      scatter += d * d.transpose();
      ++n;
    }
  const Eigen::Vector3f to_viewer = (viewpoint - p).normalized();
  if (n < 3) {
    *normal = to_viewer;
    *curvature = 0;
    return;
  }
  mean /= float(n);
  const Eigen::Matrix3f covariance = scatter / float(n) - mean * mean.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> eigen;
  eigen.computeDirect(covariance);
  const Eigen::Vector3f lambda = eigen.eigenvalues().cwiseMax(0.f);  // increasing
  Eigen::Vector3f nrm = eigen.eigenvectors().col(0);
  if (nrm.dot(to_viewer) < 0) nrm = -nrm;
  *normal = nrm;
  *curvature = lambda.sum() > 0 ? lambda[0] / lambda.sum() : 0.f;
}

void AddTriangle(const PointCloud& cloud, const Eigen::Vector3f& viewpoint, std::int32_t a, std::int32_t b,
                 std::int32_t c, std::vector<std::array<std::int32_t, 3>>* faces) {
  const Eigen::Vector3f& pa = cloud.positions_mm[a];
  const Eigen::Vector3f n = (cloud.positions_mm[b] - pa).cross(cloud.positions_mm[c] - pa);
  if (n.dot(viewpoint - pa) >= 0) faces->push_back({a, b, c});
  else faces->push_back({a, c, b});
}

// Two triangles per grid cell where its edges are connected, split along a connected diagonal.
void MeshCells(const Grid& grid, const std::vector<std::int32_t>& index, const Eigen::Vector3f& viewpoint,
               PointCloud* cloud) {
  const int rows = grid.rows();
  for (int c = 0; c + 1 < grid.columns(); ++c)
    for (int r = 0; r + 1 < rows; ++r) {
      const std::int32_t a = index[std::size_t(c) * rows + r], b = index[std::size_t(c + 1) * rows + r];
      const std::int32_t cc = index[std::size_t(c) * rows + r + 1], d = index[std::size_t(c + 1) * rows + r + 1];
      const bool ab = grid.Connected(c, r, 1, 0), ac = grid.Connected(c, r, 0, 1);
      const bool bd = grid.Connected(c + 1, r, 0, 1), cd = grid.Connected(c, r + 1, 1, 0);
      if (grid.Connected(c, r, 1, 1)) {  // diagonal a-d
        if (ab && bd) AddTriangle(*cloud, viewpoint, a, b, d, &cloud->faces);
        if (ac && cd) AddTriangle(*cloud, viewpoint, a, d, cc, &cloud->faces);
      } else if (grid.Connected(c + 1, r, -1, 1)) {  // diagonal b-c
        if (ab && ac) AddTriangle(*cloud, viewpoint, a, b, cc, &cloud->faces);
        if (bd && cd) AddTriangle(*cloud, viewpoint, b, d, cc, &cloud->faces);
      }
    }
}

}  // namespace

std::string FrameGeometryOptions::Validate() const {
  if (!(max_edge_factor > 1)) return "max_edge_factor must be above 1";
  if (min_connected_neighbors < 0 || min_connected_neighbors > 8) return "min_connected_neighbors must be from 0 to 8";
  if (neighborhood_radius < 1 || neighborhood_radius > 5) return "neighborhood_radius must be from 1 to 5";
  return {};
}

PointCloud FramePointCloud(const OrganizedFrame& frame, const Eigen::Vector3f& viewpoint_mm,
                           const FrameGeometryOptions& options) {
  if (const std::string problem = options.Validate(); !problem.empty())
    throw InputError("frame geometry options: " + problem);
  Grid grid(frame, options.max_edge_factor);
  if (options.min_connected_neighbors > 0) RemoveIsolated(grid, options.min_connected_neighbors);

  PointCloud cloud;
  std::vector<std::int32_t> index(std::size_t(grid.columns()) * grid.rows(), -1);
  for (int c = 0; c < grid.columns(); ++c)
    for (int r = 0; r < grid.rows(); ++r) {
      const FramePoint* p = grid.At(c, r);
      if (!p) continue;
      index[std::size_t(c) * grid.rows() + r] = std::int32_t(cloud.size());
      cloud.positions_mm.push_back(p->x_in_world_mm);
      cloud.colors.push_back(p->color);
      cloud.quality.push_back(p->quality);
      cloud.step.push_back(grid.step(c));
      cloud.row.push_back(r);
      if (options.normals || options.curvature) {
        Eigen::Vector3f normal;
        float curvature = 0;
        NormalAndCurvature(grid, c, r, options.neighborhood_radius, viewpoint_mm, &normal, &curvature);
        if (options.normals) cloud.normals.push_back(normal);
        if (options.curvature) cloud.curvature.push_back(curvature);
      }
    }
  if (options.faces) MeshCells(grid, index, viewpoint_mm, &cloud);
  return cloud;
}

}  // namespace colorscan::core
