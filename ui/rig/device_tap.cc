#include "ui/rig/device_tap.h"

namespace colorscan::ui {

TapCamera::TapCamera(std::unique_ptr<hw::Camera> inner, const hw::Laser& laser,
                     const hw::Filter& filter, const hw::Stepper& stepper)
    : inner_(std::move(inner)), laser_(laser), filter_(filter), stepper_(stepper) {}

void TapCamera::SetObserver(Observer observer) { observer_ = std::move(observer); }

hw::Picture TapCamera::Grab(std::chrono::milliseconds timeout) {
  hw::Picture picture = inner_->Grab(timeout);
  if (observer_) {
    observer_(picture, PictureContext{laser_.IsOn(),
                                      filter_.CurrentPosition() == hw::Filter::Position::kClosed,
                                      stepper_.CurrentStep()});
  }
  return picture;
}

void PausableLaser::SetPaused(bool paused) {
  {
    const std::lock_guard lock(mutex_);
    paused_ = paused;
  }
  resumed_.notify_all();
}

bool PausableLaser::paused() const {
  const std::lock_guard lock(mutex_);
  return paused_;
}

void PausableLaser::ReleaseWaiters() {
  {
    const std::lock_guard lock(mutex_);
    ++release_generation_;
  }
  resumed_.notify_all();
}

void PausableLaser::SetOn(bool on) {
  if (on) {
    std::unique_lock lock(mutex_);
    const unsigned generation = release_generation_;
    resumed_.wait(lock, [&] { return !paused_ || release_generation_ != generation; });
    // Released while paused: stay off. The caller grabs a dark picture, then stops on its
    // cancel flag; nothing is lit while the operator thinks the scan is halted.
    if (paused_) return;
  }
  inner_->SetOn(on);
}

}  // namespace colorscan::ui
