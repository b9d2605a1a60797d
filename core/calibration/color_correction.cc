#include "core/calibration/color_correction.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "core/common/errors.h"

namespace colorscan::core {
namespace {

Eigen::Vector3d ReferenceLinear(const ColorPatch& patch) {
  return {SrgbToLinear01(patch.srgb[0]), SrgbToLinear01(patch.srgb[1]), SrgbToLinear01(patch.srgb[2])};
}

bool Measured(const Eigen::Vector3d& dn) { return dn.allFinite(); }

bool IsNeutral(const ColorPatch& patch, double max_chroma) {
  const auto [lo, hi] = std::minmax({patch.srgb[0], patch.srgb[1], patch.srgb[2]});
  return hi - lo < max_chroma;
}

// The chart's white: its brightest neutral patch.
int WhitePatch(const ColorChart& chart, const ColorFitOptions& o) {
  int white = -1;
  for (std::size_t i = 0; i < chart.patches.size(); ++i)
    if (IsNeutral(chart.patches[i], o.max_neutral_chroma) &&
        (white < 0 || ReferenceLinear(chart.patches[i]).mean() > ReferenceLinear(chart.patches[white]).mean()))
      white = int(i);
  if (white < 0) throw InputError("color chart " + chart.name + ": no neutral patch to balance white on");
  return white;
}

// M (linear sRGB from camera values above black), each row k by least squares,
// min |X a - t_k|^2, subject to a . x_w = t_w,k: the white patch comes out exactly at its
// reference, so white stays neutral. With N = X^T X and the unconstrained a0 = N^-1 X^T t_k,
// a = a0 + N^-1 x_w (t_w,k - x_w . a0) / (x_w . N^-1 x_w) (a Lagrange multiplier).
Eigen::Matrix3d WhitePreservingFit(const Eigen::MatrixX3d& camera, const Eigen::MatrixX3d& target,
                                   const Eigen::Vector3d& white_camera, const Eigen::Vector3d& white_target) {
  const Eigen::Matrix3d normal = camera.transpose() * camera;
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(normal);
  if (lu.rank() < 3 || lu.rcond() < 1e-9)
    throw RuntimeError("color chart: the measured patches do not span three colors; no color matrix");
  const Eigen::Vector3d n_inv_w = lu.solve(white_camera);
  Eigen::Matrix3d m;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d a0 = lu.solve(camera.transpose() * target.col(k));
    m.row(k) = (a0 + n_inv_w * (white_target[k] - white_camera.dot(a0)) / white_camera.dot(n_inv_w)).transpose();
  }
  return m;
}

}  // namespace

Eigen::Vector3d CameraToLinear(const ColorResponse& r, const Eigen::Vector3d& dn) {
  const Eigen::Vector3d balanced = (dn.array() - r.black_dn) / (r.white_dn.array() - r.black_dn);
  return r.ccm * balanced;
}

std::vector<PatchError> PatchErrors(const ColorChart& chart, const std::vector<Eigen::Vector3d>& dn,
                                    const ColorResponse& response) {
  std::vector<PatchError> out;
  for (std::size_t i = 0; i < chart.patches.size() && i < dn.size(); ++i) {
    if (!Measured(dn[i])) continue;
    PatchError e;
    e.name = chart.patches[i].name;
    const Eigen::Vector3d linear = CameraToLinear(response, dn[i]);
    for (int c = 0; c < 3; ++c) {
      e.corrected_srgb[c] = LinearToSrgb255(linear[c]);
      e.reference_srgb[c] = chart.patches[i].srgb[c];
    }
    e.rms = std::sqrt((e.corrected_srgb - e.reference_srgb).squaredNorm() / 3);
    out.push_back(e);
  }
  return out;
}

double RmsOf(const std::vector<PatchError>& errors) {
  double sum = 0;
  for (const PatchError& e : errors) sum += e.rms * e.rms;
  return errors.empty() ? 0 : std::sqrt(sum / errors.size());
}

ColorFitResult FitColorCorrection(const ColorChart& chart, const std::vector<Eigen::Vector3d>& dn, double black_dn,
                                  const ColorFitOptions& options) {
  if (dn.size() != chart.patches.size())
    throw InputError("color chart: " + std::to_string(dn.size()) + " patch values for a chart of " +
                     std::to_string(chart.patches.size()) + " patches");
  std::vector<int> used;
  for (std::size_t i = 0; i < dn.size(); ++i)
    if (Measured(dn[i])) used.push_back(int(i));
  if (int(used.size()) < options.min_patches)
    throw InputError("color chart: " + std::to_string(used.size()) + " patches measured, at least " +
                     std::to_string(options.min_patches) + " needed");
  const int white = WhitePatch(chart, options);
  if (!Measured(dn[white]))
    throw InputError("color chart: its white patch (" + chart.patches[white].name + ") was not measured");
  const Eigen::Vector3d white_camera = dn[white].array() - black_dn;
  if ((white_camera.array() <= 1).any())
    throw RuntimeError("color chart: the white patch is black in a channel; no white balance");
  const Eigen::Vector3d white_target = ReferenceLinear(chart.patches[white]);

  ColorFitResult result;
  // The usual white balance alone: the white patch made grey at its reference level.
  result.response.black_dn = black_dn;
  result.response.white_dn = (black_dn + white_camera.array() / white_target.mean()).matrix();
  result.rms_white_balance_only = RmsOf(PatchErrors(chart, dn, result.response));

  Eigen::MatrixX3d camera(used.size(), 3), target(used.size(), 3);
  for (std::size_t j = 0; j < used.size(); ++j) {
    camera.row(j) = (dn[used[j]].array() - black_dn).matrix().transpose();
    target.row(j) = ReferenceLinear(chart.patches[used[j]]).transpose();
  }
  const Eigen::Matrix3d m = WhitePreservingFit(camera, target, white_camera, white_target);
  // Split M = ccm diag(1 / (white_dn - black)): white_dn is the camera value M takes to linear
  // (1, 1, 1), so the rows of ccm sum to 1 and the white balance keeps its usual meaning.
  const Eigen::FullPivLU<Eigen::Matrix3d> m_lu(m);
  if (m_lu.rank() < 3) throw RuntimeError("color chart: the color matrix is singular");
  const Eigen::Vector3d white_span = m_lu.solve(Eigen::Vector3d::Ones());
  if ((white_span.array() <= 1).any()) throw RuntimeError("color chart: the fit puts white below the black level");
  result.response.white_dn = (black_dn + white_span.array()).matrix();
  result.response.ccm = m * white_span.asDiagonal();
  result.patches = PatchErrors(chart, dn, result.response);
  result.rms = RmsOf(result.patches);
  return result;
}

std::string ValidateColorMatrix(const Eigen::Matrix3d& ccm) {
  if (!ccm.allFinite() || ccm.cwiseAbs().maxCoeff() > 20) return "a 3x3 matrix of numbers within +-20";
  if (std::abs(ccm.determinant()) < 1e-3) return "an invertible 3x3 matrix (its determinant is near 0)";
  for (int k = 0; k < 3; ++k)
    if (std::abs(ccm.row(k).sum() - 1) > 1e-3) return "rows that each sum to 1 (white stays neutral)";
  return {};
}

}  // namespace colorscan::core
