#include "core/triangulation/line_triangulator.h"

#include <cmath>

#include <Eigen/Geometry>

#include "core/camera/camera_model.h"
#include "core/common/errors.h"

namespace colorscan::core {

LineTriangulator::LineTriangulator(const Calibration& calibration, LineTriangulatorOptions options)
    : calibration_(calibration),
      spacing_px_(options.node_spacing_px),
      horizontal_(options.orientation == LineOrientation::kHorizontal) {
  const CameraIntrinsics& camera = calibration.camera;
  if (camera.width_px <= 0 || camera.height_px <= 0) throw InputError("triangulation needs a calibrated camera size");
  if (spacing_px_ < 1 || spacing_px_ > 64) throw InputError("node_spacing_px must be from 1 to 64");
  // Nodes from 0 to one node past the line's last pixel, so any position in it has two.
  const int along = horizontal_ ? camera.height_px : camera.width_px;
  nodes_per_line_ = (along - 1) / spacing_px_ + 2;
  lines_ = horizontal_ ? camera.width_px : camera.height_px;
  nodes_.resize(std::size_t(lines_) * nodes_per_line_ * 2);
#pragma omp parallel for schedule(static)
  for (int line = 0; line < lines_; ++line)
    for (int i = 0; i < nodes_per_line_; ++i) {
      const double position = double(i * spacing_px_);
      const Eigen::Vector2d pixel = horizontal_ ? Eigen::Vector2d(line, position) : Eigen::Vector2d(position, line);
      // The laser picture's pixel saw the ray of pixel - filter_shift_px (calibration.h).
      const Eigen::Vector3d ray = PixelRay(camera, pixel - calibration.filter_shift_px);
      float* node = &nodes_[(std::size_t(line) * nodes_per_line_ + i) * 2];
      node[0] = float(ray.x());
      node[1] = float(ray.y());
    }
  const Eigen::Isometry3d world_from_camera = calibration.camera_from_world.inverse();
  world_from_camera_rotation_ = world_from_camera.linear();
  camera_center_in_world_ = world_from_camera.translation();
}

std::vector<TriangulatedSample> LineTriangulator::Triangulate(int step, const std::vector<LineSample>& samples) const {
  const std::optional<Eigen::Vector4d> plane = calibration_.laser.PlaneAtStep(step);
  if (!plane) return {};
  return TriangulateOnPlane(*plane, samples);
}

std::vector<TriangulatedSample> LineTriangulator::TriangulateOnPlane(const Eigen::Vector4d& plane,
                                                                     const std::vector<LineSample>& samples) const {
  std::vector<TriangulatedSample> points;
  points.reserve(samples.size());
  // The plane in camera coordinates, so the ray needs no rotation per point:
  // n.(C + t R r_c) + d = 0  with  n_c = R^T n,  t = -(n.C + d) / (n_c . r_c).
  const Eigen::Vector3d n_world = plane.head<3>();
  const Eigen::Vector3d n_camera = world_from_camera_rotation_.transpose() * n_world;
  const double plane_at_center = n_world.dot(camera_center_in_world_) + plane[3];
  const double n_norm = n_world.norm();
  const Eigen::Matrix3d& r = world_from_camera_rotation_;
  const double last_u = double(nodes_per_line_ - 1) * spacing_px_;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const LineSample& s = samples[i];
    if (s.row < 0 || s.row >= lines_ || !(s.u_px >= 0) || s.u_px >= last_u) continue;
    const double j = s.u_px / spacing_px_;
    const int j0 = int(j);
    const double f = j - j0;
    const float* a = &nodes_[(std::size_t(s.row) * nodes_per_line_ + j0) * 2];
    const double x = a[0] + f * (a[2] - a[0]), y = a[1] + f * (a[3] - a[1]);
    const double n_dot_r = n_camera.x() * x + n_camera.y() * y + n_camera.z();
    // As in the reference: a ray within about half a degree of the plane gives no point.
    if (std::abs(n_dot_r) < 1e-2 * n_norm * std::sqrt(x * x + y * y + 1)) continue;
    const double t = -plane_at_center / n_dot_r;
    if (t <= 0) continue;  // behind the camera
    const Eigen::Vector3d ray_world = r.col(0) * x + r.col(1) * y + r.col(2);
    points.push_back({(camera_center_in_world_ + t * ray_world).cast<float>(), int(i)});
  }
  return points;
}

}  // namespace colorscan::core
