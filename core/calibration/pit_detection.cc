#include "core/calibration/pit_detection.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/calibration/gray_picture.h"
#include "core/calibration/pit_lattice.h"
#include "core/common/errors.h"

namespace colorscan::core {
namespace {

constexpr int kEdgeRays = 72;

float Bilinear(const cv::Mat& image, double x, double y) {
  const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
  if (x0 < 0 || y0 < 0 || x0 + 1 >= image.cols || y0 + 1 >= image.rows) return -1;
  const double fx = x - x0, fy = y - y0;
  const float* r0 = image.ptr<float>(y0);
  const float* r1 = image.ptr<float>(y0 + 1);
  return float((1 - fy) * ((1 - fx) * r0[x0] + fx * r0[x0 + 1]) + fy * ((1 - fx) * r1[x0] + fx * r1[x0 + 1]));
}

struct EdgeEllipse {
  bool ok = false;
  Eigen::Vector2d centre;
  double rms_px = 0;
  cv::RotatedRect ellipse;  // through the edge points
};

// The signed distance of (x, y) from an ellipse, approximately (px, negative inside), measured
// in the ellipse's own axes.
double DistanceFromEllipsePx(const cv::RotatedRect& ellipse, double x, double y) {
  const double a = ellipse.size.width / 2, b = ellipse.size.height / 2;
  const double c = std::cos(ellipse.angle * M_PI / 180), s = std::sin(ellipse.angle * M_PI / 180);
  x -= ellipse.center.x, y -= ellipse.center.y;
  const double xe = c * x + s * y, ye = -s * x + c * y;
  const double rho = std::sqrt(xe * xe / (a * a) + ye * ye / (b * b));
  return (rho - 1) * std::sqrt(xe * xe + ye * ye) / std::max(rho, 1e-9);
}

// Sub-pixel edge points along rays from the blob's centre (where the profile crosses half way
// between the pit's dark floor and the bright plate around it), then an ellipse through them:
// the projected pit edge is an ellipse, its centre the pit's image (up to the small
// perspective bias that the camera calibration corrects).
EdgeEllipse FitEdgeEllipse(const cv::Mat& gray, const cv::RotatedRect& blob) {
  EdgeEllipse result;
  const double radius = 0.25 * (blob.size.width + blob.size.height);
  const double inner = 0.3 * radius, outer = 1.6 * radius, step = 0.25;
  std::vector<cv::Point2f> edge;
  for (int k = 0; k < kEdgeRays; ++k) {
    const double angle = 2 * M_PI * k / kEdgeRays;
    const double dx = std::cos(angle), dy = std::sin(angle);
    std::vector<float> profile;
    for (double r = inner; r <= outer; r += step) {
      const float value = Bilinear(gray, blob.center.x + r * dx, blob.center.y + r * dy);
      if (value < 0) break;
      profile.push_back(value);
    }
    if (profile.size() < 8) continue;
    const int n = int(profile.size());
    const float dark = *std::min_element(profile.begin(), profile.begin() + n / 3 + 1);
    const float bright = *std::max_element(profile.begin() + 2 * n / 3, profile.end());
    if (bright - dark < 10) continue;
    const float level = 0.5f * (dark + bright);
    for (int i = 1; i < n; ++i) {
      if (profile[i - 1] < level && profile[i] >= level) {
        const double r = inner + step * (i - 1 + (level - profile[i - 1]) / (profile[i] - profile[i - 1]));
        edge.emplace_back(float(blob.center.x + r * dx), float(blob.center.y + r * dy));
        break;
      }
    }
  }
  if (edge.size() < kEdgeRays * 3 / 4) return result;
  const cv::RotatedRect ellipse = cv::fitEllipseDirect(edge);
  if (!(ellipse.size.width > 0 && ellipse.size.height > 0)) return result;
  double sum = 0;
  for (const auto& p : edge) sum += std::pow(DistanceFromEllipsePx(ellipse, p.x, p.y), 2);
  result.rms_px = std::sqrt(sum / edge.size());
  result.centre = {ellipse.center.x, ellipse.center.y};
  result.ellipse = ellipse;
  result.ok = true;
  return result;
}

// Pixels whose centre lies within this distance of the edge ellipse (px) may be partly dark;
// farther in they are wholly the pit's floor, farther out wholly the plate (a pixel's half
// diagonal, 0.71 px, plus the edge ellipse's error and any blur).
constexpr double kEdgeBandPx = 2.0;

// The median grey of the pixels whose distance from `ellipse` lies in [from_px, to_px).
double MedianGrey(const cv::Mat& gray, const cv::Rect& window, const cv::RotatedRect& ellipse, double from_px,
                  double to_px) {
  std::vector<float> values;
  for (int v = window.y; v < window.y + window.height; ++v)
    for (int u = window.x; u < window.x + window.width; ++u) {
      const double d = DistanceFromEllipsePx(ellipse, u, v);
      if (d >= from_px && d < to_px) values.push_back(gray.at<float>(v, u));
    }
  if (values.empty()) return -1;
  std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(values.size() / 2), values.end());
  return values[values.size() / 2];
}

// The centroid of the pit's darkness w = (plate - I) / (plate - floor): 1 inside the band
// around the edge ellipse, measured across it, 0 outside. A pixel integrates its footprint, so
// the darkness it reads is the dark share of its area, and the centroid is the dark area's (the
// ellipse's centre) whatever the edge's sub-pixel phase. The half-level crossings between pixel
// centres are not: on a sharp edge they shift with that phase (0.015 px RMS per centre on the
// simulated rig, docs/calibration.md). Falls back to the ellipse's centre where it cannot tell.
Eigen::Vector2d DarknessCentroid(const cv::Mat& gray, const cv::RotatedRect& ellipse) {
  const Eigen::Vector2d fallback(ellipse.center.x, ellipse.center.y);
  const int reach = int(std::ceil(std::max(ellipse.size.width, ellipse.size.height) / 2 + 3 * kEdgeBandPx));
  const cv::Rect window(int(ellipse.center.x) - reach, int(ellipse.center.y) - reach, 2 * reach + 1, 2 * reach + 1);
  if ((window & cv::Rect(0, 0, gray.cols, gray.rows)) != window) return fallback;  // cut by the picture's border
  const double plate = MedianGrey(gray, window, ellipse, kEdgeBandPx + 0.5, 3 * kEdgeBandPx);
  const double floor = MedianGrey(gray, window, ellipse, -1e9, -kEdgeBandPx - 0.5);
  if (plate < 0 || floor < 0 || plate - floor < 10) return fallback;
  Eigen::Vector2d moment = Eigen::Vector2d::Zero();
  double mass = 0;
  for (int v = window.y; v < window.y + window.height; ++v)
    for (int u = window.x; u < window.x + window.width; ++u) {
      const double d = DistanceFromEllipsePx(ellipse, u, v);
      if (d > kEdgeBandPx) continue;
      const double w = d < -kEdgeBandPx ? 1.0 : (plate - gray.at<float>(v, u)) / (plate - floor);
      moment += w * Eigen::Vector2d(u, v), mass += w;
    }
  return mass > 0 ? Eigen::Vector2d(moment / mass) : fallback;
}

std::vector<EdgeEllipse> FindPits(const cv::Mat& gray, const PitDetectionOptions& options) {
  cv::Mat gray8, binary;
  gray.convertTo(gray8, CV_8U);
  cv::GaussianBlur(gray8, gray8, cv::Size(5, 5), 0);
  cv::threshold(gray8, binary, 0, 255, cv::THRESH_BINARY_INV | cv::THRESH_OTSU);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(binary, contours, cv::RETR_LIST, cv::CHAIN_APPROX_NONE);
  std::vector<EdgeEllipse> pits;
  for (const auto& contour : contours) {
    if (contour.size() < 12) continue;
    const cv::RotatedRect box = cv::fitEllipse(contour);
    const double major = std::max(box.size.width, box.size.height), minor = std::min(box.size.width, box.size.height);
    if (minor < options.min_diameter_px || major > options.max_diameter_px || minor < 0.2 * major) continue;
    const double ellipse_area = M_PI * box.size.width * box.size.height / 4;
    if (std::abs(cv::contourArea(contour) / ellipse_area - 1) > 0.2) continue;  // not an ellipse
    EdgeEllipse pit = FitEdgeEllipse(gray, box);
    if (!pit.ok || pit.rms_px > options.max_edge_rms_px) continue;
    pit.centre = DarknessCentroid(gray, pit.ellipse);
    pits.push_back(pit);
  }
  return pits;
}

// Orients a lattice as a target plane: rows up the target (z), columns away from the edge,
// both starting at 0. `towards_other` points from this lattice to the other plane's.
bool IndexPlane(const Lattice& lattice, const Eigen::Vector2d& towards_other, std::vector<std::pair<int, int>>* rc) {
  // z is the lattice axis closer to the picture's vertical (the camera is upright), and rises
  // up the picture.
  const bool i_is_z = std::abs(lattice.axis_i.normalized().y()) > std::abs(lattice.axis_j.normalized().y());
  const Eigen::Vector2d z_axis = i_is_z ? lattice.axis_i : lattice.axis_j;
  const Eigen::Vector2d across_axis = i_is_z ? lattice.axis_j : lattice.axis_i;
  if (z_axis.norm() == 0 || across_axis.norm() == 0) return false;
  const int z_sign = z_axis.y() < 0 ? 1 : -1;
  const int across_sign = across_axis.dot(towards_other) < 0 ? 1 : -1;
  rc->clear();
  int min_row = 1 << 30, min_column = 1 << 30;
  for (const auto& node : lattice.nodes) {
    const int row = z_sign * (i_is_z ? node.i : node.j), column = across_sign * (i_is_z ? node.j : node.i);
    rc->push_back({row, column});
    min_row = std::min(min_row, row), min_column = std::min(min_column, column);
  }
  for (auto& [row, column] : *rc) row -= min_row, column -= min_column;
  return true;
}

}  // namespace

