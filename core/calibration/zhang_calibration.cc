#include "core/calibration/zhang_calibration.h"

#include <cmath>
#include <sstream>

#include <Eigen/SVD>

#include "core/calibration/camera_refinement.h"
#include "core/common/errors.h"

namespace colorscan::core {
namespace {

// Hartley's normalization of 2D points: centroid to the origin, mean distance sqrt(2).
Eigen::Matrix3d Normalize2d(const std::vector<Eigen::Vector2d>& points) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : points) mean += p;
  mean /= double(points.size());
  double spread = 0;
  for (const auto& p : points) spread += (p - mean).norm();
  spread /= double(points.size());
  const double s = spread > 0 ? std::sqrt(2.0) / spread : 1.0;
  Eigen::Matrix3d t;
  t << s, 0, -s * mean.x(), 0, s, -s * mean.y(), 0, 0, 1;
  return t;
}

// Zhang's v_ij: h_i^T B h_j = v_ij^T b with b = (B11, B12, B22, B13, B23, B33).
Eigen::Matrix<double, 1, 6> V(const Eigen::Matrix3d& h, int i, int j) {
  Eigen::Matrix<double, 1, 6> v;
  v << h(0, i) * h(0, j), h(0, i) * h(1, j) + h(1, i) * h(0, j), h(1, i) * h(1, j),
      h(2, i) * h(0, j) + h(0, i) * h(2, j), h(2, i) * h(1, j) + h(1, i) * h(2, j), h(2, i) * h(2, j);
  return v;
}

void CheckPlanarViews(const std::vector<CalibrationView>& views) {
  if (views.size() < 2)
    throw InputError("planar calibration: " + std::to_string(views.size()) +
                     " view(s); Zhang's method needs at least 2 views of the board (better 3 or more, tilted differently)");
  for (const auto& view : views) {
    if (view.pixels.size() != view.x_in_target_mm.size() || view.pixels.size() < 6)
      throw InputError("planar calibration: " + view.name + ": at least 6 points, each with its pixel, are needed");
    for (const auto& x : view.x_in_target_mm)
      if (std::abs(x.z()) > 1e-9) throw InputError("planar calibration: " + view.name + ": a board point off z = 0");
  }
}

}  // namespace

Eigen::Matrix3d EstimateHomography(const std::vector<Eigen::Vector3d>& x_in_target_mm,
                                   const std::vector<Eigen::Vector2d>& pixels) {
  const std::size_t n = x_in_target_mm.size();
  if (n < 4 || pixels.size() != n) throw InputError("homography: needs at least 4 board points, each with its pixel");
  std::vector<Eigen::Vector2d> board;
  for (const auto& x : x_in_target_mm) board.push_back(x.head<2>());
  const Eigen::Matrix3d tb = Normalize2d(board), tp = Normalize2d(pixels);
  // Per point, with X = (x, y, 1) and pixel (u, v): [X^T 0 -u X^T; 0 X^T -v X^T] h = 0.
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * std::ptrdiff_t(n), 9);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d x = tb * board[i].homogeneous();
    const Eigen::Vector3d p = tp * pixels[i].homogeneous();
    a.block<1, 3>(2 * std::ptrdiff_t(i), 0) = x.transpose();
    a.block<1, 3>(2 * std::ptrdiff_t(i), 6) = -p.x() / p.z() * x.transpose();
    a.block<1, 3>(2 * std::ptrdiff_t(i) + 1, 3) = x.transpose();
    a.block<1, 3>(2 * std::ptrdiff_t(i) + 1, 6) = -p.y() / p.z() * x.transpose();
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeFullV);
  const Eigen::VectorXd& s = svd.singularValues();
  if (s[7] < 1e-9 * s[0]) throw InputError("homography: the board points lie on one line");
  const Eigen::VectorXd h = svd.matrixV().col(8);
  Eigen::Matrix3d h_normalized;
  h_normalized << h.segment<3>(0).transpose(), h.segment<3>(3).transpose(), h.segment<3>(6).transpose();
  Eigen::Matrix3d homography = tp.inverse() * h_normalized * tb;
  return homography / homography(2, 2);
}

