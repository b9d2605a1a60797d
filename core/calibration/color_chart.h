#pragma once
// The 24-patch color chart (the ColorChecker Classic layout, resources/targets/colorchecker24.json,
// built in): its geometry on the board and the published sRGB of every patch. The chart's frame:
// x along a row (right), y down the columns, origin at the board's top-left corner, mm.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace colorscan::core {

struct ColorPatch {
  std::string name;
  std::array<int, 3> srgb{128, 128, 128};  // 8-bit sRGB (IEC 61966-2-1)
};

struct ColorChart {
  std::string name = "colorchecker24";
  int rows = 4, columns = 6;
  double patch_mm = 14, gap_mm = 3, border_mm = 5;
  double board_reflectance = 0.03;  // linear, the board between the patches
  std::vector<ColorPatch> patches;  // row by row, rows * columns of them

  double PitchMm() const { return patch_mm + gap_mm; }
  double WidthMm() const { return 2 * border_mm + columns * patch_mm + (columns - 1) * gap_mm; }
  double HeightMm() const { return 2 * border_mm + rows * patch_mm + (rows - 1) * gap_mm; }
  // The top-left corner of patch (row, column) in chart coordinates (mm).
  Eigen::Vector2d PatchCornerMm(int row, int column) const;
  // The patch under a chart point, or -1 on the board.
  int PatchAt(const Eigen::Vector2d& x_mm) const;
  // Empty when valid, else what is wrong, naming the field.
  std::string Validate() const;
};

// Parses a chart JSON ("format": "colorscan-target", "type": "color-chart"). Throws InputError
// naming the source and the field.
ColorChart ParseColorChart(const std::string& json_text, const std::string& source_name);
// "colorchecker24" (built in) or the path of a chart JSON file.
ColorChart ColorChartByName(const std::string& spec);

// 8-bit sRGB to linear 0..1 and back (IEC 61966-2-1's transfer function).
double SrgbToLinear01(double srgb_255);
double LinearToSrgb255(double linear);

}  // namespace colorscan::core
