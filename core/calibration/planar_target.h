#pragma once
// The planar calibration boards service engineers already own: a chessboard, a ChArUco board
// and an asymmetric circle grid (OpenCV's layouts, so boards printed with OpenCV's tools work).
// Definitions live in resources/targets/ (chessboard.json, charuco.json, circles.json are
// built in). The target frame: x along the columns, y along the rows, the board at z = 0, mm.
// These serve the camera calibration by Zhang's method (zhang_calibration.h).

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace colorscan::core {

enum class PlanarTargetType { kChessboard, kCharuco, kAsymmetricCircles };
const char* ToString(PlanarTargetType type);  // the JSON "type": chessboard, charuco, asymmetric-circles

struct PlanarTarget {
  PlanarTargetType type = PlanarTargetType::kChessboard;
  std::string name = "chessboard";
  int rows = 7;                    // squares (chessboard, ChArUco) or circle rows (>= 2; circles >= 3)
  int columns = 10;                // squares, or circles per row (>= 2)
  double square_mm = 25;           // chessboard and ChArUco: a square's side (> 0)
  double marker_mm = 0;            // ChArUco: the marker's side, (0, square_mm)
  std::string dictionary;          // ChArUco: an OpenCV predefined dictionary, e.g. DICT_5X5_100
  double spacing_mm = 0;           // circles: half the distance between circles in a row (> 0)
  double circle_diameter_mm = 0;   // circles: (0, spacing_mm * sqrt 2)
  double margin_mm = 10;           // white border around the pattern (>= 0)
  double white_reflectance = 0.85; // of the paper, 0..1
  double black_reflectance = 0.06; // of the print, below white_reflectance

  // Empty when valid, else what is wrong, naming the field.
  std::string Validate() const;
  // The points the detector reports, by id: inner corners row-major ((rows-1) x (columns-1))
  // for the chessboard and ChArUco (OpenCV's ChArUco ids), circle centres row-major for the grid.
  std::vector<Eigen::Vector3d> Points() const;
  // The printed area including the margin, in target coordinates: [min_x, max_x] x [min_y, max_y].
  Eigen::Vector4d Extent() const;
};

// Parses a target JSON ("format": "colorscan-target", "type": one of the planar types).
// Throws InputError naming the source and the field.
PlanarTarget ParsePlanarTarget(const std::string& json_text, const std::string& source_name);
// "chessboard", "charuco", "circles" (built in) or the path of a planar target JSON.
PlanarTarget PlanarTargetByName(const std::string& spec);
// True when `spec` names a built-in planar target or a target JSON whose type is planar.
bool IsPlanarTargetSpec(const std::string& spec);

// The printed pattern, for the simulated rig: reflectance at a point of the board.
class PlanarPattern {
 public:
  explicit PlanarPattern(const PlanarTarget& target);
  // Reflectance at (x, y) on the board (mm); outside the printed area: -1 (no board there).
  float ReflectanceAt(double x_mm, double y_mm) const;

 private:
  bool BlackAt(double x_mm, double y_mm) const;
  PlanarTarget target_;
  struct Marker {
    double x0_mm = 0, y0_mm = 0;   // top-left corner of the marker's black border
    int cells = 0;                 // bits per side including the border
    std::vector<std::uint8_t> black;  // cells x cells, row-major, 1 = black
  };
  std::vector<Marker> markers_;
  std::vector<int> marker_of_square_;  // ChArUco: index into markers_ per square, -1 = black square
};

}  // namespace colorscan::core
