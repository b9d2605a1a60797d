#include "core/calibration/turntable_fit.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>

#include "core/common/errors.h"

namespace colorscan::core {
namespace {

constexpr double kDeg = 180 / M_PI;
constexpr int kParams = 11;  // direction (2), point (2), angle per step, the target's pose at step 0 (6)

struct Estimate {
  Eigen::Vector3d dir, point;
  double deg_per_step = 0;
  Eigen::Isometry3d home = Eigen::Isometry3d::Identity();  // world from target at step 0
};

// Two unit vectors across `d`.
void Across(const Eigen::Vector3d& d, Eigen::Vector3d* e1, Eigen::Vector3d* e2) {
  *e1 = d.unitOrthogonal();
  *e2 = d.cross(*e1);
}

// The estimate moved by `delta` (the parameters of the linearisation around `e`).
Estimate Moved(const Estimate& e, const Eigen::Matrix<double, kParams, 1>& delta) {
  Eigen::Vector3d e1, e2;
  Across(e.dir, &e1, &e2);
  Estimate m = e;
  m.dir = (e.dir + delta[0] * e1 + delta[1] * e2).normalized();
  m.point = e.point + delta[2] * e1 + delta[3] * e2;
  m.deg_per_step = e.deg_per_step + delta[4];
  const Eigen::Vector3d w = delta.segment<3>(5);
  const Eigen::Matrix3d turn = w.norm() > 0 ? Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix()
                                            : Eigen::Matrix3d::Identity();
  m.home.linear() = turn * e.home.linear();
  m.home.translation() = e.home.translation() + delta.segment<3>(8);
  return m;
}

Eigen::Isometry3d Predicted(const Estimate& e, int step) {
  return RotationAboutAxis(e.point, e.dir, e.deg_per_step * step) * e.home;
}

Eigen::VectorXd Residuals(const Estimate& e, const std::vector<TurntableView>& views) {
  std::size_t count = 0;
  for (const auto& v : views) count += 3 * v.target_points_mm.size();
  Eigen::VectorXd r(count);
  std::size_t at = 0;
  for (const auto& v : views) {
    const Eigen::Isometry3d predicted = Predicted(e, v.step);
    for (const auto& x : v.target_points_mm) {
      r.segment<3>(at) = predicted * x - v.world_from_target * x;
      at += 3;
    }
  }
  return r;
}

// The turn of `motion` about `dir`, signed, in (-180, 180] degrees.
double SignedTurnDeg(const Eigen::Isometry3d& motion, const Eigen::Vector3d& dir) {
  const Eigen::AngleAxisd aa(motion.linear());
  return aa.angle() * kDeg * (aa.axis().dot(dir) >= 0 ? 1 : -1);
}

double Unwrapped(double turn_deg, double expected_deg) {
  return turn_deg + 360 * std::round((expected_deg - turn_deg) / 360);
}

// The closed-form start: the direction from the views' relative rotations, the angle per step
// from the turns unwrapped view by view (nearest step first, so a view one full turn on is
// placed on the right turn), the point from (I - R) c = t of each relative motion.
Estimate Start(const std::vector<TurntableView>& views) {
  const TurntableView& ref = views.front();
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const auto& v : views) {
    const Eigen::AngleAxisd aa((v.world_from_target * ref.world_from_target.inverse()).linear());
    scatter += aa.angle() * aa.angle() * aa.axis() * aa.axis().transpose();
  }
  Estimate e;
  e.dir = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvectors().col(2);
  std::vector<std::size_t> order(views.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::abs(views[a].step - ref.step) < std::abs(views[b].step - ref.step);
  });
  double sum_turn_step = 0, sum_step2 = 0, slope = 0;
  for (const std::size_t k : order) {
    const double steps = views[k].step - ref.step;
    if (steps == 0) continue;
    double turn = SignedTurnDeg(views[k].world_from_target * ref.world_from_target.inverse(), e.dir);
    if (sum_step2 > 0) turn = Unwrapped(turn, slope * steps);
    sum_turn_step += turn * steps, sum_step2 += steps * steps;
    slope = sum_turn_step / sum_step2;
  }
  if (slope < 0) {  // a positive step turns right-handed about dir
    e.dir = -e.dir;
    slope = -slope;
  }
  e.deg_per_step = slope;
  Eigen::MatrixXd a(3 * views.size() + 1, 3);
  Eigen::VectorXd b(3 * views.size() + 1);
  for (std::size_t k = 0; k < views.size(); ++k) {
    const Eigen::Isometry3d motion = views[k].world_from_target * ref.world_from_target.inverse();
    a.block<3, 3>(3 * k, 0) = Eigen::Matrix3d::Identity() - motion.linear();
    b.segment<3>(3 * k) = motion.translation();
  }
  a.row(3 * views.size()) = e.dir.transpose();  // the point nearest the origin
  b(3 * views.size()) = 0;
  e.point = a.colPivHouseholderQr().solve(b);
  e.home = RotationAboutAxis(e.point, e.dir, -e.deg_per_step * ref.step) * ref.world_from_target;
  return e;
}

