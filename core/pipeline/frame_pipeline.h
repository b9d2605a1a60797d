#pragma once
// One frame's processing, picture by picture (docs ARCHITECTURE.md, "The data flow of one
// frame"): the color picture first, then each laser picture is turned into points on the
// organized grid as it arrives, so the cloud can grow live. The frame's geometry (outliers,
// normals, curvature, mesh) is made when the frame is turned into a cloud
// (OrganizedFrame::ToPointCloud, with the options and the camera centre set here).

#include <memory>

#include "core/calibration/calibration.h"
#include "core/frame/frame_geometry.h"
#include "core/frame/organized_frame.h"
#include "core/image/image.h"
#include "core/laserline/laser_exposure.h"
#include "core/laserline/laser_line.h"
#include "core/texture/color_mapping.h"
#include "core/triangulation/line_triangulator.h"

namespace colorscan::core {

struct FramePipelineOptions {
  LaserLineOptions line;
  FrameGeometryOptions geometry;
  // Rule 10 of laser_line.h: the laser lines divided by the color picture's paint
  // (laser_albedo.h; `scan --paint-correction`). Off by default: on `sim` (speckle on) the
  // 4-frame merge's model came out worse with it (0.0509 against 0.0457 mm, test_merge_speckle,
  // not explained), although each frame alone and every noise-free figure improved
  // (docs/merging.md, "Line-wise offsets").
  bool paint_correction = false;
};

class FramePipeline {
 public:
  FramePipeline(const Calibration& calibration, int first_step, int step_count, FramePipelineOptions options = {});

  // The color picture (laser off, filter open) of this frame: it colors the points, and with
  // paint_correction its red sites take the paint out of the laser lines (laser_albedo.h), so
  // set it first.
  void SetColorPicture(const Image8& picture, PixelFormat format);
  // One laser picture of `step`: extract, triangulate (Eq. (3)), color (Table 1). Returns the
  // number of points it added.
  std::size_t AddLaserPicture(int step, const Image8& picture, PixelFormat format);
  // The same with ambient subtraction: `laser_off` is the same view with the laser off.
  std::size_t AddLaserPicture(int step, const Image8& picture, const Image8& laser_off, PixelFormat format);

  // Several exposures of one step (dark and shiny surfaces), merged row by row
  // (core/laserline/laser_exposure.h). Throws InputError when the counts differ.
  std::size_t AddLaserPictures(int step, const std::vector<Image8>& pictures, const std::vector<double>& exposures_us,
                               PixelFormat format);

  const OrganizedFrame& frame() const { return frame_; }

 private:
  void CheckPicture(const Image8& picture) const;
  std::size_t AddSamples(int step, const std::vector<LineSample>& samples);

  const Calibration& calibration_;
  FramePipelineOptions options_;
  OrganizedFrame frame_;
  LineTriangulator triangulator_;
  std::unique_ptr<ColorPicture> color_;
  LaserAlbedo albedo_;  // from the color picture; empty until it is set
};

}  // namespace colorscan::core
