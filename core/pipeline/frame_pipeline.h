#pragma once
// One frame's processing, picture by picture (docs ARCHITECTURE.md, "The data flow of one
// frame"): the color picture first, then each laser picture is turned into points on the
// organized grid as it arrives, so the cloud can grow live.

#include <memory>

#include "core/calibration/calibration.h"
#include "core/frame/organized_frame.h"
#include "core/image/image.h"
#include "core/laserline/laser_line.h"
#include "core/texture/color_mapping.h"

namespace colorscan::core {

struct FramePipelineOptions {
  LaserLineOptions line;
};

class FramePipeline {
 public:
  FramePipeline(const Calibration& calibration, int first_step, int step_count, FramePipelineOptions options = {});

  // The color picture (laser off, filter open) of this frame.
  void SetColorPicture(const Image8& picture, PixelFormat format);
  // One laser picture of `step`: extract, triangulate (Eq. (3)), color (Table 1). Returns the
  // number of points it added.
  std::size_t AddLaserPicture(int step, const Image8& picture, PixelFormat format);

  const OrganizedFrame& frame() const { return frame_; }

 private:
  const Calibration& calibration_;
  FramePipelineOptions options_;
  OrganizedFrame frame_;
  std::unique_ptr<ColorPicture> color_;
};

}  // namespace colorscan::core
