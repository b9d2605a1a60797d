#pragma once
// The rigid transform that best maps one point set onto another in the least-squares sense:
// the SVD solution of Arun, Huang and Blostein (1987) / Kabsch (1976), with Umeyama's (1991)
// reflection guard. The paper's section 6 finds its initial transform this way from matched
// points.

#include <vector>

#include <Eigen/Geometry>

namespace colorscan::core {

// target_from_source minimising sum w_i |T s_i - t_i|^2. Needs at least 3 points that are not
// all on a line (else returns identity and sets *ok to false when given).
Eigen::Isometry3d Kabsch(const std::vector<Eigen::Vector3d>& source, const std::vector<Eigen::Vector3d>& target,
                         const std::vector<double>* weights = nullptr, bool* ok = nullptr);

}  // namespace colorscan::core
