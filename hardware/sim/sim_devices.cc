#include "hardware/sim/sim_devices.h"

#include "core/common/errors.h"

namespace colorscan::hw::sim {

SimCamera::SimCamera(std::shared_ptr<SimWorld> world)
    : world_(std::move(world)), exposure_us_(world_->rig().camera.exposure_us) {}

void SimCamera::SetExposureUs(double exposure_us) {
  if (!(exposure_us >= 1 && exposure_us <= 1e7))
    throw core::InputError("camera exposure must be from 1 to 10000000 us (got " + std::to_string(exposure_us) + ")");
  exposure_us_ = exposure_us;
}

Picture SimCamera::Grab(std::chrono::milliseconds) {
  Picture picture;
  picture.image = world_->TakePicture(exposure_us_);
  picture.format = world_->pixel_format();
  picture.exposure_us = exposure_us_;
  picture.frame_id = next_frame_id_++;
  picture.timestamp_ns = picture.frame_id * 40'000'000ull;  // a 25 fps camera clock
  return picture;
}

}  // namespace colorscan::hw::sim
