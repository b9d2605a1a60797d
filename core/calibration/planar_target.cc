#include "core/calibration/planar_target.h"

#include <cmath>
#include <filesystem>

#include <opencv2/aruco.hpp>

#include "core/calibration/charuco_board.h"
#include "core/calibration/target_file.h"
#include "core/common/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/json_fields.h"

namespace colorscan::core {
namespace {

// resources/targets/*.json, compiled in so the binaries run from anywhere.
const char* const kChessboardJson =
#include "chessboard_target.inc"
    ;
const char* const kCharucoJson =
#include "charuco_target.inc"
    ;
const char* const kCirclesJson =
#include "circles_target.inc"
    ;

struct BuiltIn {
  const char* name;
  const char* json;
  const char* source;
};
const BuiltIn kBuiltIns[] = {{"chessboard", kChessboardJson, "resources/targets/chessboard.json"},
                             {"charuco", kCharucoJson, "resources/targets/charuco.json"},
                             {"circles", kCirclesJson, "resources/targets/circles.json"}};

bool ParseType(const std::string& text, PlanarTargetType* type) {
  for (PlanarTargetType t : {PlanarTargetType::kChessboard, PlanarTargetType::kCharuco,
                             PlanarTargetType::kAsymmetricCircles})
    if (text == ToString(t)) {
      *type = t;
      return true;
    }
  return false;
}

}  // namespace

const char* ToString(PlanarTargetType type) {
  switch (type) {
    case PlanarTargetType::kChessboard: return "chessboard";
    case PlanarTargetType::kCharuco: return "charuco";
    case PlanarTargetType::kAsymmetricCircles: return "asymmetric-circles";
  }
  return "?";
}

std::string PlanarTarget::Validate() const {
  if (rows < 2 || rows > 200) return "rows: from 2 to 200";
  if (columns < 2 || columns > 200) return "columns: from 2 to 200";
  if (!(margin_mm >= 0 && margin_mm < 1e4)) return "margin_mm: from 0 to 10 m";
  if (!(black_reflectance < white_reflectance - 0.2)) return "black_reflectance: well below white_reflectance";
  if (type == PlanarTargetType::kAsymmetricCircles) {
    if (rows < 3) return "rows: at least 3 for a circle grid";
    if (!(spacing_mm > 0 && spacing_mm < 1e4)) return "spacing_mm: a positive length below 10 m";
    if (!(circle_diameter_mm > 0 && circle_diameter_mm < spacing_mm * std::sqrt(2.0) * 0.9))
      return "circle_diameter_mm: above 0 and well below spacing_mm * sqrt(2) (circles must not touch)";
    return {};
  }
  if (rows < 3 || columns < 3) return "rows: at least 3 squares each way (2 x 2 inner corners)";
  if (!(square_mm > 0 && square_mm < 1e4)) return "square_mm: a positive length below 10 m";
  if (type == PlanarTargetType::kCharuco && !(marker_mm > 0 && marker_mm < square_mm))
    return "marker_mm: above 0 and below square_mm";
  return {};
}

std::vector<Eigen::Vector3d> PlanarTarget::Points() const {
  std::vector<Eigen::Vector3d> points;
  if (type == PlanarTargetType::kAsymmetricCircles) {
    // OpenCV's asymmetric grid: every other row shifted by half the period (2 * spacing).
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < columns; ++j) points.emplace_back((2 * j + i % 2) * spacing_mm, i * spacing_mm, 0);
    return points;
  }
  if (type == PlanarTargetType::kCharuco) {
    const auto board = MakeCharucoBoard(*this);  // held: the corners live in the board
    for (const cv::Point3f& p : board->chessboardCorners) points.emplace_back(p.x, p.y, 0);
    return points;
  }
  for (int r = 1; r < rows; ++r)
    for (int c = 1; c < columns; ++c) points.emplace_back(c * square_mm, r * square_mm, 0);
  return points;
}

Eigen::Vector4d PlanarTarget::Extent() const {
  if (type == PlanarTargetType::kAsymmetricCircles) {
    const double radius = circle_diameter_mm / 2;
    return {-radius - margin_mm, (2 * (columns - 1) + 1) * spacing_mm + radius + margin_mm, -radius - margin_mm,
            (rows - 1) * spacing_mm + radius + margin_mm};
  }
  return {-margin_mm, columns * square_mm + margin_mm, -margin_mm, rows * square_mm + margin_mm};
}

PlanarTarget ParsePlanarTarget(const std::string& json_text, const std::string& source_name) {
  const JsonFields f(source_name);
  const Json root = ParseTargetFile(f, json_text);
  PlanarTarget t;
  if (!ParseType(f.String(f.Get(root, "type", ""), "type"), &t.type))
    f.Fail("type", "\"chessboard\", \"charuco\" or \"asymmetric-circles\"");
  t.name = root.contains("name") ? f.String(root["name"], "name") : ToString(t.type);
  t.rows = f.Integer(f.Get(root, "rows", ""), "rows", 2, 200);
  t.columns = f.Integer(f.Get(root, "columns", ""), "columns", 2, 200);
  t.margin_mm = NumberOr(f, root, "", "margin_mm", t.margin_mm, 0, 1e4);
  t.white_reflectance = NumberOr(f, root, "", "white_reflectance", t.white_reflectance, 0.05, 1);
  t.black_reflectance = NumberOr(f, root, "", "black_reflectance", t.black_reflectance, 0, 1);
  if (t.type == PlanarTargetType::kAsymmetricCircles) {
    t.spacing_mm = f.NumberIn(f.Get(root, "spacing_mm", ""), "spacing_mm", 1e-3, 1e4);
    t.circle_diameter_mm = f.NumberIn(f.Get(root, "circle_diameter_mm", ""), "circle_diameter_mm", 1e-3, 1e4);
  } else {
    t.square_mm = f.NumberIn(f.Get(root, "square_mm", ""), "square_mm", 1e-3, 1e4);
  }
  if (t.type == PlanarTargetType::kCharuco) {
    t.marker_mm = f.NumberIn(f.Get(root, "marker_mm", ""), "marker_mm", 1e-3, 1e4);
    t.dictionary = f.String(f.Get(root, "dictionary", ""), "dictionary");
    const auto dictionary = CharucoDictionary(t.dictionary, source_name);
    if (dictionary->bytesList.rows < t.rows * t.columns / 2)
      f.Fail("dictionary", "one with at least " + std::to_string(t.rows * t.columns / 2) + " markers for this board");
  }
  FailOnProblem(f, t.Validate());
  return t;
}

