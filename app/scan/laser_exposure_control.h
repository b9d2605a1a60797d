#pragma once
// Laser exposure control in a scan (core/laserline/laser_exposure.h has the rules): the
// exposure each step's laser pictures are taken at, set from the pictures themselves, and the
// merge of several exposures per step. The camera's own exposure (the color picture's) is put
// back when the frame's control ends, whichever way it ends.

#include <functional>
#include <vector>

#include "core/laserline/laser_exposure.h"
#include "core/pipeline/frame_pipeline.h"
#include "hardware/rig.h"

namespace colorscan::app {

class LaserExposureControl {
 public:
  // Starts from the camera's exposure now. Throws core::InputError for an invalid plan.
  LaserExposureControl(hw::Rig& rig, const core::LaserExposurePlan& plan);
  ~LaserExposureControl();
  LaserExposureControl(const LaserExposureControl&) = delete;
  LaserExposureControl& operator=(const LaserExposureControl&) = delete;

  // One step's laser pictures: `grab` takes one at the camera's current exposure (laser on only
  // around it). The pictures are added to `pipeline`; returns the one at the base exposure
  // (for the raw-picture record).
  hw::Picture TakeStep(int step, const std::function<hw::Picture()>& grab, core::FramePipeline& pipeline);

  double base_exposure_us() const { return base_us_; }

 private:
  void SetExposure(double exposure_us);
  // The next base exposure from a picture at the base one; nothing when it shows no line.
  std::optional<double> NextBase(const hw::Picture& picture) const;
  hw::Picture TakeAuto(const std::function<hw::Picture()>& grab);

  hw::Rig& rig_;
  core::LaserExposurePlan plan_;
  double start_us_, base_us_;
};

}  // namespace colorscan::app
