// Laser exposure control in a scan on the simulated rig (app/scan/laser_exposure_control.h):
// the built-in object's dark base and blue collar return a red laser at about a tenth of its
// beige body. On a rig whose laser is 5x weaker than the default's (a dark object, or the
// exposure set for a white one), at the rig's fixed exposure most of their rows are too weak
// to be found.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "app/scan/scan_session.h"
#include "core/common/errors.h"
#include "hardware/rig.h"
#include "hardware/sim/sim_world.h"

namespace colorscan::app {
namespace {

struct FrameCounts {
  std::size_t points = 0, dark_points = 0;
};

// One frame (every 6th step) at this exposure mode; a point is on a dark region when its color
// (from the color picture, taken at the rig's exposure in every mode) has red below 110 of 255.
FrameCounts ScanWith(const std::string& rig_file, core::ExposureMode mode) {
  hw::Rig rig = hw::OpenRig(rig_file);
  rig.positioner->PlaceForFrame(0);
  FrameScanOptions options;
  options.step_stride = 6;
  options.laser_exposure.mode = mode;
  options.laser_exposure.multi_factors = {1, 4, 16};
  const double rig_exposure_us = rig.camera->ExposureUs();
  core::SilentProgress progress;
  bool cancelled = true;
  const core::OrganizedFrame frame = ScanFrame(rig, rig.simulation->true_calibration(), options, progress, &cancelled);
  EXPECT_FALSE(cancelled);
  EXPECT_FALSE(rig.laser->IsOn());
  EXPECT_EQ(rig.camera->ExposureUs(), rig_exposure_us);  // the color picture's exposure is back
  FrameCounts counts;
  for (int step = frame.first_step(); step < frame.first_step() + frame.step_count(); ++step)
    for (int row = 0; row < frame.rows(); ++row) {
      const core::FramePoint& p = frame.at(step, row);
      if (!p.valid) continue;
      ++counts.points;
      counts.dark_points += p.color[0] < 110;
    }
  return counts;
}

TEST(LaserExposureScan, AutoAndMultiExposureFindMoreOfTheDarkRegions) {
  const std::string rig_file =
      (std::filesystem::temp_directory_path() / ("colorscan_weak_laser_" + std::to_string(::getpid()) + ".json")).string();
  std::ofstream(rig_file) << R"({"format": "colorscan-rig", "version": 1, "laser": {"peak_dn": 42}})";
  const FrameCounts fixed = ScanWith(rig_file, core::ExposureMode::kFixed);
  const FrameCounts automatic = ScanWith(rig_file, core::ExposureMode::kAuto);
  const FrameCounts multi = ScanWith(rig_file, core::ExposureMode::kMulti);
  std::filesystem::remove(rig_file);
  std::printf("points (dark region): fixed %zu (%zu), auto %zu (%zu), multi 1x/4x/16x %zu (%zu)\n", fixed.points,
              fixed.dark_points, automatic.points, automatic.dark_points, multi.points, multi.dark_points);
  EXPECT_GT(automatic.dark_points, fixed.dark_points * 3 / 2);
  EXPECT_GT(automatic.points, fixed.points);
  EXPECT_GT(multi.dark_points, automatic.dark_points);
  EXPECT_GE(multi.points, automatic.points);
}

TEST(LaserExposureScan, AnInvalidPlanIsRefusedBeforeTheLaserIsOn) {
  hw::Rig rig = hw::OpenRig("sim:ideal");
  FrameScanOptions options;
  options.laser_exposure.mode = core::ExposureMode::kMulti;
  options.laser_exposure.multi_factors = {};
  core::SilentProgress progress;
  bool cancelled = false;
  EXPECT_THROW(ScanFrame(rig, rig.simulation->true_calibration(), options, progress, &cancelled), core::InputError);
  EXPECT_FALSE(rig.laser->IsOn());
}

// The project's record of a frame says what its pictures were taken at: the color picture at
// the rig's exposure, the laser pictures at the mean of their own, which auto exposure raised
// above the rig's for this weak laser (it was the camera's setting after the sweep before).
TEST(LaserExposureScan, TheFrameRecordHoldsTheLaserPicturesExposure) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("colorscan_exposure_record_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream((dir / "rig.json").string()) << R"({"format": "colorscan-rig", "version": 1, "laser": {"peak_dn": 42}})";
  hw::Rig rig = hw::OpenRig((dir / "rig.json").string());
  const double rig_exposure_us = rig.camera->ExposureUs();
  ScanOptions options;
  options.project_dir = (dir / "p").string();
  options.frame.step_stride = 12;
  options.frame.laser_exposure.mode = core::ExposureMode::kAuto;
  double sum_us = 0;
  int pictures = 0;
  options.frame.on_laser_picture = [&](int, const hw::Picture& p) {
    sum_us += p.exposure_us;
    ++pictures;
  };
  core::SilentProgress progress;
  const ScanResult result = ScanProject(rig, rig.simulation->true_calibration(), "rig.json", "simulator truth", options, progress);
  const ProjectManifest back = ReadManifest(options.project_dir);
  std::filesystem::remove_all(dir);
  ASSERT_EQ(back.frames.size(), 1u);
  ASSERT_GT(pictures, 0);  // the scan's own callback still saw every laser picture
  EXPECT_DOUBLE_EQ(back.frames[0].color_exposure_us, rig_exposure_us);
  EXPECT_NEAR(back.frames[0].laser_exposure_us, sum_us / pictures, 1e-6 * rig_exposure_us);
  EXPECT_GT(back.frames[0].laser_exposure_us, 1.5 * rig_exposure_us);
  EXPECT_EQ(result.manifest.frames[0].laser_exposure_us, back.frames[0].laser_exposure_us);
}

}  // namespace
}  // namespace colorscan::app