PlanarTarget PlanarTargetByName(const std::string& spec) {
  for (const BuiltIn& b : kBuiltIns)
    if (spec == b.name) return ParsePlanarTarget(b.json, b.source);
  if (!std::filesystem::is_regular_file(spec))
    throw InputError("--target " + spec + ": not a known target (chessboard, charuco, circles) and no such file");
  return ParsePlanarTarget(ReadWholeFile(spec), spec);
}

bool IsPlanarTargetSpec(const std::string& spec) {
  for (const BuiltIn& b : kBuiltIns)
    if (spec == b.name) return true;
  if (!std::filesystem::is_regular_file(spec)) return false;
  try {
    const Json root = Json::parse(ReadWholeFile(spec));
    PlanarTargetType type;
    return root.is_object() && root.contains("type") && root["type"].is_string() &&
           ParseType(root["type"].get<std::string>(), &type);
  } catch (const std::exception&) {
    return false;  // not JSON: the two-plane parser names the problem
  }
}

PlanarPattern::PlanarPattern(const PlanarTarget& target) : target_(target) {
  if (target.type != PlanarTargetType::kCharuco) return;
  const auto board = MakeCharucoBoard(target);
  marker_of_square_.assign(std::size_t(target.rows) * target.columns, -1);
  const int bits = board->dictionary->markerSize;
  for (std::size_t m = 0; m < board->ids.size(); ++m) {
    cv::Mat image;
    cv::aruco::drawMarker(board->dictionary, board->ids[m], bits + 2, image, 1);
    Marker marker;
    // The marker's corners in the board's frame: 0 is the top-left of the marker's picture.
    const auto& c = board->objPoints[m];
    marker.x0_mm = std::min({c[0].x, c[1].x, c[2].x, c[3].x});
    marker.y0_mm = std::min({c[0].y, c[1].y, c[2].y, c[3].y});
    marker.cells = bits + 2;
    const bool flip_y = c[3].y < c[0].y, flip_x = c[1].x < c[0].x;
    marker.black.resize(std::size_t(marker.cells) * marker.cells);
    for (int v = 0; v < marker.cells; ++v)
      for (int u = 0; u < marker.cells; ++u) {
        const int iu = flip_x ? marker.cells - 1 - u : u, iv = flip_y ? marker.cells - 1 - v : v;
        marker.black[std::size_t(v) * marker.cells + u] = image.at<std::uint8_t>(iv, iu) < 128;
      }
    const int c_index = int((marker.x0_mm + target.marker_mm / 2) / target.square_mm);
    const int r_index = int((marker.y0_mm + target.marker_mm / 2) / target.square_mm);
    if (c_index >= 0 && c_index < target.columns && r_index >= 0 && r_index < target.rows)
      marker_of_square_[std::size_t(r_index) * target.columns + c_index] = int(markers_.size());
    markers_.push_back(std::move(marker));
  }
}

bool PlanarPattern::BlackAt(double x, double y) const {
  const PlanarTarget& t = target_;
  if (t.type == PlanarTargetType::kAsymmetricCircles) {
    const double s = t.spacing_mm, r = t.circle_diameter_mm / 2;
    const int i = int(std::lround(y / s));
    if (i < 0 || i >= t.rows) return false;
    const int j = int(std::lround((x / s - i % 2) / 2));
    if (j < 0 || j >= t.columns) return false;
    const double dx = x - (2 * j + i % 2) * s, dy = y - i * s;
    return dx * dx + dy * dy < r * r;
  }
  if (x < 0 || y < 0 || x >= t.columns * t.square_mm || y >= t.rows * t.square_mm) return false;
  const int c = int(x / t.square_mm), r = int(y / t.square_mm);
  if (t.type == PlanarTargetType::kChessboard) return (r + c) % 2 == 0;
  const int index = marker_of_square_[std::size_t(r) * t.columns + c];
  if (index < 0) return true;  // a black square
  const Marker& m = markers_[std::size_t(index)];
  const double u = (x - m.x0_mm) / t.marker_mm, v = (y - m.y0_mm) / t.marker_mm;
  if (u < 0 || u >= 1 || v < 0 || v >= 1) return false;  // the white margin around the marker
  return m.black[std::size_t(int(v * m.cells)) * m.cells + std::size_t(int(u * m.cells))];
}

float PlanarPattern::ReflectanceAt(double x, double y) const {
  const Eigen::Vector4d e = target_.Extent();
  if (x < e[0] || x > e[1] || y < e[2] || y > e[3]) return -1;
  return float(BlackAt(x, y) ? target_.black_reflectance : target_.white_reflectance);
}

}  // namespace colorscan::core