std::string PitDetectionOptions::Validate() const {
  if (!(min_diameter_px > 0)) return "min_diameter_px: above 0";
  if (!(max_diameter_px > min_diameter_px)) return "max_diameter_px: above min_diameter_px";
  if (!(max_edge_rms_px > 0)) return "max_edge_rms_px: above 0";
  if (!(lattice_tolerance > 0 && lattice_tolerance < 0.5)) return "lattice_tolerance: between 0 and 0.5";
  if (!(max_missing_share >= 0 && max_missing_share <= 0.5)) return "max_missing_share: from 0 to 0.5";
  return {};
}

PitDetection DetectTwoPlaneTarget(const Image8& picture, PixelFormat format, const TwoPlaneTarget& target,
                                  const PitDetectionOptions& options) {
  if (const std::string problem = options.Validate(); !problem.empty())
    throw InputError("pit detection options: " + problem);
  if (picture.empty()) throw InputError("pit detection: the picture is empty");
  PitDetection result;
  const cv::Mat gray = GrayPicture(picture, format);
  const std::vector<EdgeEllipse> pits = FindPits(gray, options);
  result.blobs_found = int(pits.size());
  std::vector<Eigen::Vector2d> centres;
  for (const auto& p : pits) centres.push_back(p.centre);
  const int min_nodes = std::max(4, target.PitsPerPlane() / 4);
  const std::vector<Lattice> lattices = FindLattices(centres, options.lattice_tolerance, min_nodes);
  if (lattices.size() != 2) {
    result.reason = "found " + std::to_string(lattices.size()) + " pit grid(s) among " + std::to_string(pits.size()) +
                    " pits; the target shows two (planes A and B): place it so both planes are fully in view";
    return result;
  }
  auto mean_of = [&](const Lattice& l) {
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    for (const auto& n : l.nodes) sum += centres[n.blob];
    return Eigen::Vector2d(sum / double(l.nodes.size()));
  };
  // Plane A (x, 0, z) lies left of plane B (0, y, z) for an upright camera looking into the corner.
  const bool first_is_a = mean_of(lattices[0]).x() < mean_of(lattices[1]).x();
  for (int k = 0; k < 2; ++k) {
    const Lattice& lattice = lattices[k];
    const TargetPlane plane = (k == 0) == first_is_a ? TargetPlane::kA : TargetPlane::kB;
    const std::string name = plane == TargetPlane::kA ? "plane A" : "plane B";
    std::vector<std::pair<int, int>> rc;
    if (!IndexPlane(lattice, mean_of(lattices[1 - k]) - mean_of(lattice), &rc)) {
      result.reason = name + ": its pit grid has no extent in one direction";
      return result;
    }
    int rows = 0, columns = 0;
    for (const auto& [r, c] : rc) rows = std::max(rows, r + 1), columns = std::max(columns, c + 1);
    if (rows != target.rows || columns != target.columns) {
      result.reason = name + ": a grid of " + std::to_string(rows) + " x " + std::to_string(columns) +
                      " pits was found, the target has " + std::to_string(target.rows) + " x " +
                      std::to_string(target.columns) + ": which pit is which is not certain (is all of it in view?)";
      return result;
    }
    const int missing = target.PitsPerPlane() - int(rc.size());
    if (missing > options.max_missing_share * target.PitsPerPlane()) {
      result.reason = name + ": " + std::to_string(missing) + " of " + std::to_string(target.PitsPerPlane()) +
                      " pits were not found (glare, dirt, or the plane is too oblique)";
      return result;
    }
    for (std::size_t n = 0; n < rc.size(); ++n) {
      PitObservation o;
      o.plane = plane;
      o.row = rc[n].first;
      o.column = rc[n].second;
      o.pixel = pits[lattice.nodes[n].blob].centre;
      o.edge_rms_px = pits[lattice.nodes[n].blob].rms_px;
      o.x_in_target_mm = target.PitCenter(plane, o.row, o.column);
      result.pits.push_back(o);
    }
  }
  result.accepted = true;
  return result;
}

}  // namespace colorscan::core
