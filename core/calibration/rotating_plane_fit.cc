#include "core/calibration/rotating_plane_fit.h"

#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/SVD>

namespace colorscan::core {
namespace {

// Axis point (3), axis direction (3), angle at zero (1), angle per step (1), then the eight
// microstep terms (radians) when the guess has a microstep correction.
constexpr int kGeometryParams = 8, kMicrostepParams = 8;
using Params = Eigen::VectorXd;

// Parameters relative to the guess: the angle at zero turns the guess's normal about the axis.
RotatingPlaneModel ModelOf(const Params& x, const RotatingPlaneModel& guess) {
  RotatingPlaneModel m;
  m.axis_point_mm = x.segment<3>(0);
  m.axis_dir = x.segment<3>(3).normalized();
  Eigen::Vector3d n0 = guess.plane_at_zero.head<3>();
  n0 = (n0 - n0.dot(m.axis_dir) * m.axis_dir).normalized();
  n0 = Eigen::AngleAxisd(x[6], m.axis_dir) * n0;
  m.plane_at_zero << n0, -n0.dot(m.axis_point_mm);
  m.step_deg = x[7] * 180 / M_PI;
  m.first_step = guess.first_step;
  m.microsteps_per_full_step = guess.microsteps_per_full_step;
  for (int i = 0; i < kMicrostepParams && x.size() > kGeometryParams; ++i)
    m.microstep_terms_deg[i] = x[kGeometryParams + i] * 180 / M_PI;
  return m;
}

Eigen::VectorXd Residuals(const std::vector<StepPoints>& steps, const RotatingPlaneModel& m, std::size_t count) {
  Eigen::VectorXd r(count);
  std::size_t i = 0;
  for (const auto& s : steps) {
    const Eigen::Vector4d plane = m.PlaneAtStep(s.step);
    for (const auto& p : s.points_mm) r[i++] = plane.head<3>().dot(p) + plane[3];
  }
  return r;
}

}  // namespace

std::optional<RotatingPlaneModel> GuessRotatingPlane(const std::vector<int>& steps,
                                                     const std::vector<Eigen::Vector4d>& planes) {
  if (planes.size() < 2 || steps.size() != planes.size()) return std::nullopt;
  const int n = int(planes.size());
  Eigen::MatrixXd normals(n, 3);
  for (int k = 0; k < n; ++k) normals.row(k) = planes[k].head<3>().transpose();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(normals, Eigen::ComputeFullV);
  Eigen::Vector3d axis = svd.matrixV().col(2);
  // Orient the axis so that the angle grows with the step.
  const Eigen::Vector3d n_first = planes.front().head<3>(), n_last = planes.back().head<3>();
  if (n_first.cross(n_last).dot(axis) * (steps.back() - steps.front()) < 0) axis = -axis;
  // The point on the axis: every plane holds it (n_k . p + d_k = 0), and it is the one nearest
  // the origin along the axis (a . p = 0).
  Eigen::MatrixXd a(n + 1, 3);
  Eigen::VectorXd b(n + 1);
  for (int k = 0; k < n; ++k) a.row(k) = planes[k].head<3>().transpose(), b[k] = -planes[k][3];
  a.row(n) = axis.transpose(), b[n] = 0;
  const Eigen::Vector3d point = (a.transpose() * a).ldlt().solve(a.transpose() * b);
  // The normals' angles about the axis, from the first one, against the step: a line.
  const Eigen::Vector3d ref = (n_first - n_first.dot(axis) * axis).normalized();
  const Eigen::Vector3d ref_90 = axis.cross(ref);
  double sk = 0, st = 0, skk = 0, skt = 0;
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d nk = planes[k].head<3>();
    const double theta = std::atan2(nk.dot(ref_90), nk.dot(ref));
    sk += steps[k], st += theta, skk += double(steps[k]) * steps[k], skt += steps[k] * theta;
  }
  const double denominator = n * skk - sk * sk;
  if (std::abs(denominator) < 1e-12) return std::nullopt;
  const double slope = (n * skt - sk * st) / denominator;
  const double theta_at_zero = (st - slope * sk) / n;
  RotatingPlaneModel m;
  m.axis_point_mm = point;
  m.axis_dir = axis;
  const Eigen::Vector3d n0 = Eigen::AngleAxisd(theta_at_zero, axis) * ref;
  m.plane_at_zero << n0, -n0.dot(point);
  m.step_deg = slope * 180 / M_PI;
  m.first_step = steps.front();
  return m;
}

RotatingPlaneModel FitRotatingPlane(const std::vector<StepPoints>& steps, const RotatingPlaneModel& guess,
                                    double* rms_mm) {
  std::size_t count = 0;
  for (const auto& s : steps) count += s.points_mm.size();
  const int params = kGeometryParams + (guess.microsteps_per_full_step > 0 ? kMicrostepParams : 0);
  Params x = Params::Zero(params);
  x.head<8>() << guess.axis_point_mm, guess.axis_dir, 0, guess.step_deg * M_PI / 180;
  for (int i = kGeometryParams; i < params; ++i) x[i] = guess.microstep_terms_deg[i - kGeometryParams] * M_PI / 180;
  Eigen::VectorXd r = Residuals(steps, ModelOf(x, guess), count);
  double cost = r.squaredNorm(), lambda = 1e-3;
  std::vector<double> h = {1e-4, 1e-4, 1e-4, 1e-7, 1e-7, 1e-7, 1e-8, 1e-10};
  h.resize(params, 1e-8);  // the microstep terms (radians)
  for (int iteration = 0; iteration < 50 && count > 0; ++iteration) {
    Eigen::MatrixXd jacobian(count, params);
    for (int p = 0; p < params; ++p) {
      Params plus = x, minus = x;
      plus[p] += h[p], minus[p] -= h[p];
      jacobian.col(p) = (Residuals(steps, ModelOf(plus, guess), count) - Residuals(steps, ModelOf(minus, guess), count)) /
                        (2 * h[p]);
    }
    const Eigen::MatrixXd jtj = jacobian.transpose() * jacobian;
    const Eigen::VectorXd jtr = jacobian.transpose() * r;
    bool improved = false;
    for (int attempt = 0; attempt < 10 && !improved; ++attempt) {
      // Damping on the diagonal, plus a little everywhere: the axis point may slide along the
      // axis and the axis direction may scale without changing the planes (gauge freedoms).
      Eigen::MatrixXd damped = jtj;
      for (int p = 0; p < params; ++p) damped(p, p) += lambda * jtj(p, p) + 1e-12 * jtj.trace();
      const Params delta = -damped.ldlt().solve(jtr);
      Params trial = x + delta;
      trial.segment<3>(3).normalize();
      const Eigen::VectorXd r_trial = Residuals(steps, ModelOf(trial, guess), count);
      if (r_trial.squaredNorm() < cost) {
        improved = true;
        const double gain = cost - r_trial.squaredNorm();
        x = trial, r = r_trial, cost = r_trial.squaredNorm(), lambda = std::max(lambda / 10, 1e-12);
        if (gain < 1e-14 * (1 + cost)) iteration = 1 << 20;  // converged
      } else {
        lambda *= 10;
      }
    }
    if (!improved) break;
  }
  if (rms_mm) *rms_mm = count ? std::sqrt(cost / double(count)) : 0;
  return ModelOf(x, guess);
}

}  // namespace colorscan::core
