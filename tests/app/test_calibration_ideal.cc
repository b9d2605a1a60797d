// Issue 3's figure that matters, on sim:ideal (no speckle, microstep errors or filter shift): a
// scan with the calibration measured on the simulated rig lies within 0.05 mm RMS of the true
// surface. Calibrated as test_calibration_sim.cc does on sim (9 camera views of the drone
// target, every 2nd laser step at 3 placements, seed 1); the frame every 2nd step.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "app/calibration/sim_calibration.h"
#include "core/calibration/two_plane_target.h"
#include "core/common/progress.h"
#include "hardware/rig.h"
#include "hardware/sim/sim_world.h"
#include "tests/app/frame_scan_rms.h"

namespace colorscan::app {
namespace {

namespace fs = std::filesystem;

TEST(CalibrationOnSimIdeal, ScanWithTheMeasuredCalibrationIsWithinFiveHundredthsOfAMillimetre) {
  hw::Rig rig = hw::OpenRig("sim:ideal");
  SimCalibrationOptions options;
  options.target = core::TwoPlaneTargetByName("drone");
  options.camera_views = 9;
  options.laser_step_stride = 2;
  core::Calibration calibration;
  CalibrateCameraOnSim(rig, options, &calibration);
  core::SilentProgress progress;
  core::LaserPlaneCalibrationResult laser;
  ASSERT_TRUE(CalibrateLaserOnSim(rig, options, progress, &calibration, &laser));

  const std::string dir = (fs::temp_directory_path() / ("colorscan_calideal_" + std::to_string(::getpid()))).string();
  const double rms_mm = colorscan::testing::ScanSurfaceRmsMm(rig, calibration, "sim:ideal", dir);
  std::printf("sim:ideal, measured calibration: surface RMS %.4f mm\n", rms_mm);
  RecordProperty("surface_rms_mm", std::to_string(rms_mm));
  EXPECT_LT(rms_mm, 0.05);
}

}  // namespace
}  // namespace colorscan::app
