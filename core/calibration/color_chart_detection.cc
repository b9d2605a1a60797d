#include "core/calibration/color_chart_detection.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace colorscan::core {
namespace {

struct Quad {
  std::array<cv::Point2d, 4> corners;  // clockwise on the picture
  cv::Point2d center;
  double side_px = 0;
};

// A lattice cell (i, j) of the grid grown from a seed quad, its corners in lattice mm.
struct Cell {
  int i = 0, j = 0;
  const Quad* quad = nullptr;
};

cv::Mat MaxChannel(const Image8& rgb) {
  cv::Mat wrapped(rgb.height, rgb.width, CV_8UC3, const_cast<std::uint8_t*>(rgb.pixels.data()));
  std::vector<cv::Mat> planes;
  cv::split(wrapped, planes);
  cv::Mat out = cv::max(cv::max(planes[0], planes[1]), planes[2]);
  return out;
}

std::optional<Quad> QuadOf(const std::vector<cv::Point>& contour, double min_side_px, double max_side_px) {
  const double area = cv::contourArea(contour);
  if (area < min_side_px * min_side_px || area > max_side_px * max_side_px) return std::nullopt;
  std::vector<cv::Point> polygon;
  cv::approxPolyDP(contour, polygon, 0.04 * cv::arcLength(contour, true), true);
  if (polygon.size() != 4 || !cv::isContourConvex(polygon)) return std::nullopt;
  // Square-ish: the polygon fills the blob, and no side is much shorter than the others.
  std::array<double, 4> sides;
  for (int k = 0; k < 4; ++k) sides[k] = cv::norm(polygon[(k + 1) % 4] - polygon[k]);
  const auto [lo, hi] = std::minmax_element(sides.begin(), sides.end());
  if (*lo < 0.4 * *hi || cv::contourArea(polygon) < 0.85 * area) return std::nullopt;
  Quad q;
  for (const cv::Point& p : polygon) q.center += cv::Point2d(p) * 0.25;
  for (int k = 0; k < 4; ++k) q.corners[k] = polygon[k];
  std::sort(q.corners.begin(), q.corners.end(), [&](const cv::Point2d& a, const cv::Point2d& b) {
    return std::atan2(a.y - q.center.y, a.x - q.center.x) < std::atan2(b.y - q.center.y, b.x - q.center.x);
  });
  q.side_px = std::sqrt(area);
  return q;
}

// Candidates from thresholds across the picture's range; the same patch found at several
// levels is kept once (its outline at the middle level).
std::vector<Quad> FindQuads(const Image8& rgb, const ColorChartDetectionOptions& o) {
  const cv::Mat brightness = MaxChannel(rgb);
  const double max_side = std::min(rgb.width, rgb.height) / 3.0;
  std::vector<std::vector<Quad>> found_at;
  for (int level : {16, 24, 36, 52, 72, 96, 128}) {
    cv::Mat binary;
    cv::threshold(brightness, binary, level, 255, cv::THRESH_BINARY);
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(binary, contours, cv::RETR_LIST, cv::CHAIN_APPROX_SIMPLE);
    found_at.emplace_back();
    for (const auto& c : contours)
      if (auto q = QuadOf(c, o.min_patch_px, max_side)) found_at.back().push_back(*q);
  }
  std::vector<std::vector<Quad>> groups;
  for (const auto& level : found_at)
    for (const Quad& q : level) {
      auto same = std::find_if(groups.begin(), groups.end(), [&](const std::vector<Quad>& g) {
        return cv::norm(g[0].center - q.center) < 0.25 * q.side_px;
      });
      if (same == groups.end()) groups.push_back({q});
      else same->push_back(q);
    }
  std::vector<Quad> quads;
  for (const auto& g : groups) quads.push_back(g[g.size() / 2]);
  return quads;
}

cv::Point2d Apply(const cv::Matx33d& h, const cv::Point2d& p) {
  const cv::Vec3d x = h * cv::Vec3d(p.x, p.y, 1);
  return {x[0] / x[2], x[1] / x[2]};
}

// The cells of the quads that lie on the lattice through `image_from_lattice` (lattice mm:
// cell (i, j) spans [i pitch, i pitch + patch] x [j pitch, j pitch + patch]).
std::vector<Cell> CellsOnLattice(const std::vector<Quad>& quads, const cv::Matx33d& image_from_lattice,
                                 const ColorChart& chart) {
  const cv::Matx33d lattice_from_image = image_from_lattice.inv();
  std::vector<Cell> cells;
  std::map<std::pair<int, int>, bool> taken;
  for (const Quad& q : quads) {
    const cv::Point2d l = Apply(lattice_from_image, q.center);
    const double fi = (l.x - chart.patch_mm / 2) / chart.PitchMm(), fj = (l.y - chart.patch_mm / 2) / chart.PitchMm();
    const int i = int(std::lround(fi)), j = int(std::lround(fj));
    if (std::abs(fi - i) > 0.2 || std::abs(fj - j) > 0.2 || taken[{i, j}]) continue;
    taken[{i, j}] = true;
    cells.push_back({i, j, &q});
  }
  return cells;
}

// Outline corners in lattice mm matched to the quads' picture corners.
void Correspondences(const std::vector<Cell>& cells, const cv::Matx33d& image_from_lattice, const ColorChart& chart,
                     std::vector<cv::Point2d>* lattice_mm, std::vector<cv::Point2d>* image_px) {
  const cv::Matx33d lattice_from_image = image_from_lattice.inv();
  for (const Cell& c : cells)
    for (const cv::Point2d& corner : c.quad->corners) {
      const cv::Point2d l = Apply(lattice_from_image, corner);
      const double x0 = c.i * chart.PitchMm(), y0 = c.j * chart.PitchMm();
      const double x = std::abs(l.x - x0) < std::abs(l.x - x0 - chart.patch_mm) ? x0 : x0 + chart.patch_mm;
      const double y = std::abs(l.y - y0) < std::abs(l.y - y0 - chart.patch_mm) ? y0 : y0 + chart.patch_mm;
      lattice_mm->push_back({x, y});
      image_px->push_back(corner);
    }
}

// Grows the lattice from one seed quad: its corners give a first homography, every quad that
// falls on a cell refines it.
std::vector<Cell> GrowLattice(const std::vector<Quad>& quads, const Quad& seed, const ColorChart& chart,
                              cv::Matx33d* image_from_lattice) {
  const double p = chart.patch_mm;
  const std::vector<cv::Point2f> unit = {{0, 0}, {float(p), 0}, {float(p), float(p)}, {0, float(p)}};
  std::vector<cv::Point2f> seed_px;
  for (const auto& c : seed.corners) seed_px.emplace_back(c);
  *image_from_lattice = cv::Matx33d(cv::getPerspectiveTransform(unit, seed_px));
  std::vector<Cell> cells;
  for (int round = 0; round < 4; ++round) {
    cells = CellsOnLattice(quads, *image_from_lattice, chart);
    if (cells.size() < 2) break;
    std::vector<cv::Point2d> lattice_mm, image_px;
    Correspondences(cells, *image_from_lattice, chart, &lattice_mm, &image_px);
    const cv::Mat h = cv::findHomography(lattice_mm, image_px, 0);
    if (h.empty()) break;
    *image_from_lattice = cv::Matx33d(h);
  }
  return cells;
}

// The mean of a lattice cell's inner region, NaN when it leaves the picture or clips.
Eigen::Vector3d CellMean(const Image8& rgb, const cv::Matx33d& image_from_lattice, int i, int j,
                         const ColorChart& chart, double inner_fraction, std::string* why) {
  const double margin = chart.patch_mm * (1 - inner_fraction) / 2;
  const double x0 = i * chart.PitchMm() + margin, y0 = j * chart.PitchMm() + margin;
  const double x1 = x0 + chart.patch_mm - 2 * margin, y1 = y0 + chart.patch_mm - 2 * margin;
  const Eigen::Vector3d nan = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  double u_lo = 1e9, u_hi = -1e9, v_lo = 1e9, v_hi = -1e9;
  for (const cv::Point2d& c : {cv::Point2d(x0, y0), cv::Point2d(x1, y0), cv::Point2d(x1, y1), cv::Point2d(x0, y1)}) {
    const cv::Point2d px = Apply(image_from_lattice, c);
    u_lo = std::min(u_lo, px.x), u_hi = std::max(u_hi, px.x), v_lo = std::min(v_lo, px.y), v_hi = std::max(v_hi, px.y);
  }
  if (u_lo < 0 || v_lo < 0 || u_hi > rgb.width - 1 || v_hi > rgb.height - 1) return *why = "outside the picture", nan;
  const cv::Matx33d lattice_from_image = image_from_lattice.inv();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int count = 0, clipped = 0;
  for (int v = int(std::ceil(v_lo)); v <= int(v_hi); ++v)
    for (int u = int(std::ceil(u_lo)); u <= int(u_hi); ++u) {
      const cv::Point2d l = Apply(lattice_from_image, {double(u), double(v)});
      if (l.x < x0 || l.x > x1 || l.y < y0 || l.y > y1) continue;
      for (int c = 0; c < 3; ++c) sum[c] += rgb.at(u, v, c);
      clipped += rgb.at(u, v, 0) == 255 || rgb.at(u, v, 1) == 255 || rgb.at(u, v, 2) == 255;
      ++count;
    }
  if (count < 16) return *why = "too few pixels", nan;
  if (clipped > count / 100) return *why = "clipped (overexposed)", nan;
  return sum / count;
}

// Chart (column, row) of lattice cell (a, b) (counted from the grid's first cell) for each of
// the four rotations; -1 when the rotated grid does not have the chart's shape.
int ChartIndex(int rotation, int a, int b, int na, int nb, const ColorChart& chart) {
  const bool turned = rotation % 2 == 1;
  if ((turned ? nb : na) != chart.columns || (turned ? na : nb) != chart.rows) return -1;
  int column = a, row = b;
  if (rotation == 1) column = nb - 1 - b, row = a;
  if (rotation == 2) column = na - 1 - a, row = nb - 1 - b;
  if (rotation == 3) column = b, row = na - 1 - a;
  return row * chart.columns + column;
}

double Correlation(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = double(x.size());
  double mx = 0, my = 0;
  for (std::size_t k = 0; k < x.size(); ++k) mx += x[k] / n, my += y[k] / n;
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t k = 0; k < x.size(); ++k)
    sxy += (x[k] - mx) * (y[k] - my), sxx += (x[k] - mx) * (x[k] - mx), syy += (y[k] - my) * (y[k] - my);
  return sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : 0;
}

}  // namespace
namespace {

// Lattice mm of a chart point for a rotation (the inverse of ChartIndex's turn, in mm):
// (x, y, 1) = T (chart x, chart y, 1).
cv::Matx33d LatticeFromChart(int rotation, int i0, int j0, int na, int nb, const ColorChart& chart) {
  const double wl = (na - 1) * chart.PitchMm() + chart.patch_mm, hl = (nb - 1) * chart.PitchMm() + chart.patch_mm;
  const double b = chart.border_mm;
  // X = chart x - border, Y = chart y - border; lattice x' = x - i0 pitch, y' = y - j0 pitch.
  cv::Matx33d turn;
  if (rotation == 0) turn = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  if (rotation == 1) turn = {0, 1, 0, -1, 0, hl, 0, 0, 1};
  if (rotation == 2) turn = {-1, 0, wl, 0, -1, hl, 0, 0, 1};
  if (rotation == 3) turn = {0, -1, wl, 1, 0, 0, 0, 0, 1};
  const cv::Matx33d unborder(1, 0, -b, 0, 1, -b, 0, 0, 1);
  const cv::Matx33d shift(1, 0, i0 * chart.PitchMm(), 0, 1, j0 * chart.PitchMm(), 0, 0, 1);
  return shift * turn * unborder;
}

struct Lattice {
  std::vector<Cell> cells;
  cv::Matx33d image_from_lattice;
  int i0 = 0, j0 = 0, na = 0, nb = 0;
};

Lattice BestLattice(const std::vector<Quad>& quads, const ColorChart& chart) {
  std::vector<double> sides;
  for (const Quad& q : quads) sides.push_back(q.side_px);
  std::nth_element(sides.begin(), sides.begin() + sides.size() / 2, sides.end());
  const double median_side = sides[sides.size() / 2];
  std::vector<const Quad*> seeds;
  for (const Quad& q : quads) seeds.push_back(&q);
  std::sort(seeds.begin(), seeds.end(), [&](const Quad* a, const Quad* b) {
    return std::abs(a->side_px - median_side) < std::abs(b->side_px - median_side);
  });
  Lattice best;
  for (std::size_t s = 0; s < std::min<std::size_t>(seeds.size(), 12); ++s) {
    Lattice l;
    l.cells = GrowLattice(quads, *seeds[s], chart, &l.image_from_lattice);
    if (l.cells.size() > best.cells.size()) best = l;
  }
  if (best.cells.empty()) return best;
  int i1 = best.cells[0].i, j1 = best.cells[0].j;
  best.i0 = i1, best.j0 = j1;
  for (const Cell& c : best.cells)
    best.i0 = std::min(best.i0, c.i), best.j0 = std::min(best.j0, c.j), i1 = std::max(i1, c.i), j1 = std::max(j1, c.j);
  best.na = i1 - best.i0 + 1, best.nb = j1 - best.j0 + 1;
  return best;
}

double OutlineRmsPx(const Lattice& l, const ColorChart& chart) {
  std::vector<cv::Point2d> lattice_mm, image_px;
  Correspondences(l.cells, l.image_from_lattice, chart, &lattice_mm, &image_px);
  double sum = 0;
  for (std::size_t k = 0; k < image_px.size(); ++k) {
    const cv::Point2d d = Apply(l.image_from_lattice, lattice_mm[k]) - image_px[k];
    sum += d.dot(d);
  }
  return image_px.empty() ? 0 : std::sqrt(sum / image_px.size());
}

ColorChartDetection Refused(std::string reason) {
  ColorChartDetection d;
  d.reason = std::move(reason);
  return d;
}

}  // namespace

