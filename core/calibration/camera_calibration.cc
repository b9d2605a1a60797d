#include "core/calibration/camera_calibration.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <sstream>

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "core/common/errors.h"

namespace colorscan::core {
namespace {

// Hartley's normalization: centroid to the origin, mean distance sqrt(dim).
template <int D>
Eigen::Matrix<double, D + 1, D + 1> Normalization(const std::vector<Eigen::Matrix<double, D, 1>>& points) {
  Eigen::Matrix<double, D, 1> mean = Eigen::Matrix<double, D, 1>::Zero();
  for (const auto& p : points) mean += p;
  mean /= double(points.size());
  double spread = 0;
  for (const auto& p : points) spread += (p - mean).norm();
  spread /= double(points.size());
  const double scale = spread > 0 ? std::sqrt(double(D)) / spread : 1.0;
  Eigen::Matrix<double, D + 1, D + 1> t = Eigen::Matrix<double, D + 1, D + 1>::Identity() * scale;
  t(D, D) = 1;
  t.template topRightCorner<D, 1>() = -scale * mean;
  return t;
}

struct OpenCvViews {
  std::vector<std::vector<cv::Point3f>> objects;
  std::vector<std::vector<cv::Point2f>> images;
};

OpenCvViews ToOpenCv(const std::vector<CalibrationView>& views, const std::vector<std::vector<Eigen::Vector2d>>& pixels) {
  OpenCvViews cv_views;
  for (std::size_t v = 0; v < views.size(); ++v) {
    std::vector<cv::Point3f> objects;
    std::vector<cv::Point2f> images;
    for (std::size_t i = 0; i < views[v].x_in_target_mm.size(); ++i) {
      const auto& x = views[v].x_in_target_mm[i];
      objects.emplace_back(float(x.x()), float(x.y()), float(x.z()));
      images.emplace_back(float(pixels[v][i].x()), float(pixels[v][i].y()));
    }
    cv_views.objects.push_back(std::move(objects));
    cv_views.images.push_back(std::move(images));
  }
  return cv_views;
}

struct Refined {
  cv::Mat k, dist;
  std::vector<cv::Mat> rvecs, tvecs;
  cv::Mat std_intrinsics, per_view_rms;
  double rms = 0;
};

Refined Refine(const OpenCvViews& v, const CameraCalibrationOptions& options, const cv::Mat& k0, const cv::Mat& dist0) {
  Refined r;
  r.k = k0.clone();
  r.dist = dist0.clone();
  cv::Mat std_extrinsics;
  const cv::TermCriteria stop(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 200, 1e-12);
  r.rms = cv::calibrateCamera(v.objects, v.images, cv::Size(options.width_px, options.height_px), r.k, r.dist,
                              r.rvecs, r.tvecs, r.std_intrinsics, std_extrinsics, r.per_view_rms,
                              cv::CALIB_USE_INTRINSIC_GUESS, stop);
  if (!std::isfinite(r.rms)) throw RuntimeError("camera calibration: the refinement did not converge");
  return r;
}

// The image of a circle's centre is not the centre of the circle's image (an ellipse): the
// difference, for the current camera, removed from each measured centre.
std::vector<std::vector<Eigen::Vector2d>> RemoveCircleBias(const std::vector<CalibrationView>& views,
                                                          const Refined& r) {
  std::vector<std::vector<Eigen::Vector2d>> corrected;
  for (std::size_t v = 0; v < views.size(); ++v) {
    const CalibrationView& view = views[v];
    std::vector<Eigen::Vector2d> pixels = view.pixels;
    for (std::size_t i = 0; i < pixels.size() && i < view.circle_normals.size(); ++i) {
      const Eigen::Vector3d n = view.circle_normals[i].normalized();
      const Eigen::Vector3d e1 = n.unitOrthogonal(), e2 = n.cross(e1);
      std::vector<cv::Point3f> rim{cv::Point3f(float(view.x_in_target_mm[i].x()), float(view.x_in_target_mm[i].y()),
                                               float(view.x_in_target_mm[i].z()))};
      for (int k = 0; k < 72; ++k) {
        const double a = 2 * M_PI * k / 72;
        const Eigen::Vector3d p = view.x_in_target_mm[i] + view.circle_radius_mm * (std::cos(a) * e1 + std::sin(a) * e2);
        rim.emplace_back(float(p.x()), float(p.y()), float(p.z()));
      }
      std::vector<cv::Point2f> projected;
      cv::projectPoints(rim, r.rvecs[v], r.tvecs[v], r.k, r.dist, projected);
      const cv::RotatedRect ellipse = cv::fitEllipseDirect(std::vector<cv::Point2f>(projected.begin() + 1, projected.end()));
      pixels[i] -= Eigen::Vector2d(ellipse.center.x - projected[0].x, ellipse.center.y - projected[0].y);
    }
    corrected.push_back(std::move(pixels));
  }
  return corrected;
}

}  // namespace

double ImageCoverage(const std::vector<CalibrationView>& views, const CameraCalibrationOptions& options) {
  std::set<int> cells;
  const int n = options.coverage_cells;
  for (const auto& view : views)
    for (const auto& p : view.pixels) {
      const int cu = std::clamp(int(p.x() / options.width_px * n), 0, n - 1);
      const int cv = std::clamp(int(p.y() / options.height_px * n), 0, n - 1);
      cells.insert(cv * n + cu);
    }
  return double(cells.size()) / (n * n);
}

namespace {

Eigen::Isometry3d PoseFromRodrigues(const cv::Mat& rvec, const cv::Mat& tvec) {
  cv::Mat rotation;
  cv::Rodrigues(rvec, rotation);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) pose.linear()(r, c) = rotation.at<double>(r, c);
    pose.translation()[r] = tvec.at<double>(r);
  }
  return pose;
}

