#include "app/capture/capture_session.h"

#include <cstdio>

#include <nlohmann/json.hpp>

#include "core/common/errors.h"
#include "core/image/bayer.h"
#include "core/image/image_file.h"
#include "core/io/atomic_file.h"
#include "hardware/laser_off_guard.h"
#include "hardware/safety/laser_watchdog.h"

namespace colorscan::app {
namespace {

const char* FormatName(core::PixelFormat format) {
  switch (format) {
    case core::PixelFormat::kMono8: return "Mono8";
    case core::PixelFormat::kBayerRG8: return "BayerRG8";
    case core::PixelFormat::kRgb8: return "RGB8";
  }
  return "unknown";
}

std::string Numbered(const std::string& dir, int index, const char* extension) {
  char name[64];
  std::snprintf(name, sizeof name, "/picture_%03d.%s", index, extension);
  return dir + name;
}

hw::Picture GrabOnce(hw::Rig& rig, const CaptureOptions& options) {
  const auto timeout = options.grab_timeout.count() > 0 ? options.grab_timeout : rig.grab_timeout;
  for (int attempt = 0;; ++attempt) {
    try {
      return rig.camera->Grab(timeout);
    } catch (const hw::CameraTimeoutError&) {
      if (attempt >= options.grab_retries) throw;
    }
  }
}

// Laser on for exactly one grab, off on every way out of it.
hw::Picture GrabLaserPicture(hw::Rig& rig, const CaptureOptions& options, hw::LaserWatchdog& watchdog) {
  watchdog.Kick();
  rig.laser->SetOn(true);
  hw::LaserOffGuard off(*rig.laser);
  hw::Picture picture = GrabOnce(rig, options);
  watchdog.ThrowIfTripped();
  return picture;
}

void WriteSidecar(const std::string& path, const hw::Rig& rig, const hw::Picture& picture, const CaptureOptions& o) {
  nlohmann::json j;
  j["format"] = "colorscan-capture";
  j["version"] = 1;
  j["rig"] = rig.name;
  j["camera"] = rig.camera->Id();
  j["width_px"] = picture.image.width;
  j["height_px"] = picture.image.height;
  j["pixel_format"] = FormatName(picture.format);  // as delivered, before demosaicing
  j["exposure_us"] = picture.exposure_us;
  j["frame_id"] = picture.frame_id;
  j["timestamp_ns"] = picture.timestamp_ns;
  j["laser"] = o.laser_on ? "on" : "off";
  j["filter"] = o.filter_closed ? "closed" : "open";
  core::WriteFileAtomically(path, j.dump(2) + "\n");
}

}  // namespace

CaptureResult CapturePictures(hw::Rig& rig, const CaptureOptions& options, core::Progress& progress) {
  if (options.count < 1 || options.count > 100000) throw core::InputError("--count: expected 1 to 100000");
  if (!rig.camera) throw core::InputError("rig " + rig.name + " has no camera");
  if (options.laser_on && !rig.laser) throw core::InputError("--laser on: rig " + rig.name + " has no laser");
  if (options.filter_closed && !rig.filter) throw core::InputError("--filter closed: rig " + rig.name + " has no filter");

  std::unique_ptr<hw::LaserWatchdog> watchdog;
  if (rig.laser) {
    rig.laser->SetOn(false);
    watchdog = std::make_unique<hw::LaserWatchdog>(*rig.laser,
                                                   hw::LaserWatchdogOptions{rig.watchdog_timeout, rig.interlock_closed});
  }
  if (rig.filter) rig.filter->MoveTo(options.filter_closed ? hw::Filter::Position::kClosed : hw::Filter::Position::kOpen);

  CaptureResult result;
  for (int i = 0; i < options.count; ++i) {
    if (progress.IsCancelRequested()) {
      result.cancelled = true;
      break;
    }
    const hw::Picture picture = options.laser_on ? GrabLaserPicture(rig, options, *watchdog) : GrabOnce(rig, options);
    // Mono pictures stay gray; mosaics are demosaiced (docs CLI.md).
    core::WritePng(Numbered(options.out_dir, i, "png"), picture.format == core::PixelFormat::kMono8
                                                            ? picture.image
                                                            : core::ToRgb(picture.image, picture.format));
    WriteSidecar(Numbered(options.out_dir, i, "json"), rig, picture, options);
    ++result.written;
    progress.Report("capture", std::size_t(i + 1), std::size_t(options.count));
  }
  return result;
}

}  // namespace colorscan::app