Eigen::MatrixXd Jacobian(const Estimate& e, const std::vector<TurntableView>& views, const Eigen::VectorXd& r0) {
  Eigen::MatrixXd j(r0.size(), kParams);
  for (int p = 0; p < kParams; ++p) {
    Eigen::Matrix<double, kParams, 1> delta = Eigen::Matrix<double, kParams, 1>::Zero();
    const double h = p == 4 ? 1e-9 : 1e-6;  // the angle per step is small: its own step size
    delta[p] = h;
    j.col(p) = (Residuals(Moved(e, delta), views) - r0) / h;
  }
  return j;
}

void CheckViews(const std::vector<TurntableView>& views) {
  if (views.size() < 3) throw InputError("turntable fit: at least 3 views are needed (got " + std::to_string(views.size()) + ")");
  for (const auto& v : views)
    if (v.target_points_mm.empty()) throw InputError("turntable fit: " + v.name + " has no target points");
  const bool one_step = std::all_of(views.begin(), views.end(), [&](const auto& v) { return v.step == views[0].step; });
  if (one_step) throw InputError("turntable fit: every view is at the same turntable step (the axis needs turns)");
}

// Per view: RMS distance, measured turn and its residual; names views beyond the limit.
void ReportViews(const Estimate& e, const std::vector<TurntableView>& views, const TurntableFitOptions& o,
                 TurntableFitResult* result) {
  for (const auto& v : views) {
    const Eigen::Isometry3d predicted = Predicted(e, v.step);
    double sum = 0;
    for (const auto& x : v.target_points_mm) sum += (predicted * x - v.world_from_target * x).squaredNorm();
    result->view_rms_mm.push_back(std::sqrt(sum / double(v.target_points_mm.size())));
    const double fitted = e.deg_per_step * v.step;
    const double measured = Unwrapped(SignedTurnDeg(v.world_from_target * e.home.inverse(), e.dir), fitted);
    result->view_angle_deg.push_back(measured);
    result->view_angle_residual_deg.push_back(measured - fitted);
    if (result->view_rms_mm.back() > o.max_view_rms_mm)
      result->bad_views += (result->bad_views.empty() ? "" : ", ") + v.name;
  }
}

double SpanDeg(const std::vector<double>& angles_deg) {
  double low = 1e300, high = -1e300;
  for (const double a : angles_deg) {
    const double wrapped = std::remainder(a, 360.0);
    low = std::min(low, wrapped), high = std::max(high, wrapped);
  }
  return high - low;
}

}  // namespace

TurntableFitResult FitTurntableAxis(const std::vector<TurntableView>& views, const TurntableFitOptions& o) {
  CheckViews(views);
  Estimate e = Start(views);
  Eigen::VectorXd r = Residuals(e, views);
  Eigen::MatrixXd j;
  for (int iteration = 0; iteration < o.max_iterations; ++iteration) {
    j = Jacobian(e, views, r);
    const Eigen::Matrix<double, kParams, 1> delta = (j.transpose() * j).ldlt().solve(-j.transpose() * r);
    const Estimate next = Moved(e, delta);
    const Eigen::VectorXd r_next = Residuals(next, views);
    if (r_next.squaredNorm() > r.squaredNorm()) break;  // converged to the noise
    const bool small = delta.head<4>().cwiseAbs().maxCoeff() < 1e-10 && std::abs(delta[4]) < 1e-13;
    e = next, r = r_next;
    if (small) break;
  }
  j = Jacobian(e, views, r);
  e.point -= e.point.dot(e.dir) * e.dir;
  TurntableFitResult result;
  result.axis.axis_dir = e.dir;
  result.axis.axis_point_mm = e.point;
  result.axis.deg_per_step = e.deg_per_step;
  result.axis.views = int(views.size());
  result.world_from_target_at_zero = e.home;
  const double points = double(r.size()) / 3;
  result.axis.rms_mm = std::sqrt(r.squaredNorm() / points);
  // Covariance sigma^2 (J^T J)^-1, scaled by the points per view: a view's points share its
  // pose error (PnP), so each view counts as one observation, not as its many points.
  const double dof = std::max(1.0, double(r.size()) - kParams);
  const Eigen::MatrixXd covariance =
      (j.transpose() * j).inverse() * (r.squaredNorm() / dof) * (points / double(views.size()));
  const auto largest_sd = [&](int at) {
    return std::sqrt(Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(covariance.block<2, 2>(at, at)).eigenvalues()(1));
  };
  result.axis.axis_dir_sd_deg = largest_sd(0) * kDeg;
  result.axis.axis_point_sd_mm = largest_sd(2);
  result.axis.deg_per_step_sd = std::sqrt(covariance(4, 4));
  ReportViews(e, views, o, &result);
  if (SpanDeg(result.view_angle_deg) < o.min_turn_deg)
    throw InputError("turntable fit: the views span " + std::to_string(SpanDeg(result.view_angle_deg)) +
                     " degrees of turn, at least " + std::to_string(o.min_turn_deg) + " are needed for the axis");
  return result;
}

}  // namespace colorscan::core
