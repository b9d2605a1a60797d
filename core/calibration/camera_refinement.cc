#include "core/calibration/camera_refinement.h"

#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "core/common/errors.h"

namespace colorscan::core {
namespace {

constexpr int kIntrinsics = 9;  // fx fy cx cy k1 k2 p1 p2 k3
constexpr int kPose = 6;        // rotation vector, translation (mm)

Eigen::Matrix3d RotationFromVector(const Eigen::Vector3d& r) {
  const double angle = r.norm();
  if (angle < 1e-15) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, r / angle).toRotationMatrix();
}

Eigen::Vector3d VectorFromRotation(const Eigen::Matrix3d& rotation) {
  const Eigen::AngleAxisd a(rotation);
  return a.angle() * a.axis();
}

CameraIntrinsics CameraFrom(const Eigen::VectorXd& p, const CameraIntrinsics& base) {
  CameraIntrinsics c = base;
  c.fx_px = p[0], c.fy_px = p[1], c.cx_px = p[2], c.cy_px = p[3];
  for (int i = 0; i < 5; ++i) c.distortion[std::size_t(i)] = p[4 + i];
  return c;
}

// Reprojected minus measured, 2 per point, for one view.
void ViewResiduals(const CalibrationView& view, const CameraIntrinsics& camera, const Eigen::Ref<const Eigen::VectorXd>& pose,
                   double* out) {
  const Eigen::Matrix3d rotation = RotationFromVector(pose.head<3>());
  const Eigen::Vector3d t = pose.tail<3>();
  for (std::size_t i = 0; i < view.pixels.size(); ++i) {
    const Eigen::Vector2d e = ProjectToPixel(camera, rotation * view.x_in_target_mm[i] + t) - view.pixels[i];
    out[2 * i] = e.x(), out[2 * i + 1] = e.y();
  }
}

class Problem {
 public:
  Problem(const std::vector<CalibrationView>& views, const CameraIntrinsics& base, const CameraRefinementOptions& options)
      : views_(views), base_(base), options_(options) {
    for (const auto& v : views) {
      offsets_.push_back(rows_);
      rows_ += 2 * int(v.pixels.size());
    }
  }
  int rows() const { return rows_; }
  int params() const { return kIntrinsics + kPose * int(views_.size()); }

  Eigen::VectorXd Residuals(const Eigen::VectorXd& p) const {
    Eigen::VectorXd r(rows_);
    const CameraIntrinsics camera = CameraFrom(p, base_);
    for (std::size_t v = 0; v < views_.size(); ++v)
      ViewResiduals(views_[v], camera, p.segment<kPose>(kIntrinsics + kPose * int(v)), r.data() + offsets_[v]);
    return r;
  }

  // Central differences; a pose moves only its own view's residuals.
  Eigen::MatrixXd Jacobian(const Eigen::VectorXd& p) const {
    Eigen::MatrixXd j = Eigen::MatrixXd::Zero(rows_, params());
    for (int k = 0; k < kIntrinsics; ++k) {
      if (options_.Fixed(k)) continue;
      const double h = k < 4 ? 1e-6 * std::max(1.0, std::abs(p[k])) : 1e-7;
      Eigen::VectorXd plus = p, minus = p;
      plus[k] += h, minus[k] -= h;
      j.col(k) = (Residuals(plus) - Residuals(minus)) / (2 * h);
    }
    for (std::size_t v = 0; v < views_.size(); ++v) {
      const int n = 2 * int(views_[v].pixels.size());
      std::vector<double> plus(static_cast<std::size_t>(n)), minus(static_cast<std::size_t>(n));
      const CameraIntrinsics camera = CameraFrom(p, base_);
      for (int k = 0; k < kPose; ++k) {
        const int col = kIntrinsics + kPose * int(v) + k;
        const double h = k < 3 ? 1e-7 : 1e-6 * std::max(1.0, std::abs(p[col]));
        Eigen::VectorXd pose = p.segment<kPose>(kIntrinsics + kPose * int(v));
        pose[k] += h;
        ViewResiduals(views_[v], camera, pose, plus.data());
        pose[k] -= 2 * h;
        ViewResiduals(views_[v], camera, pose, minus.data());
        for (int r = 0; r < n; ++r) j(offsets_[v] + r, col) = (plus[std::size_t(r)] - minus[std::size_t(r)]) / (2 * h);
      }
    }
    return j;
  }

