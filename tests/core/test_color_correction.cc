// The color chart's definition, the white balance + color matrix fit, the matrix in the
// calibration file and in the point coloring. Camera values are synthesized from the chart's
// published colors through a known response, so the right matrix is known exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include <Eigen/LU>
#include <nlohmann/json.hpp>

#include "core/calibration/calibration_file.h"
#include "core/calibration/color_chart.h"
#include "core/calibration/color_correction.h"
#include "core/common/errors.h"
#include "core/texture/color_mapping.h"

namespace colorscan::core {
namespace {

// A camera that sees scene RGB through crosstalk C under light L, gains k (white -> white_dn).
struct KnownCamera {
  Eigen::Matrix3d crosstalk = (Eigen::Matrix3d() << 0.7, 0.25, 0.05, 0.15, 0.7, 0.15, 0.05, 0.25, 0.7).finished();
  Eigen::Vector3d light{1.0, 0.8, 0.55};
  Eigen::Vector3d white_dn{230, 210, 190};
  double black_dn = 4;

  Eigen::Matrix3d SceneToDn() const {
    const Eigen::Vector3d white_response = crosstalk * light;
    const Eigen::Vector3d gain = (white_dn.array() - black_dn) / white_response.array();
    return gain.asDiagonal() * crosstalk * light.asDiagonal();
  }
  // The exact matrix after the white balance: diag(L)^-1 C^-1 diag(C L).
  Eigen::Matrix3d TrueMatrix() const {
    return light.cwiseInverse().asDiagonal() * crosstalk.inverse() * (crosstalk * light).asDiagonal();
  }
  std::vector<Eigen::Vector3d> PatchValues(const ColorChart& chart) const {
    std::vector<Eigen::Vector3d> dn;
    for (const ColorPatch& p : chart.patches) {
      const Eigen::Vector3d linear(SrgbToLinear01(p.srgb[0]), SrgbToLinear01(p.srgb[1]), SrgbToLinear01(p.srgb[2]));
      dn.push_back((SceneToDn() * linear).array() + black_dn);
    }
    return dn;
  }
};

TEST(ColorChart, TheBuiltInChartHasTheClassicLayoutAndReferenceColors) {
  const ColorChart chart = ColorChartByName("colorchecker24");
  ASSERT_EQ(chart.rows, 4);
  ASSERT_EQ(chart.columns, 6);
  ASSERT_EQ(chart.patches.size(), 24u);
  EXPECT_EQ(chart.patches[0].name, "dark skin");
  EXPECT_EQ(chart.patches[18].name, "white 9.5");
  EXPECT_EQ(chart.patches[18].srgb, (std::array<int, 3>{243, 243, 242}));
  EXPECT_EQ(chart.patches[23].srgb, (std::array<int, 3>{52, 52, 52}));
  // Geometry: patch (1, 2) starts at border + 2 pitches across, 1 pitch down; gaps are board.
  EXPECT_EQ(chart.PatchAt(chart.PatchCornerMm(1, 2) + Eigen::Vector2d(1, 1)), 8);
  EXPECT_EQ(chart.PatchAt(chart.PatchCornerMm(1, 2) + Eigen::Vector2d(chart.patch_mm + 1, 1)), -1);
  EXPECT_DOUBLE_EQ(chart.WidthMm(), 2 * 5 + 6 * 14 + 5 * 3);
}

TEST(ColorChart, ABadChartFileNamesTheField) {
  const std::string text = R"({"format": "colorscan-target", "version": 1, "type": "color-chart", "rows": 2,
    "columns": 2, "patch_mm": 10, "gap_mm": 2, "border_mm": 3, "patches": [{"name": "a", "srgb": [1, 2, 3]}]})";
  try {
    ParseColorChart(text, "chart.json");
    FAIL() << "accepted a chart with 1 patch for 2 x 2";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("patches"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("chart.json"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ColorChartByName("no-such-chart.json"), InputError);
}

// The chart file's header is every target file's (target_file.h): a newer version and a wrong
// format are refused by name.
TEST(ColorChart, ANewerOrForeignChartFileIsRefusedNamingTheHeaderField) {
  const std::string body = R"("type": "color-chart", "rows": 2, "columns": 2, "patch_mm": 10, "gap_mm": 2,
    "border_mm": 3, "patches": [{"name": "a", "srgb": [1, 2, 3]}, {"name": "b", "srgb": [4, 5, 6]},
    {"name": "c", "srgb": [7, 8, 9]}, {"name": "white", "srgb": [243, 243, 242]}]})";
  EXPECT_EQ(ParseColorChart(R"({"format": "colorscan-target", "version": 1, )" + body, "ok.json").patches.size(), 4u);
  for (const auto& [header, field] : {std::pair{R"({"format": "colorscan-target", "version": 3, )", "version 3"},
                                      std::pair{R"({"format": "something-else", "version": 1, )", "format"}}) {
    try {
      ParseColorChart(header + body, "chart.json");
      FAIL() << "accepted " << header;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("chart.json"), std::string::npos) << e.what();
    }
  }
}

