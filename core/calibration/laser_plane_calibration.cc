#include "core/calibration/laser_plane_calibration.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <sstream>

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include "core/camera/camera_model.h"
#include "core/common/errors.h"
#include "core/geometry/evenly_spaced.h"

namespace colorscan::core {
namespace {

constexpr std::size_t kMaxPointsPerStep = 400;  // enough to fix a plane; keeps the sweep fit quick

double Extent(const std::vector<Eigen::Vector3d>& points) {
  if (points.empty()) return 0;
  Eigen::Vector3d low = points[0], high = points[0];
  for (const auto& p : points) low = low.cwiseMin(p), high = high.cwiseMax(p);
  return (high - low).norm();
}

// Whether a point of plane A (across = x) or B (across = y) lies on or near a pit.
bool NearPit(const TwoPlaneTarget& t, double across, double z, double margin_mm) {
  const int column = std::clamp(int(std::lround((across - t.first_column_mm) / t.pitch_mm)), 0, t.columns - 1);
  const int row = std::clamp(int(std::lround((z - t.first_row_mm) / t.pitch_mm)), 0, t.rows - 1);
  const double du = across - (t.first_column_mm + column * t.pitch_mm), dz = z - (t.first_row_mm + row * t.pitch_mm);
  const double reach = t.pit_diameter_mm / 2 + margin_mm;
  return du * du + dz * dz < reach * reach;
}

double Distance(const Eigen::Vector4d& plane, const Eigen::Vector3d& p) { return plane.head<3>().dot(p) + plane[3]; }

std::vector<Eigen::Vector3d> Within(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector4d& plane,
                                    double max_mm) {
  std::vector<Eigen::Vector3d> kept;
  for (const auto& p : points)
    if (std::abs(Distance(plane, p)) <= max_mm) kept.push_back(p);
  return kept;
}

// The lines of one step (one per plate and placement) long enough to count.
std::vector<const std::vector<Eigen::Vector3d>*> StepLines(const std::vector<const TargetLaserPoints*>& entries,
                                                           const LaserPlaneCalibrationOptions& o) {
  std::vector<const std::vector<Eigen::Vector3d>*> lines;
  for (const TargetLaserPoints* e : entries)
    for (const auto* line : {&e->on_a_mm, &e->on_b_mm})
      if (int(line->size()) >= o.min_points_per_plane && Extent(*line) >= o.min_span_mm) lines.push_back(line);
  return lines;
}

// The points' scatter matrix about their centroid.
Eigen::Matrix3d Scatter(const std::vector<Eigen::Vector3d>& points, Eigen::Vector3d* centroid) {
  *centroid = Eigen::Vector3d::Zero();
  for (const auto& p : points) *centroid += p;
  *centroid /= double(points.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const auto& p : points) scatter += (p - *centroid) * (p - *centroid).transpose();
  return scatter;
}

// RMS spread of the points across their main direction, within their plane: zero for points
// on one line, which cannot fix a plane.
double CrossSpread(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d centroid;
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(Scatter(points, &centroid));
  return std::sqrt(std::max(0.0, svd.singularValues()[1]) / double(points.size()));
}

// The plane of a step whose lines (over all placements) are not collinear, fitted twice: the
// second time without the points the first fit found far off (a reflection, a pit's floor).
std::optional<StepPlane> FitStep(int step, const std::vector<const TargetLaserPoints*>& entries,
                                 const LaserPlaneCalibrationOptions& o) {
  const auto lines = StepLines(entries, o);
  if (lines.size() < 2) return {};
  std::vector<Eigen::Vector3d> all;
  for (const auto* line : lines) all.insert(all.end(), line->begin(), line->end());
  if (CrossSpread(all) < o.min_cross_spread_mm) return {};
  StepPlane fit;
  fit.step = step;
  fit.plane = FitPlaneTls(all, &fit.rms_mm);
  const std::vector<Eigen::Vector3d> kept = Within(all, fit.plane, o.max_point_residual_mm);
  if (kept.size() < all.size() && kept.size() >= 3) {
    if (CrossSpread(kept) < o.min_cross_spread_mm) return {};
    fit.plane = FitPlaneTls(kept, &fit.rms_mm);
  }
  for (const auto* line : lines) {
    const int n = int(Within(*line, fit.plane, o.max_point_residual_mm).size());
    if (n < o.min_points_per_plane) continue;
    ++fit.lines;
    const bool on_a = std::any_of(entries.begin(), entries.end(), [&](auto* e) { return line == &e->on_a_mm; });
    (on_a ? fit.points_a : fit.points_b) += n;
  }
  if (fit.lines < 2) return {};
  for (const TargetLaserPoints* e : entries) {
    const auto counted = [&](const std::vector<Eigen::Vector3d>& line) {
      return std::find(lines.begin(), lines.end(), &line) != lines.end();
    };
    fit.crosses_both = fit.crosses_both || (counted(e->on_a_mm) && counted(e->on_b_mm));
  }
  return fit;
}

std::vector<StepPoints> SweepPoints(const std::vector<TargetLaserPoints>& steps, const std::vector<int>& leave_out) {
  std::vector<StepPoints> out;
  for (const auto& s : steps) {
    if (std::find(leave_out.begin(), leave_out.end(), s.step) != leave_out.end()) continue;
    StepPoints p;
    p.step = s.step;
    p.points_mm = EvenlySpaced(s.on_a_mm, kMaxPointsPerStep / 2);
    const auto b = EvenlySpaced(s.on_b_mm, kMaxPointsPerStep / 2);
    p.points_mm.insert(p.points_mm.end(), b.begin(), b.end());
    if (!p.points_mm.empty()) out.push_back(std::move(p));
  }
  return out;
}

// The rotating model from the per-step planes (a guess) and then all points, fitted twice:
// the second time without points farther than the limit from the first fit.
RotatingPlaneModel FitSweep(const std::vector<TargetLaserPoints>& steps, const std::vector<StepPlane>& planes,
                            const std::vector<int>& leave_out, const LaserPlaneCalibrationOptions& o, double* rms_mm) {
  std::vector<int> ks;
  std::vector<Eigen::Vector4d> ps;
  for (const auto& p : planes)
    if (std::find(leave_out.begin(), leave_out.end(), p.step) == leave_out.end()) ks.push_back(p.step), ps.push_back(p.plane);
  const auto guess = GuessRotatingPlane(ks, ps);
  if (!guess) throw RuntimeError("laser calibration: the per-step planes do not turn about an axis");
  std::vector<StepPoints> points = SweepPoints(steps, leave_out);
  RotatingPlaneModel model = FitRotatingPlane(points, *guess, rms_mm);
  for (auto& s : points) {
    const Eigen::Vector4d plane = model.PlaneAtStep(s.step);
    s.points_mm = Within(s.points_mm, plane, o.max_point_residual_mm);
  }
  // The second pass also fits the stepper's microstep error terms (calibration.h), from zero,
  // when the swept steps resolve them: the shortest period (m/2 microsteps) needs steps less
  // than a quarter of a full step apart, else its terms alias (and would mispredict the steps
  // between).
  int stride = 0;
  for (std::size_t i = 1; i < points.size(); ++i) stride = std::gcd(stride, std::abs(points[i].step - points[0].step));
  if (stride > 0 && 4 * stride < o.microsteps_per_full_step) model.microsteps_per_full_step = o.microsteps_per_full_step;
  return FitRotatingPlane(points, model, rms_mm);
}

double RmsTo(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector4d& plane, double max_mm) {
  double sum = 0;
  std::size_t n = 0;
  for (const auto& p : points) {
    const double d = Distance(plane, p);
    if (std::abs(d) > 3 * max_mm) continue;  // a gross outlier would judge neither model
    sum += d * d, ++n;
  }
  return n ? sum / n : 0;
}

}  // namespace

std::string LaserPlaneCalibrationOptions::Validate() const {
  if (!(edge_margin_mm >= 0)) return "edge_margin_mm: at least 0";
  if (!(pit_margin_mm >= 0)) return "pit_margin_mm: at least 0";
  if (min_points_per_plane < 3) return "min_points_per_plane: at least 3";
  if (!(min_span_mm > 0)) return "min_span_mm: above 0";
  if (!(min_cross_spread_mm > 0)) return "min_cross_spread_mm: above 0";
  if (!(max_point_residual_mm > 0)) return "max_point_residual_mm: above 0";
  if (holdout_every < 2) return "holdout_every: at least 2";
  if (microsteps_per_full_step != 0 && (microsteps_per_full_step < 2 || microsteps_per_full_step > 256))
    return "microsteps_per_full_step: 0 (no microstep correction) or from 2 to 256";
  return {};
}

Eigen::Vector4d FitPlaneTls(const std::vector<Eigen::Vector3d>& points, double* rms_mm) {
  Eigen::Vector3d centroid;
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(Scatter(points, &centroid), Eigen::ComputeFullU);
  const Eigen::Vector3d normal = svd.matrixU().col(2);
  if (rms_mm) *rms_mm = std::sqrt(std::max(0.0, svd.singularValues()[2]) / double(points.size()));
  return {normal.x(), normal.y(), normal.z(), -normal.dot(centroid)};
}

TargetLaserPoints LaserPointsOnTarget(const Calibration& camera, const Eigen::Isometry3d& world_from_target,
                                      const TwoPlaneTarget& target, int step, const std::vector<LineSample>& samples,
                                      const LaserPlaneCalibrationOptions& o) {
  TargetLaserPoints out;
  out.step = step;
  // The rays in the target's frame, where its plates are y = 0 and x = 0.
  const Eigen::Isometry3d target_from_camera = world_from_target.inverse() * camera.camera_from_world.inverse();
  const Eigen::Vector3d c = target_from_camera.translation();
  const double m = o.edge_margin_mm;
  for (const auto& s : samples) {
    // Laser pictures are taken through the closed filter: undo its glass's image shift.
    const Eigen::Vector2d pixel = Eigen::Vector2d(s.u_px, double(s.row)) - camera.filter_shift_px;
    const Eigen::Vector3d dir = target_from_camera.linear() * PixelRay(camera.camera, pixel);
    // The ray meets plane A (y = 0) and plane B (x = 0); the camera sees the first hit inside a plate.
    double best_t = 1e300;
    int best_plane = -1;
    for (int plane = 0; plane < 2; ++plane) {
      const int zero_axis = plane == 0 ? 1 : 0, across_axis = 1 - zero_axis;
      if (std::abs(dir[zero_axis]) < 1e-12) continue;
      const double t = -c[zero_axis] / dir[zero_axis];
      const Eigen::Vector3d x = c + t * dir;
      const bool inside = t > 0 && x[across_axis] >= m && x[across_axis] <= target.plane_width_mm - m && x.z() >= m &&
                          x.z() <= target.plane_height_mm - m;
      if (inside && t < best_t) best_t = t, best_plane = plane;
    }
    if (best_plane < 0) continue;
    const Eigen::Vector3d x = c + best_t * dir;
    if (NearPit(target, best_plane == 0 ? x.x() : x.y(), x.z(), o.pit_margin_mm)) continue;
    (best_plane == 0 ? out.on_a_mm : out.on_b_mm).push_back(world_from_target * x);
  }
  return out;
}

LaserPlaneCalibrationResult CalibrateLaserPlanes(const std::vector<TargetLaserPoints>& steps,
                                                 const LaserPlaneCalibrationOptions& o) {
  if (const std::string problem = o.Validate(); !problem.empty()) throw InputError("laser calibration options: " + problem);
  LaserPlaneCalibrationResult result;
  std::map<int, std::vector<const TargetLaserPoints*>> by_step;
  for (const auto& s : steps) by_step[s.step].push_back(&s);
  for (const auto& [step, entries] : by_step) {
    if (auto fit = FitStep(step, entries, o)) {
      // One orientation for all normals, so that they turn smoothly with the step.
      if (!result.per_step.empty() && fit->plane.head<3>().dot(result.per_step.front().plane.head<3>()) < 0)
        fit->plane = -fit->plane;
      result.per_step.push_back(*fit);
    }
  }
  if (result.per_step.size() < 2)
    throw RuntimeError("laser calibration: " + std::to_string(result.per_step.size()) +
                       " step(s) have lines that fix a plane; at least 2 are needed (is the target where the sweep "
                       "crosses its edge? sweep it at more placements)");

  // Held-out steps: every Nth step with a plane, never the first or last (they need neighbours).
  std::vector<int> held_out;
  for (std::size_t i = 1; i + 1 < result.per_step.size(); ++i)
    if (i % o.holdout_every == 1) held_out.push_back(result.per_step[i].step);
  double sq_step = 0, sq_rotating = 0;
  if (!held_out.empty() && result.per_step.size() >= 4) {
    double ignored = 0;
    const RotatingPlaneModel without = FitSweep(steps, result.per_step, held_out, o, &ignored);
    for (std::size_t i = 1; i + 1 < result.per_step.size(); ++i) {
      if (i % o.holdout_every != 1) continue;
      const StepPlane& before = result.per_step[i - 1];
      const StepPlane& after = result.per_step[i + 1];
      const int k = result.per_step[i].step;
      const double w = double(k - before.step) / double(after.step - before.step);
      Eigen::Vector4d interpolated = (1 - w) * before.plane + w * after.plane;
      interpolated /= interpolated.head<3>().norm();
      std::vector<Eigen::Vector3d> points;
      for (const TargetLaserPoints* e : by_step[k]) {
        points.insert(points.end(), e->on_a_mm.begin(), e->on_a_mm.end());
        points.insert(points.end(), e->on_b_mm.begin(), e->on_b_mm.end());
      }
      sq_step += RmsTo(points, interpolated, o.max_point_residual_mm);
      sq_rotating += RmsTo(points, without.PlaneAtStep(k), o.max_point_residual_mm);
    }
    result.holdout_per_step_mm = std::sqrt(sq_step / held_out.size());
    result.holdout_rotating_mm = std::sqrt(sq_rotating / held_out.size());
  }
  const RotatingPlaneModel model = FitSweep(steps, result.per_step, {}, o, &result.rotating_rms_mm);
  const bool rotating = !held_out.empty() && result.holdout_rotating_mm <= result.holdout_per_step_mm;
  result.chosen = rotating ? "rotating" : "per-step";

  LaserCalibration& laser = result.laser;
  laser.rotating = model;
  if (rotating) {
    laser.first_step = model.first_step;
    laser.rms_mm = result.rotating_rms_mm;
  } else {
    // Per-step planes over the crossing range; a gap in it is served by the model.
    laser.first_step = result.per_step.front().step;
    double sum = 0;
    std::map<int, Eigen::Vector4d> fitted;
    for (const auto& p : result.per_step) fitted[p.step] = p.plane, sum += p.rms_mm * p.rms_mm;
    for (int k = laser.first_step; k <= result.per_step.back().step; ++k) {
      Eigen::Vector4d plane = fitted.count(k) ? fitted[k] : model.PlaneAtStep(k);
      if (plane.head<3>().dot(model.PlaneAtStep(k).head<3>()) < 0) plane = -plane;
      laser.planes.push_back(plane);
    }
    laser.rms_mm = std::sqrt(sum / result.per_step.size());
  }
  std::ostringstream message;
  message << result.per_step.size() << " step(s) with a plane of their own; rotating model RMS " << result.rotating_rms_mm
          << " mm; held-out steps: per-step " << result.holdout_per_step_mm << " mm, rotating "
          << result.holdout_rotating_mm << " mm; using the " << result.chosen << " model";
  if (model.microsteps_per_full_step > 0)
    message << " (with its microstep correction over " << model.microsteps_per_full_step << " microsteps per full step)";
  else if (o.microsteps_per_full_step > 0)
    message << " (no microstep correction: the steps swept lie too far apart to resolve it)";
  result.message = message.str();
  return result;
}

}  // namespace colorscan::core
