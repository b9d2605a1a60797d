#pragma once
// The device interfaces of a scanning rig. Backends: sim/ (the simulated rig, the default),
// and, later, aravis/ (GigE Vision / USB3 Vision camera) and gpio/ (libgpiod lines).
// Every call either does what it says or throws core::RuntimeError with a message naming the
// device and what failed; none of them blocks without a timeout.

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "core/common/errors.h"
#include "core/image/image.h"

namespace colorscan::hw {

// A camera fault the scan can act on: no picture within the timeout, or a picture that arrived
// incomplete (dropped packets). Retrying the step may fix it.
class CameraTimeoutError : public core::RuntimeError {
 public:
  using core::RuntimeError::RuntimeError;
};

// The camera stopped answering its control channel (cable pulled, camera power lost). The scan
// must stop or reconnect; retrying the step does not help.
class CameraLostError : public core::RuntimeError {
 public:
  using core::RuntimeError::RuntimeError;
};

struct Picture {
  core::Image8 image;
  core::PixelFormat format = core::PixelFormat::kMono8;
  double exposure_us = 0;
  std::uint64_t frame_id = 0;       // increases by one per picture of this camera
  std::uint64_t timestamp_ns = 0;   // camera clock
};

class Camera {
 public:
  virtual ~Camera() = default;
  virtual std::string Id() const = 0;
  virtual int WidthPx() const = 0;
  virtual int HeightPx() const = 0;
  virtual double ExposureUs() const = 0;
  virtual void SetExposureUs(double exposure_us) = 0;
  // Takes one picture (software trigger). Throws core::RuntimeError on timeout or fault.
  virtual Picture Grab(std::chrono::milliseconds timeout) = 0;
};

class Laser {
 public:
  virtual ~Laser() = default;
  virtual void SetOn(bool on) = 0;
  virtual bool IsOn() const = 0;
};

// The motor-driven filter in front of the lens: open for color pictures, closed (passing only
// the laser's wavelength) for laser pictures.
class Filter {
 public:
  enum class Position { kOpen, kClosed };
  virtual ~Filter() = default;
  virtual void MoveTo(Position position) = 0;  // returns once the filter has settled
  virtual Position CurrentPosition() const = 0;
};

// The stepper that turns the laser plane; positions in (micro)steps from home.
class Stepper {
 public:
  virtual ~Stepper() = default;
  virtual void MoveTo(int step) = 0;  // returns once the motor has settled
  virtual int CurrentStep() const = 0;
};

// Whoever turns the object between frames: the operator on a manual rig, a turntable, or the
// simulator (which turns and sometimes flips the object by amounts nobody else is told).
class ObjectPositioner {
 public:
  virtual ~ObjectPositioner() = default;
  virtual void PlaceForFrame(int frame_index) = 0;
  // A turntable: the step it was last sent to (each frame's manifest records it, so the merge
  // can seed the frames' poses from the calibrated axis); none when the operator turns the object.
  virtual std::optional<int> TurntableStep() const { return std::nullopt; }
  virtual int TurntableStepsPerFrame() const { return 0; }
  // A turntable: turns to `step` and returns true (`calibrate turntable`); false without one.
  virtual bool TurnTo(int /*step*/) { return false; }
};

}  // namespace colorscan::hw