TEST(ColorCorrection, TheFitRecoversTheKnownMatrixAndTheChartsColors) {
  const ColorChart chart = ColorChartByName("colorchecker24");
  const KnownCamera camera;
  const ColorFitResult fit = FitColorCorrection(chart, camera.PatchValues(chart), camera.black_dn);
  EXPECT_LT((fit.response.ccm - camera.TrueMatrix()).cwiseAbs().maxCoeff(), 1e-6) << fit.response.ccm;
  EXPECT_LT((fit.response.white_dn - camera.white_dn).cwiseAbs().maxCoeff(), 0.5) << fit.response.white_dn;
  EXPECT_LT(fit.rms, 0.5);
  ASSERT_EQ(fit.patches.size(), 24u);
  // Without the matrix this camera's colors are far off: the correction is what brings them in.
  EXPECT_GT(fit.rms_white_balance_only, 8.0);
}

TEST(ColorCorrection, NeutralsStayNeutralWithNoisyPatches) {
  const ColorChart chart = ColorChartByName("colorchecker24");
  const KnownCamera camera;
  std::vector<Eigen::Vector3d> dn = camera.PatchValues(chart);
  // +-0.2 DN: the noise of a patch's mean over a few thousand pixels is far below that.
  for (std::size_t i = 0; i < dn.size(); ++i)
    dn[i] += 0.2 * Eigen::Vector3d(std::sin(3.0 * i), std::cos(5.0 * i), std::sin(7.0 * i));
  dn[5] = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());  // one patch not measured
  const ColorFitResult fit = FitColorCorrection(chart, dn, camera.black_dn);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(fit.response.ccm.row(k).sum(), 1.0, 1e-12);
  EXPECT_EQ(fit.patches.size(), 23u);
  EXPECT_LT(fit.rms, 3.0);
  // A grey the white balance calls neutral comes out with three equal channels, and the white
  // patch exactly at its reference.
  const Eigen::Vector3d grey = CameraToLinear(fit.response, (fit.response.white_dn.array() - 4) * 0.3 + 4);
  EXPECT_NEAR(grey[0], grey[1], 1e-9);
  EXPECT_NEAR(grey[1], grey[2], 1e-9);
  const Eigen::Vector3d white = CameraToLinear(fit.response, dn[18]);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(white[k], SrgbToLinear01(chart.patches[18].srgb[k]), 1e-9);
}

TEST(ColorCorrection, TooFewPatchesOrNoWhiteAreRefusedNamingWhatIsMissing) {
  const ColorChart chart = ColorChartByName("colorchecker24");
  const KnownCamera camera;
  std::vector<Eigen::Vector3d> dn = camera.PatchValues(chart);
  std::vector<Eigen::Vector3d> few = dn;
  for (int i = 0; i < 14; ++i) few[i] = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  try {
    FitColorCorrection(chart, few, 4);
    FAIL() << "fitted on 10 patches";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("10 patches measured"), std::string::npos) << e.what();
  }
  std::vector<Eigen::Vector3d> no_white = dn;
  no_white[18] = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  try {
    FitColorCorrection(chart, no_white, 4);
    FAIL() << "fitted without the white patch";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("white 9.5"), std::string::npos) << e.what();
  }
}

