#include "core/evaluation/vdi2634.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include <Eigen/Eigenvalues>

#include "core/calibration/laser_plane_calibration.h"
#include "core/common/errors.h"

namespace colorscan::core {
namespace {

using Points = std::vector<Eigen::Vector3d>;
using SignedDistance = std::function<double(const Eigen::Vector3d&)>;

Points Within(const Points& points, double band_mm, const SignedDistance& distance) {
  Points kept;
  for (const auto& p : points)
    if (std::abs(distance(p)) <= band_mm) kept.push_back(p);
  return kept;
}

// The guideline's allowance: drop the `share` of the points with the largest |residual|.
Points WithoutOutliers(const Points& points, double share, const SignedDistance& distance, std::size_t* removed) {
  const std::size_t drop = static_cast<std::size_t>(std::floor(share * points.size()));
  *removed = drop;
  if (drop == 0) return points;
  std::vector<std::pair<double, std::size_t>> order;
  for (std::size_t i = 0; i < points.size(); ++i) order.emplace_back(std::abs(distance(points[i])), i);
  std::sort(order.begin(), order.end());
  Points kept;
  for (std::size_t i = 0; i + drop < order.size(); ++i) kept.push_back(points[order[i].second]);
  return kept;
}

double Rms(const Points& points, const SignedDistance& distance) {
  double sum = 0;
  for (const auto& p : points) sum += distance(p) * distance(p);
  return points.empty() ? 0 : std::sqrt(sum / points.size());
}

double Range(const Points& points, const SignedDistance& distance) {
  double low = 1e300, high = -1e300;
  for (const auto& p : points) {
    const double d = distance(p);
    low = std::min(low, d);
    high = std::max(high, d);
  }
  return high - low;
}

SphereFigures MeasureSphere(const Points& points, const Sphere& found, double calibrated_diameter_mm,
                            const CheckFitOptions& options) {
  Sphere fit = found;
  Points near;
  for (int round = 0; round < 2; ++round) {  // select around the robust sphere, then around the fit
    near = Within(points, options.band_mm, [&](const Eigen::Vector3d& p) { return fit.SignedDistance(p); });
    if (near.size() < options.min_points)
      throw RuntimeError("check: a sphere of the bar has only " + std::to_string(near.size()) +
                         " scanned points (at least " + std::to_string(options.min_points) + " are needed)");
    fit = FitSphereLeastSquares(near, fit);
  }
  SphereFigures figures;
  const Points used = WithoutOutliers(near, options.outlier_share,
                                      [&](const Eigen::Vector3d& p) { return fit.SignedDistance(p); },
                                      &figures.points_removed);
  figures.fit = FitSphereLeastSquares(used, fit);
  figures.points_used = used.size();
  figures.calibrated_diameter_mm = calibrated_diameter_mm;
  const SignedDistance residual = [&](const Eigen::Vector3d& p) { return figures.fit.SignedDistance(p); };
  figures.rms_mm = Rms(used, residual);
  figures.form_error_mm = Range(used, residual);
  figures.size_error_mm = 2 * figures.fit.radius_mm - calibrated_diameter_mm;
  return figures;
}

Sphere FindSphere(const Points& points, double calibrated_diameter_mm, const CheckFitOptions& options, int which) {
  const double radius = calibrated_diameter_mm / 2;
  RansacOptions ransac = options.ransac;
  ransac.seed += which;
  const std::optional<Sphere> s = FindSphereRansac(points, 0.9 * radius, 1.1 * radius, ransac);
  if (!s)
    throw RuntimeError("check: no sphere of about " + std::to_string(calibrated_diameter_mm) +
                       " mm diameter found in the scan (sphere " + std::to_string(which + 1) + " of the bar)");
  return *s;
}

// The points of a plane's face more than margin_mm inside its outline: the extent of the
// points along the face's two principal directions (a rectangular plate in any orientation).
Points InsideOutline(const Points& face, const Eigen::Vector4d& plane, double margin_mm) {
  if (margin_mm <= 0 || face.empty()) return face;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : face) mean += p;
  mean /= double(face.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const auto& p : face) scatter += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter);
  const Eigen::Vector3d u = eigen.eigenvectors().col(2), v = plane.head<3>().cross(u).normalized();
  Eigen::Vector2d low = Eigen::Vector2d::Constant(1e300), high = -low;
  for (const auto& p : face) {
    const Eigen::Vector2d q((p - mean).dot(u), (p - mean).dot(v));
    low = low.cwiseMin(q);
    high = high.cwiseMax(q);
  }
  Points inside;
  for (const auto& p : face) {
    const Eigen::Vector2d q((p - mean).dot(u), (p - mean).dot(v));
    if (((q - low).array() > margin_mm).all() && ((high - q).array() > margin_mm).all()) inside.push_back(p);
  }
  return inside;
}

}  // namespace