 private:
  const std::vector<CalibrationView>& views_;
  CameraIntrinsics base_;
  CameraRefinementOptions options_;
  std::vector<int> offsets_;
  int rows_ = 0;
};

}  // namespace

CameraRefinement RefineCamera(const std::vector<CalibrationView>& views, const CameraIntrinsics& camera,
                              const std::vector<Eigen::Isometry3d>& camera_from_target,
                              const CameraRefinementOptions& options) {
  if (views.size() != camera_from_target.size() || views.empty())
    throw InputError("camera refinement: one start pose per view is needed");
  const Problem problem(views, camera, options);
  Eigen::VectorXd p(problem.params());
  p << camera.fx_px, camera.fy_px, camera.cx_px, camera.cy_px, camera.distortion[0], camera.distortion[1],
      camera.distortion[2], camera.distortion[3], camera.distortion[4], Eigen::VectorXd::Zero(kPose * int(views.size()));
  for (std::size_t v = 0; v < views.size(); ++v) {
    p.segment<3>(kIntrinsics + kPose * int(v)) = VectorFromRotation(camera_from_target[v].linear());
    p.segment<3>(kIntrinsics + kPose * int(v) + 3) = camera_from_target[v].translation();
  }
  // Levenberg-Marquardt with Marquardt's scaling (the damping follows diag(J^T J)).
  Eigen::VectorXd r = problem.Residuals(p);
  double cost = r.squaredNorm(), damping = 1e-3;
  Eigen::MatrixXd j = problem.Jacobian(p);
  CameraRefinement out;
  bool converged = false;
  for (; !converged && out.iterations < options.max_iterations; ++out.iterations) {
    const Eigen::MatrixXd jtj = j.transpose() * j;
    const Eigen::VectorXd gradient = j.transpose() * r;
    bool improved = false;
    for (int attempt = 0; attempt < 12 && !improved; ++attempt) {
      Eigen::MatrixXd a = jtj;
      for (int k = 0; k < a.rows(); ++k) a(k, k) += damping * std::max(jtj(k, k), 1e-12);
      const Eigen::VectorXd step = a.ldlt().solve(-gradient);
      const Eigen::VectorXd trial = p + step;
      const Eigen::VectorXd trial_r = problem.Residuals(trial);
      const double trial_cost = trial_r.squaredNorm();
      if (std::isfinite(trial_cost) && trial_cost < cost) {
        const double gain = (cost - trial_cost) / std::max(cost, 1e-300);
        p = trial, r = trial_r, cost = trial_cost;
        damping = std::max(damping / 10, 1e-12);
        improved = true;
        converged = gain < options.relative_tolerance;
      } else {
        damping *= 10;
      }
    }
    if (!improved) break;
    j = problem.Jacobian(p);
  }
  if (!std::isfinite(cost)) throw RuntimeError("camera refinement: the reprojection error is not finite");
  out.camera = CameraFrom(p, camera);
  for (std::size_t v = 0; v < views.size(); ++v) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = RotationFromVector(p.segment<3>(kIntrinsics + kPose * int(v)));
    pose.translation() = p.segment<3>(kIntrinsics + kPose * int(v) + 3);
    out.camera_from_target.push_back(pose);
  }
  out.rms_px = std::sqrt(cost / (problem.rows() / 2));
  // Standard deviations from the covariance sigma^2 (J^T J)^-1, sigma^2 = cost / (residuals - params).
  int fixed = 0;
  for (int k = 0; k < kIntrinsics; ++k) fixed += options.Fixed(k) ? 1 : 0;
  const int free = problem.rows() - problem.params() + fixed;
  if (free > 0) {
    Eigen::MatrixXd jtj = j.transpose() * j;
    for (int k = 0; k < kIntrinsics; ++k)
      if (options.Fixed(k)) jtj(k, k) = 1;  // its column is 0: keep the matrix invertible
    const Eigen::MatrixXd covariance = jtj.inverse() * (cost / free);
    for (int k = 0; k < kIntrinsics; ++k)
      out.intrinsics_std[std::size_t(k)] = options.Fixed(k) ? 0 : std::sqrt(std::max(0.0, covariance(k, k)));
  }
  return out;
}

}  // namespace colorscan::core
