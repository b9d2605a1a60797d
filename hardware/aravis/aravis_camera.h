#pragma once
// A GigE Vision or USB3 Vision camera through Aravis 0.8 (docs/hardware.md). GenICam features
// are set by their standard names; Aravis's camera helpers fall back to the older names
// (ExposureTimeAbs, GainRaw) where a camera lacks them. Pictures stream on Aravis's own stream
// thread into a pool of buffers; Grab() pops one with a timeout and never blocks without one.
// Failures: CameraTimeoutError (no or an incomplete picture: retry the step), CameraLostError
// (the control channel is gone: stop or reconnect), core::InputError (a setting the camera
// refuses), core::RuntimeError (the camera cannot be opened).

#include <atomic>
#include <functional>
#include <memory>
#include <string>

#include "hardware/devices.h"

namespace colorscan::hw::aravis {

struct AravisCameraOptions {
  std::string device;                  // an Aravis device id or an IP address (required)
  std::string pixel_format = "BayerRG8";  // BayerRG8, BayerGR8, BayerBG8, BayerGB8, RGB8 or Mono8
  int width_px = 0, height_px = 0;     // 0: keep the camera's size
  int offset_x_px = 0, offset_y_px = 0;
  double exposure_us = 0;              // 0: keep the camera's exposure
  double gain = -1;                    // < 0: keep the camera's gain (dB, or raw units on older cameras)
  // "software" (TriggerSoftware per picture), "free-run" (no trigger: the newest picture
  // streamed), or a hardware trigger source such as "Line0".
  std::string trigger = "software";
  double frame_rate_hz = 0;            // free-run only, where AcquisitionFrameRate exists; 0: keep
  int packet_size_bytes = 0;           // GigE Vision: 0 negotiates the largest that passes
  int buffer_count = 8;                // the stream's buffer pool
  // Convert every Bayer picture to RGB here (for capture). The scan keeps BayerRG8 as it is,
  // so the pipeline reads the raw red sites of laser pictures.
  bool demosaic_all = false;

  // Names the bad field; `prefix` is the config path ("camera").
  void Validate(const std::string& prefix) const;
};

struct CameraStats {
  std::uint64_t pictures = 0;
  std::uint64_t timeouts = 0;
  std::uint64_t incomplete = 0;   // buffers that arrived with missing packets or another error
  std::uint64_t frame_id_gaps = 0;  // pictures the camera sent that never reached us
};

class AravisCamera final : public Camera {
 public:
  // Opens the camera, applies the options and starts streaming.
  explicit AravisCamera(const AravisCameraOptions& options);
  ~AravisCamera() override;
  AravisCamera(const AravisCamera&) = delete;
  AravisCamera& operator=(const AravisCamera&) = delete;

  std::string Id() const override { return id_; }
  int WidthPx() const override { return width_px_; }
  int HeightPx() const override { return height_px_; }
  double ExposureUs() const override { return exposure_us_; }
  void SetExposureUs(double exposure_us) override;
  // Software trigger: triggers and waits for that picture. Free-run or hardware trigger: the
  // next picture that arrives. Color formats are demosaiced to RGB (BayerRG8 only with
  // demosaic_all). Frame ids count every picture the camera sent (16-bit GigE block ids
  // unwrapped), so a gap shows a picture that was lost.
  Picture Grab(std::chrono::milliseconds timeout) override;

  // Hardware trigger: called in Grab() after stale pictures are dropped and before waiting, to
  // fire the trigger line (a GPIO output wired to the camera's Line0, say).
  void SetTriggerPulse(std::function<void()> fire) { fire_trigger_ = std::move(fire); }

  bool ControlLost() const { return control_lost_->load(); }
  const CameraStats& stats() const { return stats_; }
  std::string PixelFormatName() const { return options_.pixel_format; }
  double Gain() const;
  int PacketSizeBytes() const { return packet_size_bytes_; }

 private:
  struct Handles;
  void Configure();
  void StartStream();
  Picture Convert(const void* data, std::size_t size, std::uint64_t camera_frame_id, std::uint64_t timestamp_ns);

  AravisCameraOptions options_;
  std::unique_ptr<Handles> h_;
  std::shared_ptr<std::atomic<bool>> control_lost_;
  std::string id_;
  int width_px_ = 0, height_px_ = 0;
  double exposure_us_ = 0;
  int packet_size_bytes_ = 0;
  bool acquiring_ = false;
  bool have_last_id_ = false;
  std::uint64_t last_camera_id_ = 0;
  std::uint64_t unwrapped_id_ = 0;
  CameraStats stats_;
  std::function<void()> fire_trigger_;
};

}  // namespace colorscan::hw::aravis