SphereBarFigures MeasureSphereBar(const Points& points, const CheckArtifact& bar, const CheckFitOptions& options) {
  if (bar.type != CheckArtifact::Type::kSphereBar || bar.sphere_diameters_mm.size() != 2)
    throw InputError("check: artifact " + bar.name + " is not a sphere bar");
  SphereBarFigures figures;
  Points rest = points;
  for (int i = 0; i < 2; ++i) {
    const double diameter = bar.sphere_diameters_mm[i];
    const Sphere found = FindSphere(rest, diameter, options, i);
    figures.spheres[i] = MeasureSphere(rest, found, diameter, options);
    // The first sphere's points (and a margin) leave the search for the second.
    const Sphere& s = figures.spheres[i].fit;
    std::erase_if(rest, [&](const Eigen::Vector3d& p) { return (p - s.center_mm).norm() < s.radius_mm + 2.0; });
  }
  figures.distance_mm = (figures.spheres[0].fit.center_mm - figures.spheres[1].fit.center_mm).norm();
  figures.spacing_error_mm = figures.distance_mm - bar.center_distance_mm;
  return figures;
}

PlateFigures MeasureFlatPlate(const Points& points, const CheckArtifact& plate, const CheckFitOptions& options) {
  if (plate.type != CheckArtifact::Type::kFlatPlate) throw InputError("check: artifact " + plate.name + " is not a flat plate");
  const std::optional<Eigen::Vector4d> found = FindPlaneRansac(points, options.ransac);
  if (!found) throw RuntimeError("check: no plane found in the scan (the flat plate)");
  Eigen::Vector4d plane = *found;
  const auto distance_to = [](const Eigen::Vector4d& q) {
    return [q](const Eigen::Vector3d& p) { return q.head<3>().dot(p) + q(3); };
  };
  Points near;
  double rms_mm = 0;
  for (int round = 0; round < 2; ++round) {
    near = Within(points, options.band_mm, distance_to(plane));
    if (near.size() < options.min_points)
      throw RuntimeError("check: the flat plate has only " + std::to_string(near.size()) + " scanned points (at least " +
                         std::to_string(options.min_points) + " are needed)");
    plane = FitPlaneTls(near, &rms_mm);
  }
  near = InsideOutline(near, plane, options.edge_margin_mm);
  if (near.size() < options.min_points)
    throw RuntimeError("check: the flat plate has only " + std::to_string(near.size()) + " scanned points inside " +
                       std::to_string(options.edge_margin_mm) + " mm of its edges");
  plane = FitPlaneTls(near, &rms_mm);
  PlateFigures figures;
  const Points used = WithoutOutliers(near, options.outlier_share, distance_to(plane), &figures.points_removed);
  figures.plane = FitPlaneTls(used, &figures.rms_mm);
  figures.points_used = used.size();
  figures.flatness_error_mm = Range(used, distance_to(figures.plane));
  return figures;
}

}  // namespace colorscan::core
