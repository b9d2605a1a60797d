#include "core/calibration/two_plane_target.h"

#include <filesystem>

#include "core/calibration/target_file.h"
#include "core/common/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/json_fields.h"

namespace colorscan::core {
namespace {

// resources/targets/drone.json, compiled in so the binaries run from anywhere.
const char* const kDroneJson =
#include "drone_target.inc"
    ;

}  // namespace

std::string TwoPlaneTarget::Validate() const {
  if (rows < 2 || rows > 1000) return "rows: from 2 to 1000";
  if (columns < 2 || columns > 1000) return "columns: from 2 to 1000";
  if (!(pitch_mm > 0 && pitch_mm < 1e4)) return "pitch_mm: a positive length below 10 m";
  if (!(pit_diameter_mm > 0 && pit_diameter_mm < pitch_mm)) return "pit_diameter_mm: above 0 and below pitch_mm";
  const double radius = pit_diameter_mm / 2;
  if (!(first_column_mm > radius)) return "first_column_mm: more than the pit radius (a pit must not cut the edge)";
  if (!(first_row_mm > radius)) return "first_row_mm: more than the pit radius";
  if (!(plane_width_mm >= first_column_mm + (columns - 1) * pitch_mm + radius))
    return "plane_width_mm: wide enough for every pit column";
  if (!(plane_height_mm >= first_row_mm + (rows - 1) * pitch_mm + radius))
    return "plane_height_mm: high enough for every pit row";
  if (!(pit_reflectance < plate_reflectance - 0.05)) return "pit_reflectance: well below plate_reflectance";
  return {};
}

Eigen::Vector3d TwoPlaneTarget::PitCenter(TargetPlane plane, int row, int column) const {
  const double across = first_column_mm + column * pitch_mm;
  const double z = first_row_mm + row * pitch_mm;
  return plane == TargetPlane::kA ? Eigen::Vector3d(across, 0, z) : Eigen::Vector3d(0, across, z);
}

TwoPlaneTarget ParseTwoPlaneTarget(const std::string& json_text, const std::string& source_name) {
  const JsonFields f(source_name);
  const Json root = ParseTargetFile(f, json_text);
  if (f.String(f.Get(root, "type", ""), "type") != "two-plane") f.Fail("type", "\"two-plane\"");
  TwoPlaneTarget t;
  if (root.contains("name")) t.name = f.String(root["name"], "name");
  t.rows = f.Integer(f.Get(root, "rows", ""), "rows", 2, 1000);
  t.columns = f.Integer(f.Get(root, "columns", ""), "columns", 2, 1000);
  t.pitch_mm = f.NumberIn(f.Get(root, "pitch_mm", ""), "pitch_mm", 1e-3, 1e4);
  t.pit_diameter_mm = f.NumberIn(f.Get(root, "pit_diameter_mm", ""), "pit_diameter_mm", 1e-3, 1e4);
  t.first_column_mm = f.NumberIn(f.Get(root, "first_column_mm", ""), "first_column_mm", 0, 1e4);
  t.first_row_mm = f.NumberIn(f.Get(root, "first_row_mm", ""), "first_row_mm", 0, 1e4);
  t.plane_width_mm = f.NumberIn(f.Get(root, "plane_width_mm", ""), "plane_width_mm", 0, 1e5);
  t.plane_height_mm = f.NumberIn(f.Get(root, "plane_height_mm", ""), "plane_height_mm", 0, 1e5);
  if (root.contains("plate_reflectance")) t.plate_reflectance = f.NumberIn(root["plate_reflectance"], "plate_reflectance", 0.05, 1);
  if (root.contains("pit_reflectance")) t.pit_reflectance = f.NumberIn(root["pit_reflectance"], "pit_reflectance", 0, 1);
  FailOnProblem(f, t.Validate());
  return t;
}

TwoPlaneTarget TwoPlaneTargetByName(const std::string& spec) {
  if (spec == "drone") return ParseTwoPlaneTarget(kDroneJson, "resources/targets/drone.json");
  if (!std::filesystem::exists(spec))
    throw InputError("--target " + spec + ": not a known target (drone) and no such file");
  return ParseTwoPlaneTarget(ReadWholeFile(spec), spec);
}

}  // namespace colorscan::core