void CheckViews(const std::vector<CalibrationView>& views) {
  if (views.empty()) throw InputError("camera calibration: no views");
  for (const auto& view : views) {
    if (view.pixels.size() != view.x_in_target_mm.size())
      throw InputError("camera calibration: " + view.name + ": as many pixels as target points are needed");
    if (view.pixels.size() < 6) throw InputError("camera calibration: " + view.name + ": fewer than 6 points");
  }
}

}  // namespace

std::string CameraCalibrationOptions::Validate() const {
  if (width_px <= 0 || height_px <= 0) return "width_px, height_px: the picture size, above 0";
  if (!(flag_view_factor >= 1)) return "flag_view_factor: at least 1";
  if (!(flag_view_min_px >= 0)) return "flag_view_min_px: at least 0";
  if (coverage_cells < 1) return "coverage_cells: at least 1";
  return {};
}

Eigen::Matrix<double, 3, 4> SolveProjectionLinear(const std::vector<Eigen::Vector3d>& x_in_target_mm,
                                                  const std::vector<Eigen::Vector2d>& pixels) {
  const std::size_t n = x_in_target_mm.size();
  if (n < 6 || pixels.size() != n) throw InputError("Eq. (4): needs at least 6 points, each with its pixel");
  const Eigen::Matrix4d t3 = Normalization<3>(x_in_target_mm);
  const Eigen::Matrix3d t2 = Normalization<2>(pixels);
  // Per point: [X^T 0 -u X^T; 0 X^T -v X^T] m = 0, the two rows of Eq. (4) with lambda eliminated.
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * n, 12);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector4d x = t3 * x_in_target_mm[i].homogeneous();
    const Eigen::Vector3d p = t2 * pixels[i].homogeneous();
    a.block<1, 4>(2 * i, 0) = x.transpose();
    a.block<1, 4>(2 * i, 8) = -p.x() * x.transpose();
    a.block<1, 4>(2 * i + 1, 4) = x.transpose();
    a.block<1, 4>(2 * i + 1, 8) = -p.y() * x.transpose();
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeFullV);
  const Eigen::VectorXd& s = svd.singularValues();
  if (s[10] < 1e-9 * s[0]) throw InputError("Eq. (4): the points lie on one plane or line; a 3D target is needed");
  const Eigen::VectorXd m_normalized = svd.matrixV().col(11);
  Eigen::Matrix<double, 3, 4> m_hat;
  m_hat << m_normalized.segment<4>(0).transpose(), m_normalized.segment<4>(4).transpose(),
      m_normalized.segment<4>(8).transpose();
  Eigen::Matrix<double, 3, 4> m = t2.inverse() * m_hat * t3;
  m /= m.block<1, 3>(2, 0).norm();
  if (m.row(2).dot(x_in_target_mm[0].homogeneous()) < 0) m = -m;  // the target lies in front
  return m;
}

