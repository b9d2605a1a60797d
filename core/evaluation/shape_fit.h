#pragma once
// Fitting the check artifacts' shapes to scanned points (VDI/VDE 2634 part 2 asks for Gaussian,
// i.e. least-squares, fits): spheres by geometric least squares, planes by total least squares,
// and robust searches (RANSAC) that find one shape among the other points of a scan.

#include <optional>
#include <vector>

#include <Eigen/Core>

namespace colorscan::core {

struct Sphere {
  Eigen::Vector3d center_mm = Eigen::Vector3d::Zero();
  double radius_mm = 0;
  double SignedDistance(const Eigen::Vector3d& p) const { return (p - center_mm).norm() - radius_mm; }
};

// The sphere minimizing the sum of squared radial residuals |p - c| - r (Gauss-Newton from
// `start`; at least 4 points).
Sphere FitSphereLeastSquares(const std::vector<Eigen::Vector3d>& points, const Sphere& start);

struct RansacOptions {
  int iterations = 1500;
  double inlier_mm = 0.3;           // a point within this of the shape supports it
  std::size_t max_points = 20000;   // the search runs on an even subsample of at most this many
  unsigned seed = 1;
};

// The sphere of radius within [min_radius_mm, max_radius_mm] supported by most points. Its
// four points are drawn near one another (within twice max_radius_mm), so a sphere that holds a
// small share of the scan is still found. Empty when no such sphere has 4 supporting points.
std::optional<Sphere> FindSphereRansac(const std::vector<Eigen::Vector3d>& points, double min_radius_mm,
                                       double max_radius_mm, const RansacOptions& options);

// (n, d) with unit n: the plane n.p + d = 0 supported by most points.
std::optional<Eigen::Vector4d> FindPlaneRansac(const std::vector<Eigen::Vector3d>& points,
                                               const RansacOptions& options);

}  // namespace colorscan::core
