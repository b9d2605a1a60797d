#include "hardware/aravis/aravis_camera.h"

#include <arv.h>

#include <cstring>
#include <set>

#include "core/common/errors.h"
#include "core/image/bayer_layout.h"

namespace colorscan::hw::aravis {
namespace {

// Aravis reports failures through GError; turn one into our exception, naming the step.
template <typename Error = core::RuntimeError>
void ThrowIf(GError* error, const std::string& what) {
  if (!error) return;
  const std::string message = what + ": " + error->message;
  g_error_free(error);
  throw Error(message);
}

struct FormatInfo {
  const char* name;
  int channels;
  bool bayer;
  core::BayerLayout layout;
};

const FormatInfo* FindFormat(const std::string& name) {
  using L = core::BayerLayout;
  static const FormatInfo kFormats[] = {{"BayerRG8", 1, true, L::kRG}, {"BayerGR8", 1, true, L::kGR},
                                        {"BayerBG8", 1, true, L::kBG}, {"BayerGB8", 1, true, L::kGB},
                                        {"RGB8", 3, false, L::kRG},    {"Mono8", 1, false, L::kRG}};
  for (const FormatInfo& f : kFormats)
    if (name == f.name) return &f;
  return nullptr;
}

extern "C" void OnControlLost(ArvDevice*, gpointer flag) {
  // Runs on Aravis's heartbeat thread: only raise the flag, the controlling thread acts on it.
  static_cast<std::atomic<bool>*>(flag)->store(true);
}

}  // namespace

void AravisCameraOptions::Validate(const std::string& prefix) const {
  auto fail = [&](const std::string& field, const std::string& expected) {
    throw core::InputError(prefix + "." + field + ": expected " + expected);
  };
  if (device.empty()) fail("address", "the camera's IP address or Aravis device id");
  if (!FindFormat(pixel_format)) fail("pixel_format", "BayerRG8, BayerGR8, BayerBG8, BayerGB8, RGB8 or Mono8");
  if (width_px < 0 || width_px > 16384) fail("width_px", "0 (keep) to 16384");
  if (height_px < 0 || height_px > 16384) fail("height_px", "0 (keep) to 16384");
  if (offset_x_px < 0 || offset_y_px < 0) fail("offset_x_px", "offsets of 0 or more");
  if (exposure_us < 0 || exposure_us > 1e7) fail("exposure_us", "0 (keep) to 10000000");
  if (trigger.empty()) fail("trigger", "\"software\", \"free-run\" or a line such as \"Line0\"");
  if (frame_rate_hz < 0 || frame_rate_hz > 10000) fail("frame_rate_hz", "0 (keep) to 10000");
  if (packet_size_bytes != 0 && (packet_size_bytes < 576 || packet_size_bytes > 65535))
    fail("packet_size_bytes", "0 (negotiate) or 576 to 65535");
  if (buffer_count < 2 || buffer_count > 256) fail("buffer_count", "2 to 256");
}

struct AravisCamera::Handles {
  ArvCamera* camera = nullptr;
  ArvStream* stream = nullptr;
  gulong lost_handler = 0;
};

AravisCamera::AravisCamera(const AravisCameraOptions& options)
    : options_(options), h_(std::make_unique<Handles>()), control_lost_(std::make_shared<std::atomic<bool>>(false)) {
  options_.Validate("camera");
  GError* error = nullptr;
  h_->camera = arv_camera_new(options_.device.c_str(), &error);
  ThrowIf(error, "camera " + options_.device + ": cannot open it (is it on, and on this network?)");
  if (!h_->camera) throw core::RuntimeError("camera " + options_.device + ": cannot open it");
  h_->lost_handler = g_signal_connect(arv_camera_get_device(h_->camera), "control-lost", G_CALLBACK(OnControlLost),
                                      control_lost_.get());
  try {
    Configure();
    StartStream();
  } catch (...) {
    g_signal_handler_disconnect(arv_camera_get_device(h_->camera), h_->lost_handler);
    if (h_->stream) g_object_unref(h_->stream);
    g_object_unref(h_->camera);
    throw;
  }
}

AravisCamera::~AravisCamera() {
  // After a lost control channel stop_acquisition only waits for a write that cannot succeed.
  if (acquiring_ && !control_lost_->load()) {
    GError* error = nullptr;
    arv_camera_stop_acquisition(h_->camera, &error);
    if (error) g_error_free(error);
  }
  g_signal_handler_disconnect(arv_camera_get_device(h_->camera), h_->lost_handler);
  if (h_->stream) g_object_unref(h_->stream);
  g_object_unref(h_->camera);
}

void AravisCamera::Configure() {
  ArvCamera* cam = h_->camera;
  const std::string name = "camera " + options_.device;
  GError* error = nullptr;
  // Without this Aravis writes out-of-range values and the camera silently clamps them.
  arv_camera_set_range_check_policy(cam, ARV_RANGE_CHECK_POLICY_ENABLE);
  const char* vendor = arv_camera_get_vendor_name(cam, nullptr);
  const char* serial = arv_camera_get_device_serial_number(cam, nullptr);
  id_ = std::string(vendor ? vendor : "camera") + "-" + (serial ? serial : options_.device);

  arv_camera_set_pixel_format_from_string(cam, options_.pixel_format.c_str(), &error);
  ThrowIf<core::InputError>(error, name + ": pixel_format " + options_.pixel_format + " refused");
  gint x = 0, y = 0, w = 0, hgt = 0;
  arv_camera_get_region(cam, &x, &y, &w, &hgt, &error);
  ThrowIf(error, name + ": reading Width/Height");
  if (options_.width_px) w = options_.width_px;
  if (options_.height_px) hgt = options_.height_px;
  arv_camera_set_region(cam, options_.offset_x_px, options_.offset_y_px, w, hgt, &error);
  ThrowIf<core::InputError>(error, name + ": region " + std::to_string(w) + "x" + std::to_string(hgt) + "+" +
                                       std::to_string(options_.offset_x_px) + "+" +
                                       std::to_string(options_.offset_y_px) + " refused");
  arv_camera_get_region(cam, &x, &y, &w, &hgt, &error);
  ThrowIf(error, name + ": reading Width/Height");
  width_px_ = w;
  height_px_ = hgt;

  if (arv_camera_is_exposure_auto_available(cam, nullptr)) arv_camera_set_exposure_time_auto(cam, ARV_AUTO_OFF, nullptr);
  if (options_.exposure_us > 0) SetExposureUs(options_.exposure_us);
  exposure_us_ = arv_camera_get_exposure_time(cam, &error);
  ThrowIf(error, name + ": reading ExposureTime");
  if (options_.gain >= 0) {
    if (arv_camera_is_gain_auto_available(cam, nullptr)) arv_camera_set_gain_auto(cam, ARV_AUTO_OFF, nullptr);
    arv_camera_set_gain(cam, options_.gain, &error);
    ThrowIf<core::InputError>(error, name + ": gain " + std::to_string(options_.gain) + " refused");
  }

  arv_camera_set_acquisition_mode(cam, ARV_ACQUISITION_MODE_CONTINUOUS, &error);
  ThrowIf(error, name + ": AcquisitionMode Continuous");
  if (options_.trigger == "free-run") {
    arv_camera_clear_triggers(cam, &error);
    ThrowIf(error, name + ": TriggerMode Off");
    if (options_.frame_rate_hz > 0 && arv_camera_is_frame_rate_available(cam, nullptr)) {
      arv_camera_set_frame_rate(cam, options_.frame_rate_hz, &error);
      ThrowIf<core::InputError>(error, name + ": frame_rate_hz " + std::to_string(options_.frame_rate_hz) + " refused");
    }
  } else {
    const std::string source = options_.trigger == "software" ? "Software" : options_.trigger;
    arv_camera_set_trigger(cam, source.c_str(), &error);
    ThrowIf<core::InputError>(error, name + ": trigger " + options_.trigger + " refused");
  }

  if (arv_camera_is_gv_device(cam)) {
    if (options_.packet_size_bytes > 0) {
      arv_camera_gv_set_packet_size(cam, options_.packet_size_bytes, &error);
      ThrowIf<core::InputError>(error, name + ": packet_size_bytes refused");
      packet_size_bytes_ = options_.packet_size_bytes;
    } else {
      // Finds the largest packet that reaches us (jumbo frames where the network allows).
      packet_size_bytes_ = int(arv_camera_gv_auto_packet_size(cam, &error));
      ThrowIf(error, name + ": packet size negotiation");
    }
  }
}

void AravisCamera::StartStream() {
  GError* error = nullptr;
  const std::string name = "camera " + options_.device;
  h_->stream = arv_camera_create_stream(h_->camera, nullptr, nullptr, &error);
  ThrowIf(error, name + ": cannot open its stream channel");
  // Without root the default socket buffer is too small for a whole picture and most frames
  // arrive incomplete (HARDWARE-NOTES.md).
  if (ARV_IS_GV_STREAM(h_->stream)) g_object_set(h_->stream, "socket-buffer", ARV_GV_STREAM_SOCKET_BUFFER_AUTO, nullptr);
  const guint payload = arv_camera_get_payload(h_->camera, &error);
  ThrowIf(error, name + ": reading PayloadSize");
  for (int i = 0; i < options_.buffer_count; ++i) arv_stream_push_buffer(h_->stream, arv_buffer_new_allocate(payload));
  arv_camera_start_acquisition(h_->camera, &error);
  ThrowIf(error, name + ": cannot start acquisition");
  acquiring_ = true;
}

void AravisCamera::SetExposureUs(double exposure_us) {
  if (!(exposure_us >= 1 && exposure_us <= 1e7))
    throw core::InputError("camera exposure must be from 1 to 10000000 us (got " + std::to_string(exposure_us) + ")");
  GError* error = nullptr;
  arv_camera_set_exposure_time(h_->camera, exposure_us, &error);
  ThrowIf<core::InputError>(error, "camera " + options_.device + ": exposure " + std::to_string(exposure_us) +
                                       " us refused");
  exposure_us_ = arv_camera_get_exposure_time(h_->camera, nullptr);
}

double AravisCamera::Gain() const { return arv_camera_get_gain(h_->camera, nullptr); }

Picture AravisCamera::Grab(std::chrono::milliseconds timeout) {
  const std::string name = "camera " + id_;
  if (control_lost_->load()) throw CameraLostError(name + ": control of the camera was lost");
  const bool software = options_.trigger == "software";
  if (software || fire_trigger_) {
    // Pictures still queued were taken before this trigger (the scene may have changed since).
    while (ArvBuffer* stale = arv_stream_try_pop_buffer(h_->stream)) arv_stream_push_buffer(h_->stream, stale);
  }
  if (fire_trigger_ && !software) fire_trigger_();
  if (software) {
    GError* error = nullptr;
    arv_camera_software_trigger(h_->camera, &error);
    if (control_lost_->load()) {
      if (error) g_error_free(error);
      throw CameraLostError(name + ": control of the camera was lost");
    }
    ThrowIf<CameraTimeoutError>(error, name + ": TriggerSoftware was not acknowledged");
  }
  ArvBuffer* buffer = arv_stream_timeout_pop_buffer(h_->stream, guint64(timeout.count()) * 1000);
  if (!buffer) {
    ++stats_.timeouts;
    if (control_lost_->load()) throw CameraLostError(name + ": control of the camera was lost");
    throw CameraTimeoutError(name + ": no picture within " + std::to_string(timeout.count()) + " ms");
  }
  const ArvBufferStatus status = arv_buffer_get_status(buffer);
  if (status != ARV_BUFFER_STATUS_SUCCESS) {
    arv_stream_push_buffer(h_->stream, buffer);
    ++stats_.incomplete;
    throw CameraTimeoutError(name + ": the picture arrived incomplete (buffer status " + std::to_string(int(status)) +
                             ", e.g. missing packets)");
  }
  size_t size = 0;
  const void* data = arv_buffer_get_data(buffer, &size);
  Picture picture;
  try {
    picture = Convert(data, size, arv_buffer_get_frame_id(buffer), arv_buffer_get_timestamp(buffer));
  } catch (...) {
    arv_stream_push_buffer(h_->stream, buffer);
    throw;
  }
  arv_stream_push_buffer(h_->stream, buffer);
  return picture;
}

Picture AravisCamera::Convert(const void* data, std::size_t size, std::uint64_t camera_frame_id,
                              std::uint64_t timestamp_ns) {
  const FormatInfo& format = *FindFormat(options_.pixel_format);
  const std::size_t expected = std::size_t(width_px_) * height_px_ * format.channels;
  if (size < expected) {
    ++stats_.incomplete;
    throw CameraTimeoutError("camera " + id_ + ": picture of " + std::to_string(size) + " bytes, expected " +
                             std::to_string(expected));
  }
  // GigE Vision 1.x block ids are 16 bits and skip 0 when they wrap; count what was skipped.
  std::uint64_t step = 1;
  if (have_last_id_) {
    if (camera_frame_id > last_camera_id_) step = camera_frame_id - last_camera_id_;
    else if (last_camera_id_ <= 0xFFFF) step = camera_frame_id + 0xFFFF - last_camera_id_;
    stats_.frame_id_gaps += step > 1 ? step - 1 : 0;
  }
  have_last_id_ = true;
  last_camera_id_ = camera_frame_id;
  unwrapped_id_ += step;

  core::Image8 raw(width_px_, height_px_, format.channels);
  std::memcpy(raw.pixels.data(), data, expected);
  Picture picture;
  picture.exposure_us = exposure_us_;
  picture.frame_id = unwrapped_id_;
  picture.timestamp_ns = timestamp_ns;
  const bool keep_mosaic = options_.pixel_format == "BayerRG8" && !options_.demosaic_all;
  if (format.bayer && !keep_mosaic) {
    picture.image = core::DemosaicToRgb(raw, format.layout);
    picture.format = core::PixelFormat::kRgb8;
  } else {
    picture.image = std::move(raw);
    picture.format = keep_mosaic ? core::PixelFormat::kBayerRG8
                     : format.channels == 3 ? core::PixelFormat::kRgb8
                                            : core::PixelFormat::kMono8;
  }
  ++stats_.pictures;
  return picture;
}

}  // namespace colorscan::hw::aravis
