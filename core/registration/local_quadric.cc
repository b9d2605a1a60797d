#include "core/registration/local_quadric.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

namespace colorscan::core {
namespace {

Eigen::Vector3d AnyPerpendicular(const Eigen::Vector3d& n) {
  const Eigen::Vector3d helper = std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return n.cross(helper).normalized();
}

Eigen::Matrix<double, 6, 1> Monomials(double u, double v) {
  Eigen::Matrix<double, 6, 1> m;
  m << 1, u, v, u * u, u * v, v * v;
  return m;
}

}  // namespace

std::vector<LocalQuadric> FitLocalQuadrics(const PointCloud& cloud, const PointTree& tree, int neighbours) {
  std::vector<LocalQuadric> quadrics(cloud.size());
  if (!cloud.has_normals()) return quadrics;
#pragma omp parallel for schedule(dynamic, 512)
  for (std::int64_t i = 0; i < std::int64_t(cloud.size()); ++i) {
    std::vector<std::int32_t> near;
    tree.Knn(cloud.positions_mm[i], neighbours, &near, nullptr);
    if (near.size() < 10) continue;  // six unknowns: leave a margin against a degenerate fit
    const Eigen::Vector3d q = cloud.positions_mm[i].cast<double>(), n = cloud.normals[i].cast<double>().normalized();
    const Eigen::Vector3d e1 = AnyPerpendicular(n), e2 = n.cross(e1);
    Eigen::Matrix<double, 6, 6> a = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
    for (const auto j : near) {
      const Eigen::Vector3d d = cloud.positions_mm[j].cast<double>() - q;
      const Eigen::Matrix<double, 6, 1> m = Monomials(e1.dot(d), e2.dot(d));
      a += m * m.transpose();
      b += m * n.dot(d);
    }
    Eigen::LDLT<Eigen::Matrix<double, 6, 6>> solver(a);
    if (solver.info() != Eigen::Success || solver.rcond() < 1e-9) continue;
    const Eigen::Matrix<double, 6, 1> c = solver.solve(b);
    if (!c.allFinite()) continue;
    quadrics[i].e1 = e1.cast<float>();
    quadrics[i].c = c.cast<float>();
  }
  return quadrics;
}

double QuadricResidual(const LocalQuadric& quadric, const Eigen::Vector3d& q, const Eigen::Vector3d& n,
                       const Eigen::Vector3d& p, Eigen::Vector3d* gradient) {
  const Eigen::Vector3d d = p - q;
  const Eigen::Matrix<double, 6, 1> c = quadric.c.cast<double>();
  if (quadric.e1.isZero()) {
    *gradient = n;
    return n.dot(d);
  }
  const Eigen::Vector3d e1 = quadric.e1.cast<double>(), e2 = n.cross(e1);
  const double u = e1.dot(d), v = e2.dot(d);
  *gradient = n - (c(1) + 2 * c(3) * u + c(4) * v) * e1 - (c(2) + c(4) * u + 2 * c(5) * v) * e2;
  return n.dot(d) - Monomials(u, v).dot(c);
}

}  // namespace colorscan::core
