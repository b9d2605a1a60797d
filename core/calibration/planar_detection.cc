#include "core/calibration/planar_detection.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>
#include <opencv2/aruco/charuco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "core/calibration/charuco_board.h"
#include "core/calibration/gray_picture.h"
#include "core/common/errors.h"

namespace colorscan::core {
namespace {

// The detectors want 8 bits; the sub-pixel refinement works on the float picture (rounding
// to 8 bits alone moved the simulated corners by ~0.02 px).
struct Grays {
  cv::Mat float_gray, gray8;
};

Grays MakeGrays(const Image8& picture, PixelFormat format) {
  Grays g;
  g.float_gray = GrayPicture(picture, format);
  g.float_gray.convertTo(g.gray8, CV_8U);
  return g;
}

// cornerSubPix on the picture smoothed by a Gaussian of `smooth_px` (0: not smoothed). On the
// sharp, box-integrated edges of a focused print the gradients are aliased to the pixel grid
// and pull a corner by up to 0.2 px; smoothing is symmetric about the corner and leaves a
// chessboard saddle where it is. Measured against the simulator's true corners (16 views of the
// chessboard, default rig): 0.080 px RMS unsmoothed on 8 bits, 0.019 px smoothed by 2 px
// (docs/calibration.md).
void RefineCorners(const cv::Mat& float_gray, int half_window_px, double smooth_px, std::vector<cv::Point2f>* corners) {
  cv::Mat smooth = float_gray;
  if (smooth_px > 0) cv::GaussianBlur(float_gray, smooth, cv::Size(0, 0), smooth_px);
  cv::cornerSubPix(smooth, *corners, cv::Size(half_window_px, half_window_px), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 100, 1e-5));
}

int SubPixHalfWindow(const std::vector<cv::Point2f>& corners, int per_row) {
  double nearest = 1e9;
  for (std::size_t i = 0; i + 1 < corners.size(); ++i)
    if ((i + 1) % std::size_t(per_row) != 0) nearest = std::min(nearest, double(cv::norm(corners[i + 1] - corners[i])));
  return std::clamp(int(nearest / 3), 2, 15);
}

void Refuse(PlanarDetection* d, const std::string& view_name, const std::string& why) {
  d->accepted = false;
  d->reason = view_name + ": " + why;
  d->ids.clear(), d->pixels.clear(), d->x_in_target_mm.clear();
}

// The sector-based detector at up to ~1000 px: on a 1280 x 1024 picture it finds every
// simulated view, strongly tilted ones included, in ~0.15 s at half size (1 s at full size;
// the classic detector misses boards tilted 55 degrees about a diagonal and takes ~10 s to
// give up). Its corners are only a start: they are refined at full size.
bool ChessboardSectorBased(const cv::Mat& gray8, const cv::Size& pattern, std::vector<cv::Point2f>* corners) {
  if (gray8.cols <= 1000) return cv::findChessboardCornersSB(gray8, pattern, *corners, 0);
  cv::Mat half;
  cv::resize(gray8, half, cv::Size(), 0.5, 0.5, cv::INTER_AREA);
  if (!cv::findChessboardCornersSB(half, pattern, *corners, 0)) return false;
  // Pixel i of the half picture averages full pixels 2i and 2i + 1: its centre is at 2i + 0.5.
  for (auto& c : *corners) c = 2 * c + cv::Point2f(0.5f, 0.5f);
  return true;
}

void Chessboard(const Grays& gray, const PlanarTarget& t, std::vector<cv::Point2f>* corners) {
  const cv::Size pattern(t.columns - 1, t.rows - 1);
  if (!ChessboardSectorBased(gray.gray8, pattern, corners)) {
    corners->clear();
    if (!cv::findChessboardCorners(gray.gray8, pattern, *corners, cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE)) {
      corners->clear();
      return;
    }
  }
  // Smoothed by up to 2 px, at most a third of the window's half size.
  const int half_window_px = SubPixHalfWindow(*corners, pattern.width);
  RefineCorners(gray.float_gray, half_window_px, std::min(2.0, half_window_px / 3.0), corners);
}

void Circles(const cv::Mat& gray, const PlanarTarget& t, std::vector<cv::Point2f>* centres) {
  cv::SimpleBlobDetector::Params params;
  params.minArea = 12;
  params.maxArea = float(gray.total()) / 20;
  const auto blobs = cv::SimpleBlobDetector::create(params);
  if (!cv::findCirclesGrid(gray, cv::Size(t.columns, t.rows), *centres, cv::CALIB_CB_ASYMMETRIC_GRID, blobs))
    centres->clear();
}

// The picture's white paper level in a marker's square: the median along the middle of the white
// margin between the marker and the square's edge (board points through the local homography h).
float MarginWhite(const cv::Mat& float_gray, const cv::Mat& h, const cv::Point2d& centre_mm, double half_mm) {
  std::vector<cv::Point2f> ring_mm, ring_px;
  for (int k = 0; k < 64; ++k) {
    const double a = -half_mm + 2 * half_mm * (k % 16) / 16.0;  // along each side in turn
    const cv::Point2d along[4] = {{a, -half_mm}, {half_mm, a}, {-a, half_mm}, {-half_mm, -a}};
    ring_mm.emplace_back(centre_mm + along[k / 16]);
  }
  cv::perspectiveTransform(ring_mm, ring_px, h);
  std::vector<float> values;
  for (const auto& p : ring_px) {
    const int x = int(std::lround(p.x)), y = int(std::lround(p.y));
    if (x >= 0 && y >= 0 && x < float_gray.cols && y < float_gray.rows) values.push_back(float_gray.at<float>(y, x));
  }
  if (values.empty()) return -1;
  std::nth_element(values.begin(), values.begin() + long(values.size() / 2), values.end());
  return values[values.size() / 2];
}

// The ChArUco picture with every marker painted over in its margin's white, so that the corners
// can be refined as a chessboard's (smoothed, a window of a third of a square) without the
// markers' edges pulling them. Each marker is mapped by the homography of the corners found
// within 2.3 squares of it (at least 4 also for a marker in the board's corner): locally the
// lens distortion is far below the 1 mm of white that the paint leaves between the marker's
// grown square and the chessboard squares' edges. Measured against the simulator's truth (24
// views, default rig): 0.035 px RMS, from 0.166 px with the markers left in (docs/calibration.md).
cv::Mat WithoutMarkers(const cv::Mat& float_gray, const PlanarTarget& t, const cv::aruco::CharucoBoard& board,
                       const std::vector<cv::Point2f>& corners, const std::vector<int>& ids) {
  cv::Mat painted = float_gray.clone();
  const std::vector<Eigen::Vector3d> points = t.Points();
  const double margin_mm = (t.square_mm - t.marker_mm) / 2;
  const double paint_half_mm = t.marker_mm / 2 + 0.6 * margin_mm, ring_half_mm = t.marker_mm / 2 + 0.5 * margin_mm;
  for (const auto& marker : board.objPoints) {
    cv::Point2d centre_mm(0, 0);
    for (const auto& c : marker) centre_mm += cv::Point2d(c.x, c.y) / 4.0;
    std::vector<cv::Point2f> near_mm, near_px;
    for (std::size_t i = 0; i < corners.size(); ++i) {
      const Eigen::Vector3d& x = points[std::size_t(ids[i])];
      if (std::hypot(x.x() - centre_mm.x, x.y() - centre_mm.y) < 2.3 * t.square_mm)
        near_mm.emplace_back(float(x.x()), float(x.y())), near_px.push_back(corners[i]);
    }
    if (near_mm.size() < 4) continue;
    const cv::Mat h = cv::findHomography(near_mm, near_px, 0);
    if (h.empty()) continue;
    const float white = MarginWhite(float_gray, h, centre_mm, ring_half_mm);
    if (white < 0) continue;
    const double d = paint_half_mm;
    std::vector<cv::Point2f> square_mm = {cv::Point2f(float(centre_mm.x - d), float(centre_mm.y - d)),
                                          cv::Point2f(float(centre_mm.x + d), float(centre_mm.y - d)),
                                          cv::Point2f(float(centre_mm.x + d), float(centre_mm.y + d)),
                                          cv::Point2f(float(centre_mm.x - d), float(centre_mm.y + d))};
    std::vector<cv::Point2f> square_px;
    cv::perspectiveTransform(square_mm, square_px, h);
    std::vector<cv::Point> fixed_point;  // 8 fractional bits (fillConvexPoly's shift)
    for (const auto& p : square_px) fixed_point.emplace_back(int(std::lround(p.x * 256)), int(std::lround(p.y * 256)));
    cv::fillConvexPoly(painted, fixed_point, cv::Scalar(white), cv::LINE_AA, 8);
  }
  return painted;
}

void Charuco(const Grays& gray, const PlanarTarget& t, std::vector<cv::Point2f>* corners, std::vector<int>* ids) {
  const auto board = MakeCharucoBoard(t);
  std::vector<std::vector<cv::Point2f>> marker_corners;
  std::vector<int> marker_ids;
  cv::aruco::detectMarkers(gray.gray8, board->dictionary, marker_corners, marker_ids);
  if (marker_ids.empty()) return;
  cv::aruco::interpolateCornersCharuco(marker_corners, marker_ids, gray.gray8, board, *corners, *ids);
  if (corners->empty()) return;
  // Refined again (the interpolation's own refinement leaves a bias of about half a pixel on
  // the simulated board), with a window that stays within the white margin around the
  // markers: a marker's edge inside the window would pull the corner.
  double square_px = 1e9;
  for (std::size_t i = 0; i + 1 < corners->size(); ++i)
    if ((*ids)[i + 1] == (*ids)[i] + 1) square_px = std::min(square_px, double(cv::norm((*corners)[i + 1] - (*corners)[i])));
  const double margin_share = (t.square_mm - t.marker_mm) / (2 * t.square_mm);
  const int half = std::clamp(int(square_px * margin_share), 2, 15);
  // Not smoothed: that would bring the markers' edges into the small window (measured: 0.17 px
  // RMS against the truth unsmoothed, 0.37 px smoothed by 2 px). This is only the start:
  RefineCorners(gray.float_gray, half, 0, corners);
  // then, the markers painted out, refined as a chessboard's corners are.
  const int chessboard_half = std::clamp(int(square_px / 3), 2, 15);
  RefineCorners(WithoutMarkers(gray.float_gray, t, *board, *corners, *ids), chessboard_half,
                std::min(2.0, chessboard_half / 3.0), corners);
}

// The smaller over the larger standard deviation of the points on the board: near 0 when the
// points lie on one line (no homography follows from them).
double Spread(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : points) mean += p.head<2>();
  mean /= double(points.size());
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const auto& p : points) scatter += (p.head<2>() - mean) * (p.head<2>() - mean).transpose();
  const Eigen::Vector2d eigen = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(scatter).eigenvalues();
  return eigen[1] > 0 ? std::sqrt(std::max(0.0, eigen[0]) / eigen[1]) : 0;
}

}  // namespace

