#include "core/calibration/color_chart.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/common/errors.h"
#include "core/io/atomic_file.h"
#include "core/calibration/target_file.h"
#include "core/io/json_fields.h"

namespace colorscan::core {
namespace {

// resources/targets/colorchecker24.json, compiled in so the binaries run from anywhere.
const char* const kColorCheckerJson =
#include "colorchecker24_target.inc"
    ;

// The type; format and version are checked as in every target file (ParseTargetFile).
void CheckType(const JsonFields& f, const Json& root) {
  if (f.String(f.Get(root, "type", ""), "type") != "color-chart") f.Fail("type", "\"color-chart\"");
}

std::vector<ColorPatch> ParsePatches(const JsonFields& f, const Json& patches) {
  if (!patches.is_array()) f.Fail("patches", "an array of {\"name\", \"srgb\"}");
  std::vector<ColorPatch> out;
  for (std::size_t i = 0; i < patches.size(); ++i) {
    const std::string path = "patches[" + std::to_string(i) + "]";
    ColorPatch p;
    p.name = f.String(f.Get(patches[i], "name", path), path + ".name");
    const auto srgb = f.Numbers(f.Get(patches[i], "srgb", path), path + ".srgb", 3);
    for (int c = 0; c < 3; ++c) {
      if (srgb[c] < 0 || srgb[c] > 255 || srgb[c] != std::floor(srgb[c]))
        f.Fail(path + ".srgb", "three integers from 0 to 255");
      p.srgb[c] = int(srgb[c]);
    }
    out.push_back(p);
  }
  return out;
}

}  // namespace

Eigen::Vector2d ColorChart::PatchCornerMm(int row, int column) const {
  return {border_mm + column * PitchMm(), border_mm + row * PitchMm()};
}

int ColorChart::PatchAt(const Eigen::Vector2d& x) const {
  const double px = x.x() - border_mm, py = x.y() - border_mm;
  if (px < 0 || py < 0) return -1;
  const int column = int(px / PitchMm()), row = int(py / PitchMm());
  if (column >= columns || row >= rows) return -1;
  if (px - column * PitchMm() > patch_mm || py - row * PitchMm() > patch_mm) return -1;  // in a gap
  return row * columns + column;
}

std::string ColorChart::Validate() const {
  if (rows < 2 || rows > 20) return "rows: from 2 to 20";
  if (columns < 2 || columns > 20) return "columns: from 2 to 20";
  if (!(patch_mm > 0 && patch_mm < 1000)) return "patch_mm: a positive length below 1 m";
  if (!(gap_mm > 0 && gap_mm < patch_mm)) return "gap_mm: above 0 and below patch_mm (the detector needs the gaps)";
  if (!(border_mm >= 0 && border_mm < 1000)) return "border_mm: 0 or more";
  if (!(board_reflectance >= 0 && board_reflectance <= 1)) return "board_reflectance: from 0 to 1";
  if (int(patches.size()) != rows * columns) return "patches: rows * columns of them";
  return {};
}

ColorChart ParseColorChart(const std::string& json_text, const std::string& source_name) {
  const JsonFields f(source_name);
  const Json root = ParseTargetFile(f, json_text);
  CheckType(f, root);
  ColorChart chart;
  if (root.contains("name")) chart.name = f.String(root["name"], "name");
  chart.rows = f.Integer(f.Get(root, "rows", ""), "rows", 2, 20);
  chart.columns = f.Integer(f.Get(root, "columns", ""), "columns", 2, 20);
  chart.patch_mm = f.NumberIn(f.Get(root, "patch_mm", ""), "patch_mm", 1e-3, 1000);
  chart.gap_mm = f.NumberIn(f.Get(root, "gap_mm", ""), "gap_mm", 1e-3, 1000);
  chart.border_mm = f.NumberIn(f.Get(root, "border_mm", ""), "border_mm", 0, 1000);
  if (root.contains("board_reflectance"))
    chart.board_reflectance = f.NumberIn(root["board_reflectance"], "board_reflectance", 0, 1);
  chart.patches = ParsePatches(f, f.Get(root, "patches", ""));
  FailOnProblem(f, chart.Validate());
  return chart;
}

ColorChart ColorChartByName(const std::string& spec) {
  if (spec == "colorchecker24")
    return ParseColorChart(kColorCheckerJson, "resources/targets/colorchecker24.json");
  if (!std::filesystem::exists(spec))
    throw InputError("--chart " + spec + ": not a known chart (colorchecker24) and no such file");
  return ParseColorChart(ReadWholeFile(spec), spec);
}

double SrgbToLinear01(double srgb_255) {
  const double s = srgb_255 / 255.0;
  return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
}

double LinearToSrgb255(double linear) {
  const double c = std::clamp(linear, 0.0, 1.0);
  return 255.0 * (c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055);
}

}  // namespace colorscan::core