ColorChartDetection DetectColorChart(const Image8& rgb, const ColorChart& chart, const ColorChartDetectionOptions& o) {
  if (rgb.channels != 3 || rgb.width < 16 || rgb.height < 16) return Refused("not a color picture");
  const int patch_count = chart.rows * chart.columns;
  const std::vector<Quad> quads = FindQuads(rgb, o);
  if (int(quads.size()) < patch_count / 2)
    return Refused(std::to_string(quads.size()) + " patch-like squares in the picture; the chart " + chart.name +
                   " has " + std::to_string(patch_count));
  const Lattice lattice = BestLattice(quads, chart);
  if (int(lattice.cells.size()) < patch_count / 2)
    return Refused("only " + std::to_string(lattice.cells.size()) + " squares lie on one grid of the chart's pitch");
  if (std::max(lattice.na, lattice.nb) != std::max(chart.rows, chart.columns) ||
      std::min(lattice.na, lattice.nb) != std::min(chart.rows, chart.columns))
    return Refused("the patches found form a " + std::to_string(lattice.na) + " x " + std::to_string(lattice.nb) +
                   " grid, the chart is " + std::to_string(chart.columns) + " x " + std::to_string(chart.rows) +
                   " (partly hidden, or other squares in view)");

  // Every cell's mean, then the orientation whose reference brightness matches them best.
  std::vector<Eigen::Vector3d> means(patch_count);
  std::vector<std::string> why(patch_count);
  for (int b = 0; b < lattice.nb; ++b)
    for (int a = 0; a < lattice.na; ++a)
      means[b * lattice.na + a] = CellMean(rgb, lattice.image_from_lattice, lattice.i0 + a, lattice.j0 + b, chart,
                                           o.inner_fraction, &why[b * lattice.na + a]);
  std::vector<std::pair<double, int>> scores;
  for (int rotation = 0; rotation < 4; ++rotation) {
    std::vector<double> measured, reference;
    for (int b = 0; b < lattice.nb; ++b)
      for (int a = 0; a < lattice.na; ++a) {
        const int index = ChartIndex(rotation, a, b, lattice.na, lattice.nb, chart);
        if (index < 0 || !means[b * lattice.na + a].allFinite()) continue;
        const auto& srgb = chart.patches[index].srgb;
        measured.push_back(means[b * lattice.na + a].mean());
        reference.push_back((SrgbToLinear01(srgb[0]) + SrgbToLinear01(srgb[1]) + SrgbToLinear01(srgb[2])) / 3);
      }
    if (!measured.empty()) scores.push_back({Correlation(measured, reference), rotation});
  }
  std::sort(scores.rbegin(), scores.rend());
  if (scores.empty() || scores[0].first < o.min_orientation_correlation)
    return Refused("the patches' brightness does not match the chart " + chart.name + " in any orientation");
  if (scores.size() > 1 && scores[0].first - scores[1].first < o.min_orientation_margin)
    return Refused("the chart's orientation is ambiguous (two turns match its brightness almost equally)");

  const int rotation = scores[0].second;
  ColorChartDetection d;
  d.found = true;
  d.patches_outlined = int(lattice.cells.size());
  d.outline_rms_px = OutlineRmsPx(lattice, chart);
  d.patch_dn.assign(patch_count, Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN()));
  for (int b = 0; b < lattice.nb; ++b)
    for (int a = 0; a < lattice.na; ++a) {
      const int index = ChartIndex(rotation, a, b, lattice.na, lattice.nb, chart);
      d.patch_dn[index] = means[b * lattice.na + a];
      if (!why[b * lattice.na + a].empty()) d.unmeasured.push_back(chart.patches[index].name + ": " + why[b * lattice.na + a]);
    }
  const cv::Matx33d h =
      lattice.image_from_lattice * LatticeFromChart(rotation, lattice.i0, lattice.j0, lattice.na, lattice.nb, chart);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) d.image_from_chart(r, c) = h(r, c) / h(2, 2);
  return d;
}

}  // namespace colorscan::core