TEST(ColorCorrection, ThePointColoringAppliesTheMatrix) {
  ColorResponse response;
  response.black_dn = 4;
  response.white_dn = {204, 204, 204};
  response.ccm << 1.2, -0.1, -0.1, -0.2, 1.4, -0.2, 0, -0.5, 1.5;
  Image8 rgb(4, 4, 3);
  for (int v = 0; v < 4; ++v)
    for (int u = 0; u < 4; ++u) rgb.row(v)[3 * u] = 104, rgb.row(v)[3 * u + 1] = 54, rgb.row(v)[3 * u + 2] = 44;
  const Rgb8 c = ColorPicture(rgb, response).At(1.5, 1.5);
  // balanced (0.5, 0.25, 0.2) -> linear (0.555, 0.21, 0.175)
  EXPECT_NEAR(c[0], LinearToSrgb255(0.555), 1.0);
  EXPECT_NEAR(c[1], LinearToSrgb255(0.21), 1.0);
  EXPECT_NEAR(c[2], LinearToSrgb255(0.175), 1.0);
}

Calibration CameraOnly() {
  Calibration cal;
  cal.camera.width_px = 640, cal.camera.height_px = 480;
  cal.camera.fx_px = cal.camera.fy_px = 1000, cal.camera.cx_px = 320, cal.camera.cy_px = 240;
  cal.camera_from_world.translation() = Eigen::Vector3d(0, 0, 400);
  cal.color.black_dn = 4;
  cal.color.white_dn = {220, 210, 200};
  return cal;
}

TEST(ColorCorrection, TheCalibrationFileKeepsTheMatrixAndOldFilesReadAsIdentity) {
  Calibration cal = CameraOnly();
  const std::string old_text = CalibrationToJson(cal);
  EXPECT_EQ(old_text.find("ccm"), std::string::npos);  // no chart measured: nothing written
  EXPECT_TRUE(ParseCalibration(old_text, "old.json").color.ccm.isIdentity(0));
  cal.color.ccm = KnownCamera().TrueMatrix();
  const std::string new_text = CalibrationToJson(cal);
  const Calibration back = ParseCalibration(new_text, "new.json");
  EXPECT_LT((back.color.ccm - cal.color.ccm).cwiseAbs().maxCoeff(), 1e-12);
  // A version-1 reader would ignore the matrix and scan wrong colours: the file says version 2,
  // and a version-1 file with a matrix is refused naming the version.
  nlohmann::json j = nlohmann::json::parse(new_text);
  EXPECT_EQ(j["version"], 2);
  j["version"] = 1;
  try {
    ParseCalibration(j.dump(), "cal.json");
    FAIL() << "a version-1 file with color.ccm was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("version"), std::string::npos) << e.what();
  }
}

TEST(ColorCorrection, ABadMatrixInTheFileIsRefusedNamingTheField) {
  Calibration cal = CameraOnly();
  cal.color.ccm = KnownCamera().TrueMatrix();
  for (auto change : {+[](nlohmann::json& j) { j["color"]["ccm"][0][0] = 5.0; },  // row no longer sums to 1
                      +[](nlohmann::json& j) { j["color"]["ccm"].erase(2); },
                      +[](nlohmann::json& j) { j["color"]["ccm"][1] = "x"; }}) {
    nlohmann::json j = nlohmann::json::parse(CalibrationToJson(cal));
    change(j);
    try {
      ParseCalibration(j.dump(), "cal.json");
      FAIL() << "accepted " << j["color"].dump();
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("color.ccm"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace colorscan::core