std::string PlanarDetectionOptions::Validate() const {
  if (min_charuco_corners < 6) return "min_charuco_corners: at least 6";
  if (!(min_spread > 0 && min_spread < 1)) return "min_spread: between 0 and 1";
  return {};
}

PlanarDetection DetectPlanarTarget(const Image8& picture, PixelFormat format, const PlanarTarget& target,
                                   const std::string& view_name, const PlanarDetectionOptions& options) {
  if (const std::string problem = options.Validate(); !problem.empty())
    throw InputError("planar detection options: " + problem);
  if (picture.width <= 0 || picture.height <= 0) throw InputError(view_name + ": empty picture");
  const Grays gray = MakeGrays(picture, format);
  const std::vector<Eigen::Vector3d> points = target.Points();
  std::vector<cv::Point2f> found;
  std::vector<int> ids;
  PlanarDetection d;
  if (target.type == PlanarTargetType::kCharuco) {
    Charuco(gray, target, &found, &ids);
    if (int(found.size()) < options.min_charuco_corners) {
      Refuse(&d, view_name, "found " + std::to_string(found.size()) + " ChArUco corner(s), at least " +
                                std::to_string(options.min_charuco_corners) + " are needed: bring more of the board into the picture");
      return d;
    }
  } else {
    if (target.type == PlanarTargetType::kChessboard) Chessboard(gray, target, &found);
    else Circles(gray.gray8, target, &found);
    const char* what = target.type == PlanarTargetType::kChessboard ? "chessboard corners" : "circles";
    if (found.size() != points.size()) {
      Refuse(&d, view_name, std::string("the ") + std::to_string(points.size()) + " " + what + " of " + target.name +
                                " were not all found: the whole board must be in the picture, sharp and evenly lit");
      return d;
    }
    for (std::size_t i = 0; i < found.size(); ++i) ids.push_back(int(i));
  }
  for (std::size_t i = 0; i < found.size(); ++i) {
    if (ids[i] < 0 || std::size_t(ids[i]) >= points.size()) {
      Refuse(&d, view_name, "a corner id outside the board " + target.name + ": is it the right target?");
      return d;
    }
    d.ids.push_back(ids[i]);
    d.pixels.emplace_back(found[i].x, found[i].y);
    d.x_in_target_mm.push_back(points[std::size_t(ids[i])]);
  }
  if (Spread(d.x_in_target_mm) < options.min_spread) {
    Refuse(&d, view_name, "the points found lie nearly on one line; bring more rows of the board into the picture");
    return d;
  }
  d.accepted = true;
  return d;
}

CalibrationView ToCalibrationView(const std::string& name, const PlanarDetection& detection) {
  CalibrationView view;
  view.name = name;
  view.x_in_target_mm = detection.x_in_target_mm;
  view.pixels = detection.pixels;
  return view;
}

}  // namespace colorscan::core
