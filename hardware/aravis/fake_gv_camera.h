#pragma once
// A GigE Vision camera served on loopback by libaravis's fake-camera API: Aravis's own
// diagonal-ramp test pattern, or pictures of our choosing (the simulated rig's), so that the
// real Aravis backend can be tested over a real GigE Vision link (docs/hardware.md).
// Only 127.0.0.1 works, and one fake per port 3956 (HARDWARE-NOTES.md).

#include <functional>
#include <memory>
#include <string>

#include "core/image/image.h"

namespace colorscan::hw::aravis {

// Renders the picture for a trigger: `width` x `height` pixels of `pixel_format` (a GenICam
// name, e.g. "BayerRG8"), for an exposure of `exposure_us`. Runs on the fake camera's thread.
using PictureSource =
    std::function<core::Image8(int width, int height, const std::string& pixel_format, double exposure_us)>;

struct FakeGvCameraOptions {
  std::string address = "127.0.0.1";
  std::string serial = "COLORSCAN01";
  double trigger_poll_hz = 1000;  // how often the fake looks for a software trigger (Aravis: 25)
  PictureSource source;           // empty: Aravis's diagonal ramp
  double lost_packet_ratio = 0;   // 0 to 1: stream packets the fake drops (it never resends)
};

class FakeGvCamera {
 public:
  // Throws core::RuntimeError when the camera cannot start (port 3956 taken, bad address).
  explicit FakeGvCamera(FakeGvCameraOptions options);
  ~FakeGvCamera();
  FakeGvCamera(const FakeGvCamera&) = delete;
  FakeGvCamera& operator=(const FakeGvCamera&) = delete;

  const FakeGvCameraOptions& options() const { return options_; }

 private:
  struct Handles;
  FakeGvCameraOptions options_;
  std::unique_ptr<Handles> h_;
};

}  // namespace colorscan::hw::aravis
