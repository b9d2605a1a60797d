#include "core/triangulation/triangulate.h"

#include <Eigen/Dense>

namespace colorscan::core {
namespace {

// Eq. (3) for an undistorted pixel, with M already at hand.
std::optional<Eigen::Vector3d> SolveEq3(const Eigen::Matrix<double, 3, 4>& m, const Eigen::Vector2d& ideal,
                                        const Eigen::Vector4d& plane, const Eigen::Vector3d& camera_center,
                                        const Eigen::Vector3d& optical_axis) {
  const double u = ideal.x(), v = ideal.y();
  Eigen::Matrix3d a;
  a << u * m(2, 0) - m(0, 0), u * m(2, 1) - m(0, 1), u * m(2, 2) - m(0, 2),
       v * m(2, 0) - m(1, 0), v * m(2, 1) - m(1, 1), v * m(2, 2) - m(1, 2),
       plane[0], plane[1], plane[2];
  const Eigen::Vector3d b(m(0, 3) - u * m(2, 3), m(1, 3) - v * m(2, 3), -plane[3]);
  // The first two rows are the ray; their cross product is its direction. A ray at less than
  // about half a degree to the plane gives no usable point.
  const Eigen::Vector3d ray = a.row(0).cross(a.row(1)).transpose().normalized();
  if (std::abs(ray.dot(plane.head<3>())) < 1e-2) return std::nullopt;
  const Eigen::Vector3d x = a.partialPivLu().solve(b);
  if ((x - camera_center).dot(optical_axis) <= 0) return std::nullopt;
  return x;
}

}  // namespace

std::optional<Eigen::Vector3d> TriangulatePixel(const Calibration& calibration, const Eigen::Vector2d& pixel,
                                                const Eigen::Vector4d& plane) {
  const Eigen::Isometry3d world_from_camera = calibration.camera_from_world.inverse();
  return SolveEq3(calibration.ProjectionMatrix(), UndistortPixel(calibration.camera, pixel), plane,
                  world_from_camera.translation(), world_from_camera.linear().col(2));
}

std::vector<TriangulatedSample> TriangulateLine(const Calibration& calibration, int step,
                                                const std::vector<LineSample>& samples, LineOrientation orientation) {
  std::vector<TriangulatedSample> points;
  const std::optional<Eigen::Vector4d> plane = calibration.laser.PlaneAtStep(step);
  if (!plane) return points;
  const Eigen::Matrix<double, 3, 4> m = calibration.ProjectionMatrix();
  const Eigen::Isometry3d world_from_camera = calibration.camera_from_world.inverse();
  const Eigen::Vector3d center = world_from_camera.translation(), axis = world_from_camera.linear().col(2);
  points.reserve(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    Eigen::Vector2d pixel;
    SamplePixel(samples[i], orientation, &pixel.x(), &pixel.y());
    pixel -= calibration.filter_shift_px;  // a laser picture's pixel, through the closed filter
    const auto x = SolveEq3(m, UndistortPixel(calibration.camera, pixel), *plane, center, axis);
    if (x) points.push_back({x->cast<float>(), static_cast<int>(i)});
  }
  return points;
}

}  // namespace colorscan::core
