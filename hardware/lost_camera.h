#pragma once
// What is left of a camera that was lost and could not be reopened: it remembers what the
// camera was (so a rig never holds a null camera and the GUI can still show its state), and
// every picture asked of it is a CameraLostError. Opening the rig again brings a real one.

#include <string>

#include "hardware/devices.h"

namespace colorscan::hw {

class LostCamera final : public Camera {
 public:
  explicit LostCamera(const Camera& was)
      : id_(was.Id()), width_px_(was.WidthPx()), height_px_(was.HeightPx()), exposure_us_(was.ExposureUs()) {}
  std::string Id() const override { return id_; }
  int WidthPx() const override { return width_px_; }
  int HeightPx() const override { return height_px_; }
  double ExposureUs() const override { return exposure_us_; }
  void SetExposureUs(double) override { throw Lost(); }
  Picture Grab(std::chrono::milliseconds) override { throw Lost(); }

 private:
  CameraLostError Lost() const {
    return CameraLostError("camera " + id_ + ": lost and not found again; open the rig again once it is back");
  }

  std::string id_;
  int width_px_, height_px_;
  double exposure_us_;
};

}  // namespace colorscan::hw