Eigen::Matrix3d IntrinsicsFromHomographies(const std::vector<Eigen::Matrix3d>& homographies, int width_px,
                                           int height_px) {
  if (homographies.size() < 2) throw InputError("Zhang's closed form: at least 2 views are needed");
  // Pixels scaled to about [-1, 1] keep the 6 unknowns of b of one order: K' = N K.
  const double scale = 2.0 / (width_px + height_px);
  Eigen::Matrix3d n;
  n << scale, 0, -scale * width_px / 2.0, 0, scale, -scale * height_px / 2.0, 0, 0, 1;
  Eigen::MatrixXd v(2 * std::ptrdiff_t(homographies.size()) + 1, 6);
  for (std::size_t i = 0; i < homographies.size(); ++i) {
    Eigen::Matrix3d h = n * homographies[i];
    h /= h.norm();
    v.row(2 * std::ptrdiff_t(i)) = V(h, 0, 1);
    v.row(2 * std::ptrdiff_t(i) + 1) = V(h, 0, 0) - V(h, 1, 1);
  }
  v.row(v.rows() - 1) << 0, 1, 0, 0, 0, 0;  // zero skew: B12 = 0
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(v, Eigen::ComputeFullV);
  Eigen::Matrix<double, 6, 1> b = svd.matrixV().col(5);
  if (b[0] < 0) b = -b;  // B is positive definite up to scale
  const double b11 = b[0], b12 = b[1], b22 = b[2], b13 = b[3], b23 = b[4], b33 = b[5];
  // Zhang's appendix B.
  const double d = b11 * b22 - b12 * b12;
  const double v0 = (b12 * b13 - b11 * b23) / d;
  const double lambda = b33 - (b13 * b13 + v0 * (b12 * b13 - b11 * b23)) / b11;
  const double alpha = std::sqrt(lambda / b11), beta = std::sqrt(lambda * b11 / d);
  const double gamma = -b12 * alpha * alpha * beta / lambda;
  const double u0 = gamma * v0 / beta - b13 * alpha * alpha / lambda;
  if (!(d > 0 && lambda / b11 > 0 && std::isfinite(alpha) && std::isfinite(beta)))
    throw InputError("Zhang's closed form: the views do not determine the camera; tilt the board differently in each view");
  Eigen::Matrix3d k_normalized;
  k_normalized << alpha, gamma, u0, 0, beta, v0, 0, 0, 1;
  Eigen::Matrix3d k = n.inverse() * k_normalized;
  k(0, 1) = 0;  // zero skew (it is 0 up to rounding)
  return k / k(2, 2);
}

