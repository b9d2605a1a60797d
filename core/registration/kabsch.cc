#include "core/registration/kabsch.h"

#include <Eigen/SVD>

namespace colorscan::core {

Eigen::Isometry3d Kabsch(const std::vector<Eigen::Vector3d>& source, const std::vector<Eigen::Vector3d>& target,
                         const std::vector<double>* weights, bool* ok) {
  Eigen::Isometry3d result = Eigen::Isometry3d::Identity();
  if (ok) *ok = false;
  const std::size_t n = std::min(source.size(), target.size());
  if (n < 3) return result;
  double total = 0;
  Eigen::Vector3d mean_s = Eigen::Vector3d::Zero(), mean_t = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const double w = weights ? (*weights)[i] : 1.0;
    mean_s += w * source[i], mean_t += w * target[i], total += w;
  }
  if (total <= 0) return result;
  mean_s /= total, mean_t /= total;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < n; ++i)
    covariance += (weights ? (*weights)[i] : 1.0) * (target[i] - mean_t) * (source[i] - mean_s).transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(covariance, Eigen::ComputeFullU | Eigen::ComputeFullV);
  // Rank 2 is enough (three points span a plane); collinear points leave the rotation free.
  if (svd.singularValues()(1) < 1e-9 * std::max(1.0, svd.singularValues()(0))) return result;
  Eigen::Matrix3d sign = Eigen::Matrix3d::Identity();
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0) sign(2, 2) = -1;  // no reflections
  result.linear() = svd.matrixU() * sign * svd.matrixV().transpose();
  result.translation() = mean_t - result.linear() * mean_s;
  if (ok) *ok = true;
  return result;
}

}  // namespace colorscan::core
