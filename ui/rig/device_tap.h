#pragma once
// Device decorators the workstation puts between the scan (app/scan) and the rig's devices,
// so that it sees what the scan does without app/ knowing about it:
//  - TapCamera hands every picture, with the laser's state and the stepper's step at the
//    moment it was taken, to an observer (the live camera view and the live cloud);
//  - PausableLaser holds a request to turn the laser on while the scan is paused, so a pause
//    always waits with the laser off (ARCHITECTURE.md, laser safety).
// Plain C++ (no Qt): the observer is called on the thread that grabbed.

#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>

#include "hardware/devices.h"

namespace colorscan::ui {

// The devices' state when a picture was taken: a laser picture is taken through the closed
// filter, a color picture through the open one.
struct PictureContext {
  bool laser_on = false;
  bool filter_closed = false;
  int step = 0;
};

class TapCamera final : public hw::Camera {
 public:
  using Observer = std::function<void(const hw::Picture& picture, const PictureContext& context)>;

  // `laser`, `filter` and `stepper` are read (never driven) and must outlive the camera.
  TapCamera(std::unique_ptr<hw::Camera> inner, const hw::Laser& laser, const hw::Filter& filter,
            const hw::Stepper& stepper);

  // Called after each successful grab, on the grabbing thread; empty for none.
  void SetObserver(Observer observer);

  std::string Id() const override { return inner_->Id(); }
  int WidthPx() const override { return inner_->WidthPx(); }
  int HeightPx() const override { return inner_->HeightPx(); }
  double ExposureUs() const override { return inner_->ExposureUs(); }
  void SetExposureUs(double exposure_us) override { inner_->SetExposureUs(exposure_us); }
  hw::Picture Grab(std::chrono::milliseconds timeout) override;

 private:
  std::unique_ptr<hw::Camera> inner_;
  const hw::Laser& laser_;
  const hw::Filter& filter_;
  const hw::Stepper& stepper_;
  Observer observer_;
};

class PausableLaser final : public hw::Laser {
 public:
  explicit PausableLaser(std::unique_ptr<hw::Laser> inner) : inner_(std::move(inner)) {}

  // While paused, SetOn(true) waits (laser off) until resumed or released. Thread-safe.
  void SetPaused(bool paused);
  bool paused() const;
  // Lets a waiting SetOn(true) return without turning the laser on (cancel, shutdown): the
  // scan then sees its cancel flag before the next picture.
  void ReleaseWaiters();

  void SetOn(bool on) override;
  bool IsOn() const override { return inner_->IsOn(); }

 private:
  std::unique_ptr<hw::Laser> inner_;
  mutable std::mutex mutex_;
  std::condition_variable resumed_;
  bool paused_ = false;
  unsigned release_generation_ = 0;
};

}  // namespace colorscan::ui