Eigen::Isometry3d PoseFromHomography(const Eigen::Matrix3d& k, const Eigen::Matrix3d& homography) {
  const Eigen::Matrix3d m = k.inverse() * homography;
  double lambda = 1 / m.col(0).norm();
  if (m(2, 2) * lambda < 0) lambda = -lambda;  // the board in front: t_z > 0
  const Eigen::Vector3d r1 = lambda * m.col(0), r2 = lambda * m.col(1);
  Eigen::Matrix3d r;
  r << r1, r2, r1.cross(r2);
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(r, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = svd.matrixU() * svd.matrixV().transpose();
  pose.translation() = lambda * m.col(2);
  return pose;
}

namespace {

// With a narrow field (the default rig's 16 mm lens sees +- 12 degrees) r^6 hardly changes
// over the picture, and k3 trades with k1, k2 (on 16 simulated views k3 came out 4.6 +- 5 with
// k2 -0.41 for a true 0 and 0.09): the distortion is then off by 0.2 px at the picture's
// corners although every point fits. So k3 is kept only when the views measure it (|k3| over
// 3 standard deviations), else it is held at 0 and the rest refined again.
CameraRefinement RefineWithMeasurableK3(const std::vector<CalibrationView>& views, const CameraRefinement& start) {
  CameraRefinement refined = RefineCamera(views, start.camera, start.camera_from_target);
  if (std::abs(refined.camera.distortion[4]) > 3 * refined.intrinsics_std[8]) return refined;
  CameraRefinementOptions without_k3;
  without_k3.fix_k3 = true;
  CameraIntrinsics camera = refined.camera;
  camera.distortion[4] = 0;
  return RefineCamera(views, camera, refined.camera_from_target, without_k3);
}

}  // namespace

CameraCalibrationResult CalibratePlanarCamera(const std::vector<CalibrationView>& views,
                                              const CameraCalibrationOptions& options) {
  if (const std::string problem = options.Validate(); !problem.empty())
    throw InputError("camera calibration options: " + problem);
  CheckPlanarViews(views);
  std::vector<Eigen::Matrix3d> homographies;
  for (const auto& view : views) homographies.push_back(EstimateHomography(view.x_in_target_mm, view.pixels));
  const Eigen::Matrix3d k = IntrinsicsFromHomographies(homographies, options.width_px, options.height_px);
  CameraIntrinsics start;
  start.width_px = options.width_px, start.height_px = options.height_px;
  start.fx_px = k(0, 0), start.fy_px = k(1, 1), start.cx_px = k(0, 2), start.cy_px = k(1, 2);
  std::vector<Eigen::Isometry3d> poses;
  for (const auto& h : homographies) poses.push_back(PoseFromHomography(k, h));

  CameraCalibrationResult result;
  result.initial_method = "Zhang's closed form (all views, no distortion)";
  // The closed form's own figure: its reprojection error before any refinement.
  double sum = 0;
  std::size_t count = 0;
  for (std::size_t v = 0; v < views.size(); ++v)
    for (std::size_t i = 0; i < views[v].pixels.size(); ++i, ++count)
      sum += (ProjectToPixel(start, poses[v] * views[v].x_in_target_mm[i]) - views[v].pixels[i]).squaredNorm();
  result.linear_rms_px = std::sqrt(sum / double(count));
  result.linear_m << k * poses[0].matrix().block<3, 1>(0, 0), k * poses[0].matrix().block<3, 1>(0, 1),
      Eigen::Vector3d::Zero(), k * poses[0].translation();

  // First without distortion (the closed form's model), then with it: the joint problem then
  // starts near its minimum.
  CameraRefinementOptions pinhole;
  pinhole.distortion = false;
  pinhole.max_iterations = 20;
  const CameraRefinement first = RefineCamera(views, start, poses, pinhole);
  const CameraRefinement refined = RefineWithMeasurableK3(views, first);
  result.camera = refined.camera;
  result.rms_px = refined.rms_px;
  result.intrinsics_std = refined.intrinsics_std;
  result.camera_from_world = refined.camera_from_target[0];
  result.coverage = ImageCoverage(views, options);
  for (std::size_t v = 0; v < views.size(); ++v) {
    ViewReport report;
    report.name = views[v].name;
    report.camera_from_target = refined.camera_from_target[v];
    double sq = 0;
    for (std::size_t i = 0; i < views[v].pixels.size(); ++i) {
      report.residuals_px.push_back(views[v].pixels[i] -
                                    ProjectToPixel(refined.camera, refined.camera_from_target[v] * views[v].x_in_target_mm[i]));
      sq += report.residuals_px.back().squaredNorm();
    }
    report.rms_px = std::sqrt(sq / double(views[v].pixels.size()));
    result.views.push_back(std::move(report));
  }
  result.message = FlagBadViews(views.size(), options, &result);
  return result;
}

}  // namespace colorscan::core
