// Rule 10 of the line extractor (core/laserline/laser_albedo.h) on a known case: a flat plate
// on sim:ideal whose paint changes from the pebble's grey stone to its blue spot along the line
// of one laser step, so the neighbouring steps' lines run parallel to the border, a few tenths
// of a millimetre from it. The truth is the plate's plane, z = 0.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/pipeline/frame_pipeline.h"
#include "hardware/sim/builtin_objects.h"
#include "hardware/sim/sim_world.h"

namespace colorscan::hw::sim {
namespace {

constexpr int kBorderStep = 195;  // the middle of the sweep

SimRigConfig PlateRig() {
  SimRigConfig rig = SimRigByName("sim:ideal");
  rig.support = false;  // the plate alone, lying at z = 0
  // A laser bright enough that the green side's line (a quarter of the grey's) is found in
  // every row and the steps' means are not ruled by its noise; the grey stays below saturation.
  rig.laser.peak_dn = 480;
  return rig;
}

// A 60 x 60 mm plate at z = 0 whose paint turns from grey to blue across the line where the
// true plane of kBorderStep meets it, over 0.6 mm (a printed edge, like the pebble's spots).
// The paint follows the plate's place in frame 0 (the world moves it off the centre a little;
// the same geometry and seed place the painted plate alike).
core::TriangleMesh PaintedPlate(const SimRigConfig& rig) {
  core::TriangleMesh plate = MakeRectangle({-30, -30, 0}, {60, 0, 0}, {0, 60, 0}, 240, 240, {172, 160, 146});
  const Eigen::Isometry3d world_from_plate = SimWorld(rig, plate, 1).WorldFromObject(0);
  const Eigen::Vector4d plane = *rig.TrueCalibration().laser.PlaneAtStep(kBorderStep);
  const double scale = plane.head<2>().norm();  // the border's distance in the plate, z = 0
  for (std::size_t i = 0; i < plate.vertices_mm.size(); ++i) {
    const Eigen::Vector3d p = world_from_plate * plate.vertices_mm[i].cast<double>();
    const double across_mm = (plane.x() * p.x() + plane.y() * p.y() + plane[3]) / scale;
    const double t = std::clamp(across_mm / 0.6 + 0.5, 0.0, 1.0);
    const double blend = t * t * (3 - 2 * t);
    plate.colors[i] = {std::uint8_t(std::lround(172 + (90 - 172) * blend)),
                       std::uint8_t(std::lround(160 + (160 - 160) * blend)),
                       std::uint8_t(std::lround(146 + (90 - 146) * blend))};
  }
  return plate;
}

// The worst step's mean height above the true plane (um) over steps kBorderStep +- 3 (their
// lines lie within about 1.3 mm of the border), with the color picture given to the pipeline
// or not.
double WorstStepOffsetUm(bool with_color_picture, std::size_t* points) {
  const SimRigConfig rig = PlateRig();
  SimWorld world(rig, PaintedPlate(rig), 1);
  world.PlaceObjectForFrame(0);
  EXPECT_NEAR(world.WorldFromObject(0).translation().z(), 0.0, 1e-9);  // the plate lies at z = 0
  core::FramePipelineOptions options;
  options.paint_correction = true;  // the color picture is then what decides (rule 10)
  core::FramePipeline pipeline(world.true_calibration(), rig.stepper.first_step, rig.stepper.step_count, options);
  world.SetLaserOn(false);
  world.SetFilterClosed(false);
  if (with_color_picture) pipeline.SetColorPicture(world.TakePicture(rig.camera.exposure_us), world.pixel_format());
  world.SetFilterClosed(true);
  double worst = 0;
  *points = 0;
  for (int step = kBorderStep - 3; step <= kBorderStep + 3; ++step) {
    world.SetLaserStep(step);
    world.SetLaserOn(true);
    pipeline.AddLaserPicture(step, world.TakePicture(rig.camera.exposure_us), world.pixel_format());
    world.SetLaserOn(false);
    double sum = 0;
    int count = 0;
    for (int row = 0; row < pipeline.frame().rows(); ++row) {
      const core::FramePoint& p = pipeline.frame().at(step, row);
      if (p.valid) sum += p.x_in_world_mm.z(), ++count;
    }
    EXPECT_GT(count, 200) << "step " << step;
    *points += std::size_t(count);
    if (count) worst = std::max(worst, std::abs(1000 * sum / count));
  }
  return worst;
}

// Without the color picture the line on the border lies off the plate by tens of micrometres
// as a whole (the profile's peak pulled toward the grey side; measured 75 um), its neighbours
// by several; with it every step's mean is within 1.5 um of the plane on both sides of the
// border (measured 0.94 um: the steps away from the paint keep +-0.5 um, and the line beside
// the border about 1 um even without pixel noise; docs/merging.md, "Line-wise offsets").
TEST(LineAlbedo, LinesAlongAPaintBorderLieOnTheTruePlane) {
  std::size_t raw_points = 0, divided_points = 0;
  const double raw_um = WorstStepOffsetUm(false, &raw_points);
  const double divided_um = WorstStepOffsetUm(true, &divided_points);
  std::printf("worst step's mean off the plate over steps %d +- 3: %.2f um without the color picture (%zu points), "
              "%.2f um with it (%zu points)\n",
              kBorderStep, raw_um, raw_points, divided_um, divided_points);
  EXPECT_GT(raw_um, 20.0);  // the case is a hard one: the paint does move the lines
  EXPECT_LT(divided_um, 1.5);
  EXPECT_GT(divided_points, raw_points * 9 / 10);  // dividing did not cost the rows beside the border
}

}  // namespace
}  // namespace colorscan::hw::sim