void DecomposeProjection(const Eigen::Matrix<double, 3, 4>& m, Eigen::Matrix3d* k, Eigen::Isometry3d* camera_from_world) {
  const Eigen::Matrix3d a = m.leftCols<3>();
  // A A^T = K K^T; with (A A^T)^-1 = L L^T (Cholesky), K = L^-T is upper triangular.
  const Eigen::Matrix3d l = Eigen::LLT<Eigen::Matrix3d>((a * a.transpose()).inverse()).matrixL();
  Eigen::Matrix3d kk = l.transpose().inverse();
  const double scale = kk(2, 2);
  kk /= scale;
  const Eigen::Matrix<double, 3, 4> rt = kk.inverse() * m / scale;
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(rt.leftCols<3>(), Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = svd.matrixU() * svd.matrixV().transpose();
  pose.translation() = rt.col(3);
  *k = kk;
  *camera_from_world = pose;
}

CameraCalibrationResult CalibrateCamera(const std::vector<CalibrationView>& views, const CameraCalibrationOptions& options) {
  if (const std::string problem = options.Validate(); !problem.empty())
    throw InputError("camera calibration options: " + problem);
  CheckViews(views);
  CameraCalibrationResult result;
  result.linear_m = SolveProjectionLinear(views[0].x_in_target_mm, views[0].pixels);
  double sum = 0;
  for (std::size_t i = 0; i < views[0].pixels.size(); ++i) {
    const Eigen::Vector3d p = result.linear_m * views[0].x_in_target_mm[i].homogeneous();
    sum += (p.hnormalized() - views[0].pixels[i]).squaredNorm();
  }
  result.linear_rms_px = std::sqrt(sum / views[0].pixels.size());
  Eigen::Matrix3d k_linear;
  Eigen::Isometry3d pose_linear;
  DecomposeProjection(result.linear_m, &k_linear, &pose_linear);

  cv::Mat k0 = (cv::Mat_<double>(3, 3) << k_linear(0, 0), 0, k_linear(0, 2), 0, k_linear(1, 1), k_linear(1, 2), 0, 0, 1);
  std::vector<std::vector<Eigen::Vector2d>> pixels;
  for (const auto& view : views) pixels.push_back(view.pixels);
  Refined refined = Refine(ToOpenCv(views, pixels), options, k0, cv::Mat::zeros(5, 1, CV_64F));
  const bool circles = options.correct_circle_bias &&
                       std::any_of(views.begin(), views.end(), [](const auto& v) { return v.circle_radius_mm > 0; });
  // The bias depends on the camera being estimated: correct, refine, and correct again with
  // the better camera (it settles within a few rounds).
  for (int round = 0; circles && round < 3; ++round) {
    pixels = RemoveCircleBias(views, refined);
    refined = Refine(ToOpenCv(views, pixels), options, refined.k, refined.dist);
  }

  CameraIntrinsics& c = result.camera;
  c.width_px = options.width_px;
  c.height_px = options.height_px;
  c.fx_px = refined.k.at<double>(0, 0), c.fy_px = refined.k.at<double>(1, 1);
  c.cx_px = refined.k.at<double>(0, 2), c.cy_px = refined.k.at<double>(1, 2);
  for (int i = 0; i < 5; ++i) c.distortion[i] = refined.dist.at<double>(i);
  for (int i = 0; i < 9 && i < refined.std_intrinsics.rows; ++i) result.intrinsics_std[i] = refined.std_intrinsics.at<double>(i);
  result.rms_px = refined.rms;
  result.camera_from_world = PoseFromRodrigues(refined.rvecs[0], refined.tvecs[0]);
  result.coverage = ImageCoverage(views, options);

  for (std::size_t v = 0; v < views.size(); ++v) {
    ViewReport report;
    report.name = views[v].name;
    report.camera_from_target = PoseFromRodrigues(refined.rvecs[v], refined.tvecs[v]);
    std::vector<cv::Point2f> projected;
    cv::projectPoints(ToOpenCv({views[v]}, {pixels[v]}).objects[0], refined.rvecs[v], refined.tvecs[v], refined.k,
                      refined.dist, projected);
    double sq = 0;
    for (std::size_t i = 0; i < projected.size(); ++i) {
      report.residuals_px.push_back(pixels[v][i] - Eigen::Vector2d(projected[i].x, projected[i].y));
      sq += report.residuals_px.back().squaredNorm();
    }
    report.rms_px = std::sqrt(sq / projected.size());
    result.views.push_back(std::move(report));
  }
  result.message = FlagBadViews(views.size(), options, &result);
  return result;
}

std::string FlagBadViews(std::size_t view_count, const CameraCalibrationOptions& options,
                         CameraCalibrationResult* result) {
  std::vector<double> sorted;
  for (const auto& view : result->views) sorted.push_back(view.rms_px);
  std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(sorted.size() / 2), sorted.end());
  const double median = sorted.empty() ? 0 : sorted[sorted.size() / 2];
  int flagged = 0;
  for (auto& view : result->views) {
    view.flagged = view.rms_px > options.flag_view_factor * median && view.rms_px > options.flag_view_min_px;
    flagged += view.flagged;
  }
  std::ostringstream message;
  message << view_count << " view(s), RMS " << result->rms_px << " px, coverage " << 100 * result->coverage << " %";
  if (flagged) message << ", " << flagged << " view(s) flagged: retake them";
  return message.str();
}

