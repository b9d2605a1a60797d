#include "hardware/sim/sim_devices.h"

#include <fstream>

#include "core/common/errors.h"

namespace colorscan::hw::sim {

SimCamera::SimCamera(std::shared_ptr<SimWorld> world, std::shared_ptr<FaultInjector> faults)
    : world_(std::move(world)), faults_(std::move(faults)), exposure_us_(world_->rig().camera.exposure_us) {}

void SimCamera::SetExposureUs(double exposure_us) {
  if (!(exposure_us >= 1 && exposure_us <= 1e7))
    throw core::InputError("camera exposure must be from 1 to 10000000 us (got " + std::to_string(exposure_us) + ")");
  exposure_us_ = exposure_us;
}

namespace {

// Half the size in each direction, as from a camera whose ROI was changed behind our back.
core::Image8 Shrunk(const core::Image8& image) {
  core::Image8 half(image.width / 2, image.height / 2, image.channels);
  for (int y = 0; y < half.height; ++y)
    for (int x = 0; x < half.width; ++x)
      for (int c = 0; c < image.channels; ++c) half.row(y)[x * image.channels + c] = image.at(2 * x, 2 * y, c);
  return half;
}

}  // namespace

Picture SimCamera::Grab(std::chrono::milliseconds) {
  faults_->BeforeGrab(Id());
  Picture picture;
  picture.image = world_->TakePicture(exposure_us_);
  if (faults_->WrongSizePicture()) picture.image = Shrunk(picture.image);
  picture.format = world_->pixel_format();
  picture.exposure_us = exposure_us_;
  picture.frame_id = next_frame_id_++;
  picture.timestamp_ns = picture.frame_id * 40'000'000ull;  // a 25 fps camera clock
  return picture;
}

SimLaser::SimLaser(std::shared_ptr<SimWorld> world, std::shared_ptr<FaultInjector> faults, std::string log_path)
    : world_(std::move(world)), faults_(std::move(faults)), log_path_(std::move(log_path)) {}

void SimLaser::SetOn(bool on) {
  faults_->BeforeLaserSwitch(on);
  world_->SetLaserOn(on);
  if (log_path_.empty()) return;
  // Opened per switch and flushed at once: the record survives the process being killed.
  std::ofstream log(log_path_, std::ios::app);
  log << (on ? "on\n" : "off\n") << std::flush;
}

}  // namespace colorscan::hw::sim
