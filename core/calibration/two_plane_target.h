#pragma once
// The paper's calibration drone (section 4.1, Fig. 4): two perpendicular planes, each with a
// grid of equally spaced circular pits. The target's frame is the world frame: plane A holds
// the points (x, 0, z) with x >= 0, plane B the points (0, y, z) with y >= 0, the common edge
// is the z axis, z up, in mm. Definitions live in resources/targets/ (drone.json is built in).

#include <string>
#include <vector>

#include <Eigen/Core>

namespace colorscan::core {

enum class TargetPlane { kA = 0, kB = 1 };  // A: y = 0, B: x = 0

struct TwoPlaneTarget {
  std::string name = "drone";
  int rows = 8;                 // pit rows along z, on each plane (>= 2)
  int columns = 9;              // pit columns away from the edge, on each plane (>= 2)
  double pitch_mm = 10;         // between neighbouring pit centres (> 0)
  double pit_diameter_mm = 5;   // (0, pitch_mm)
  double first_column_mm = 10;  // distance of column 0 from the edge (> pit radius)
  double first_row_mm = 10;     // height of row 0 above the bottom (> pit radius)
  double plane_width_mm = 100;  // each plane's extent away from the edge
  double plane_height_mm = 90;  // each plane's extent along z
  double plate_reflectance = 0.85;  // of the matt white plate, 0..1 (for the white balance)
  double pit_reflectance = 0.10;    // of a pit's floor as the camera sees it, below plate_reflectance

  // Empty when valid, else what is wrong, naming the field.
  std::string Validate() const;
  // The pit's centre on the plane's surface, in target coordinates (mm).
  Eigen::Vector3d PitCenter(TargetPlane plane, int row, int column) const;
  int PitsPerPlane() const { return rows * columns; }
};

// Parses a target JSON ("format": "colorscan-target", "type": "two-plane"). Throws InputError
// naming the source and the field.
TwoPlaneTarget ParseTwoPlaneTarget(const std::string& json_text, const std::string& source_name);
// "drone" (resources/targets/drone.json, built in) or the path of a target JSON file.
TwoPlaneTarget TwoPlaneTargetByName(const std::string& spec);

}  // namespace colorscan::core