Eigen::Isometry3d EstimateTargetPose(const CameraIntrinsics& camera, const CalibrationView& view) {
  if (view.x_in_target_mm.size() < 6 || view.pixels.size() != view.x_in_target_mm.size())
    throw InputError("target pose: " + view.name + " has " + std::to_string(view.pixels.size()) +
                     " point(s); at least 6 are needed");
  Refined r;
  r.k = (cv::Mat_<double>(3, 3) << camera.fx_px, 0, camera.cx_px, 0, camera.fy_px, camera.cy_px, 0, 0, 1);
  r.dist = cv::Mat(5, 1, CV_64F);
  for (int i = 0; i < 5; ++i) r.dist.at<double>(i) = camera.distortion[i];
  std::vector<std::vector<Eigen::Vector2d>> pixels{view.pixels};
  r.rvecs.assign(1, cv::Mat()), r.tvecs.assign(1, cv::Mat());
  // As in the calibration: the pose, then the circles' bias for that pose removed, again.
  for (int round = 0; round < 4; ++round) {
    const OpenCvViews v = ToOpenCv({view}, pixels);
    if (!cv::solvePnP(v.objects[0], v.images[0], r.k, r.dist, r.rvecs[0], r.tvecs[0], round > 0, cv::SOLVEPNP_ITERATIVE))
      throw RuntimeError("target pose: " + view.name + ": the pose could not be found");
    if (view.circle_radius_mm <= 0) break;
    pixels = RemoveCircleBias({view}, r);
  }
  return PoseFromRodrigues(r.rvecs[0], r.tvecs[0]);
}

}  // namespace colorscan::core
