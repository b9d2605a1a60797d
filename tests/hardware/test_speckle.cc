#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "hardware/sim/speckle.h"
#include "tests/hardware/line_error_budget.h"

namespace colorscan::hw::sim {
namespace {

// ARCHITECTURE.md: about 0.05 mm of depth noise at f/4 on the default rig.
TEST(Speckle, TheDefaultRigsLimitIsTheUsualEstimate) {
  const SimRigConfig rig = DefaultSimRig();
  const SpeckleLimit limit = RigSpeckleLimit(rig, rig.TrueCalibration());
  // sin u = (16 mm / (2 * 4)) / 420 mm; theta about 25 degrees.
  EXPECT_NEAR(limit.sin_u, 2.0 / 420, 1e-4);
  EXPECT_NEAR(limit.triangulation_deg, 25, 1.5);
  EXPECT_NEAR(limit.depth_mm, 650e-6 / (2 * M_PI * limit.sin_u * std::sin(limit.triangulation_deg * M_PI / 180)), 1e-12);
  EXPECT_NEAR(limit.depth_mm, 0.05, 0.005);
  SimRigConfig f8 = rig;
  f8.camera.f_number = 8;
  EXPECT_NEAR(RigSpeckleLimit(f8, f8.TrueCalibration()).depth_mm, 2 * limit.depth_mm, 1e-9);  // halved aperture
}

double Contrast(const std::vector<float>& pattern, double* mean) {
  double sum = 0, square = 0;
  for (float p : pattern) sum += p, square += double(p) * p;
  *mean = sum / pattern.size();
  return std::sqrt(square / pattern.size() - *mean * *mean) / *mean;
}

// Fully developed speckle has contrast 1 at a point; a pixel averages the grains it holds, so
// the contrast falls as the aperture opens (smaller grains): f/16 grains span several pixels,
// f/2 grains are a quarter pixel.
TEST(Speckle, PatternHasMeanOneAndItsContrastFollowsTheAperture) {
  SimRigConfig rig = DefaultSimRig();
  rig.camera.width_px = 256;
  rig.camera.height_px = 256;
  const std::vector<char> all(256 * 256, 1);
  double previous_contrast = 2, mean = 0, f16_contrast = 0;
  for (double f_number : {16.0, 4.0, 2.0}) {
    rig.camera.f_number = f_number;
    const double contrast = Contrast(SpecklePattern(rig, all, 1), &mean);
    if (f_number == 16) f16_contrast = contrast;
    EXPECT_NEAR(mean, 1.0, 0.1) << "f/" << f_number;
    EXPECT_LT(contrast, previous_contrast) << "f/" << f_number;
    EXPECT_GT(contrast, 0.2) << "f/" << f_number;
    previous_contrast = contrast;
  }
  EXPECT_GT(f16_contrast, 0.8);  // grains of ~2 px: nearly the point statistics
}

TEST(Speckle, PixelsWithoutLaserLightAreLeftAlone) {
  SimRigConfig rig = DefaultSimRig();
  rig.camera.width_px = rig.camera.height_px = 64;
  std::vector<char> some(64 * 64, 0);
  some[100] = 1;
  const std::vector<float> pattern = SpecklePattern(rig, some, 3);
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    if (i != 100) {
      EXPECT_EQ(pattern[i], 1.f);
    }
  }
}

// A quarter of the default sweep (every 4th step) of the built-in object with the true
// calibration, points against the true surface.
double ScanRmsMm(bool speckle, double* limit_mm, const core::LaserLineOptions& line = {}) {
  SimRigConfig rig = SimRigByName("sim:ideal");
  rig.speckle = speckle;
  std::size_t points = 0;
  const double rms_mm = FrameSurfaceRmsMm(rig, line, rig.stepper.first_step, rig.stepper.step_count, 4, &points);
  EXPECT_GT(points, 10000u);
  *limit_mm = RigSpeckleLimit(rig, rig.TrueCalibration()).depth_mm;
  return rms_mm;
}

// The floor: with speckle on, the scanned points within 1.2x the rig's speckle limit
// (RMS to the true surface); and the speckle is really there: it at least triples the error of
// the same scan without it.
TEST(Speckle, ScannedPointsStayWithinTheSpeckleLimit) {
  double limit_mm = 0;
  const double with = ScanRmsMm(true, &limit_mm), without = ScanRmsMm(false, &limit_mm);
  std::printf("surface RMS with speckle %.4f mm, without %.4f mm, limit %.4f mm (ratio %.2f)\n", with, without,
              limit_mm, with / limit_mm);
  EXPECT_LE(with, 1.2 * limit_mm);
  EXPECT_GT(with, 3 * without);
}

// Issues 3 and 5 on `sim` itself (speckle, microstep errors and filter shift on): frame 0
// with the true calibration, every 2nd step of the middle half of the sweep, clearly within
// 1.2x the speckle limit: at most 1.1x (rule 9's averaging along the line; every row on its
// own it was 1.21x, docs/accuracy.md).
TEST(Speckle, AFrameOnSimIsClearlyWithinTheSpeckleLimit) {
  const SimRigConfig rig = SimRigByName("sim");
  std::size_t points = 0;
  const double rms_mm = FrameSurfaceRmsMm(rig, {}, rig.stepper.step_count / 4, rig.stepper.step_count / 2, 2, &points);
  const double limit_mm = RigSpeckleLimit(rig, rig.TrueCalibration()).depth_mm;
  std::printf("sim, middle half every 2nd step: %zu points, surface RMS %.4f mm, limit %.4f mm (ratio %.2f)\n", points,
              rms_mm, limit_mm, rms_mm / limit_mm);
  EXPECT_GT(points, 10000u);
  EXPECT_LE(rms_mm, 1.1 * limit_mm);
}

// The other line methods under speckle, for the record (docs/accuracy.md).
TEST(Speckle, EachLineMethodUnderSpeckle) {
  double limit_mm = 0;
  for (core::LineMethod method : {core::LineMethod::kCenterOfGravity, core::LineMethod::kSteger}) {
    core::LaserLineOptions line;
    line.method = method;
    const double with = ScanRmsMm(true, &limit_mm, line);
    std::printf("%s: surface RMS with speckle %.4f mm, limit %.4f mm (ratio %.2f)\n", core::LineMethodName(method), with,
                limit_mm, with / limit_mm);
    EXPECT_LE(with, 1.5 * limit_mm);
  }
}

TEST(Speckle, GroundTruthRecordsTheLimit) {
  const std::string dir = (std::filesystem::temp_directory_path() / ("colorscan_speckle_truth_" + std::to_string(::getpid()))).string();
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  SimRigConfig rig = DefaultSimRig();
  rig.speckle = true;
  WriteSpeckleTruth(dir + "/speckle.json", rig, rig.TrueCalibration());
  std::ifstream in(dir + "/speckle.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_TRUE(j["speckle"].get<bool>());
  EXPECT_NEAR(j["speckle_limit_mm"].get<double>(), RigSpeckleLimit(rig, rig.TrueCalibration()).depth_mm, 1e-12);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace colorscan::hw::sim
