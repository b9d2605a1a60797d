#include "app/scan/scan_session.h"

#include <chrono>
#include <filesystem>
#include <optional>
#include <thread>

#include "app/project/raw_frame_file.h"
#include "app/scan/laser_exposure_control.h"
#include "core/calibration/calibration_file.h"
#include "core/common/errors.h"
#include "core/io/ply.h"
#include "core/log/session_log.h"
#include "hardware/laser_off_guard.h"
#include "hardware/lost_camera.h"
#include "hardware/safety/laser_watchdog.h"
#include "hardware/sim/sim_world.h"

namespace colorscan::app {
namespace {

using hw::LostCamera;

// Reopens a lost camera with the laser off (it is turned back on for a laser picture).
void Reconnect(hw::Rig& rig, bool laser_picture, hw::LaserWatchdog& watchdog) {
  rig.laser->SetOn(false);
  const LostCamera lost(*rig.camera);
  rig.camera.reset();  // release the lost one first: one controller per camera
  try {
    rig.camera = rig.reopen_camera();
  } catch (...) {
    rig.camera = std::make_unique<LostCamera>(lost);  // never a null camera in the rig
    throw;
  }
  watchdog.Kick();
  // A trip while the camera was away (the interlock opened, or the reopening stalled) ends the
  // frame here: turning the laser back on for the retried picture would undo the watchdog.
  watchdog.ThrowIfTripped();
  if (laser_picture) rig.laser->SetOn(true);
}

// A picture, taken again after a timeout or an incomplete picture (retry the step), and after
// a lost camera once it is reopened; any other fault propagates at once.
hw::Picture GrabWithRetries(hw::Rig& rig, const FrameScanOptions& options, hw::LaserWatchdog& watchdog,
                            int& reconnects_left, bool laser_picture = false) {
  const auto timeout = std::max(options.grab_timeout, rig.grab_timeout);
  for (int attempt = 0;; ++attempt) {
    watchdog.Kick();
    try {
      return rig.camera->Grab(timeout);
    } catch (const hw::CameraTimeoutError&) {
      if (attempt >= options.grab_retries) throw;
    } catch (const hw::CameraLostError&) {
      if (!rig.reopen_camera || reconnects_left <= 0) throw;
      --reconnects_left;
      Reconnect(rig, laser_picture, watchdog);
    }
  }
}

hw::Picture GrabLaserPicture(hw::Rig& rig, const FrameScanOptions& options, hw::LaserWatchdog& watchdog,
                             int& reconnects_left) {
  watchdog.Kick();
  rig.laser->SetOn(true);
  hw::LaserOffGuard off(*rig.laser);
  hw::Picture picture = GrabWithRetries(rig, options, watchdog, reconnects_left, true);
  // Tripped during the picture: it may have been taken with the laser off, and the controlling
  // thread was not in control; the frame fails rather than use it.
  watchdog.ThrowIfTripped();
  return picture;
}

// laser - dark, clamped at 0: what the laser alone added to each pixel.
void SubtractDark(core::Image8& laser, const core::Image8& dark) {
  if (dark.width != laser.width || dark.height != laser.height || dark.channels != laser.channels)
    throw core::RuntimeError("camera: the dark picture's size differs from the laser picture's");
  for (std::size_t i = 0; i < laser.pixels.size(); ++i)
    laser.pixels[i] = laser.pixels[i] > dark.pixels[i] ? std::uint8_t(laser.pixels[i] - dark.pixels[i]) : 0;
}

void RequireScanningDevices(const hw::Rig& rig) {
  for (const auto& [present, name] : {std::pair{bool(rig.camera), "camera"}, std::pair{bool(rig.laser), "laser"},
                                      std::pair{bool(rig.filter), "filter"}, std::pair{bool(rig.laser_stepper), "stepper"}})
    if (!present)
      throw core::InputError("rig " + rig.name + " has no " + name + ": a scan needs a camera, laser, filter and stepper");
}

// Waits with the laser off while a pause is requested; returns false when cancelled meanwhile.
bool WaitWhilePaused(const FrameScanOptions& options, core::Progress& progress) {
  if (!options.pause_requested) return true;
  while (options.pause_requested->load()) {
    if (progress.IsCancelRequested()) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

}  // namespace

core::OrganizedFrame ScanFrame(hw::Rig& rig, const core::Calibration& calibration, const FrameScanOptions& options,
                               core::Progress& progress, bool* cancelled) {
  RequireScanningDevices(rig);
  hw::LaserOffGuard off(*rig.laser);
  hw::LaserWatchdog watchdog(*rig.laser, {rig.watchdog_timeout, rig.interlock_closed});
  *cancelled = false;
  core::FramePipeline pipeline(calibration, rig.sweep.first_step, rig.sweep.step_count, options.pipeline);

  // The paper's first step: laser off, filter open, the color picture.
  rig.laser->SetOn(false);
  rig.filter->MoveTo(hw::Filter::Position::kOpen);
  int reconnects_left = options.reconnects;
  const hw::Picture color = GrabWithRetries(rig, options, watchdog, reconnects_left);
  pipeline.SetColorPicture(color.image, color.format);
  if (options.on_color_picture) options.on_color_picture(color);

  rig.filter->MoveTo(hw::Filter::Position::kClosed);
  LaserExposureControl exposure(rig, options.laser_exposure);  // the color picture's exposure back at the end
  const int stride = std::max(1, options.step_stride);
  const int total = (rig.sweep.step_count + stride - 1) / stride;
  // The second step: filter closed, one laser picture per stepper step.
  for (int i = 0; i < total; ++i) {
    if (progress.IsCancelRequested() || !WaitWhilePaused(options, progress)) {
      *cancelled = true;
      break;
    }
    const int step = rig.sweep.first_step + i * stride;
    watchdog.Kick();
    rig.laser_stepper->MoveTo(step);
    const auto grab = [&] {
      hw::Picture picture = GrabLaserPicture(rig, options, watchdog, reconnects_left);
      if (options.dark_pictures)
        SubtractDark(picture.image, GrabWithRetries(rig, options, watchdog, reconnects_left).image);
      return picture;
    };
    const hw::Picture picture = exposure.TakeStep(step, grab, pipeline);
    if (options.on_laser_picture) options.on_laser_picture(step, picture);
    if (options.on_step) options.on_step(pipeline.frame(), step);
    progress.Report("laser sweep", std::size_t(i + 1), std::size_t(total));
  }
  rig.filter->MoveTo(hw::Filter::Position::kOpen);
  return pipeline.frame();
}

namespace {

// The exposures a frame's pictures were taken at, for its record: the color picture's, and the
// mean of the laser pictures' (auto and multi exposure change it step by step; multi: the base
// picture of each step). Watches the pictures through the frame's callbacks, keeping any there.
struct FrameExposures {
  double color_us = 0, laser_sum_us = 0;
  int laser_pictures = 0;

  void Watch(FrameScanOptions& options) {
    options.on_color_picture = [this, next = options.on_color_picture](const hw::Picture& p) {
      color_us = p.exposure_us;
      if (next) next(p);
    };
    options.on_laser_picture = [this, next = options.on_laser_picture](int step, const hw::Picture& p) {
      laser_sum_us += p.exposure_us;
      ++laser_pictures;
      if (next) next(step, p);
    };
  }
  // A camera that does not report a picture's exposure: its setting now (the color one).
  void Record(FrameRecord& record, double camera_us) const {
    record.color_exposure_us = color_us > 0 ? color_us : camera_us;
    record.laser_exposure_us = laser_pictures > 0 && laser_sum_us > 0 ? laser_sum_us / laser_pictures : camera_us;
  }
};

// Scans frame `index` and saves it (raw pictures, points, then the manifest naming them).
// Returns false when cancelled: nothing of the frame is saved.
bool ScanAndSaveFrame(hw::Rig& rig, const core::Calibration& calibration, const ScanOptions& options, int index,
                      ProjectManifest& manifest, core::Progress& progress) {
  namespace fs = std::filesystem;
  const std::string& dir = options.project_dir;
  const auto start = std::chrono::steady_clock::now();
  rig.positioner->PlaceForFrame(index);
  bool cancelled = false;
  FrameScanOptions frame_options = options.frame;
  std::optional<RawFrameRecorder> raw;  // the raw pictures, for `reprocess`
  if (manifest.plan.keep_raw) {
    raw.emplace();
    frame_options.on_color_picture = [&raw](const hw::Picture& p) { raw->SetColor(p); };
    frame_options.on_laser_picture = [&raw](int step, const hw::Picture& p) { raw->AddLaser(step, p); };
  }
  FrameExposures exposures;
  exposures.Watch(frame_options);
  const core::OrganizedFrame frame = ScanFrame(rig, calibration, frame_options, progress, &cancelled);
  if (cancelled) return false;
  // Steps lost during the sweep put every laser plane after them in the wrong place: such a
  // frame is not saved (the check homes the stepper again for the next one).
  if (rig.check_stepper_home) rig.check_stepper_home();
  FrameRecord record;
  record.index = index;
  record.file = FrameFileName(index);
  const core::PointCloud cloud = frame.ToPointCloud();
  if (raw) {  // before the points: a frame on disk always has its raw pictures
    record.raw_file = RawFileName(index);
    fs::create_directories(dir + "/raw");
    raw->Write(dir + "/" + record.raw_file);
  }
  core::WritePly(dir + "/" + record.file, cloud);
  record.points = cloud.size();
  record.first_step = rig.sweep.first_step;
  record.step_count = rig.sweep.step_count;
  record.turntable_step = rig.positioner->TurntableStep();
  exposures.Record(record, rig.camera->ExposureUs());
  record.scan_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  manifest.frames.push_back(record);
  WriteManifest(dir, manifest);
  core::log::Info("frame " + std::to_string(index) + " saved: " + record.file + ", " + std::to_string(record.points) +
                  " points, " + std::to_string(record.scan_seconds) + " s");
  progress.Report("frames", std::size_t(index + 1), std::size_t(options.frames));
  return true;
}

}  // namespace

ScanResult ScanProject(hw::Rig& rig, const core::Calibration& calibration, const std::string& rig_name,
                       const std::string& calibration_source, const ScanOptions& options, core::Progress& progress) {
  namespace fs = std::filesystem;
  RequireScanningDevices(rig);  // before anything is written
  if (!rig.positioner) throw core::InputError("rig " + rig.name + " has no object positioner");
  const std::string& dir = options.project_dir;
  fs::create_directories(dir + "/frames");
  ScanResult result;
  if (options.first_frame > 0) {
    result.manifest = ReadManifest(dir);  // resuming: the project is already set up
  } else {
    core::WriteCalibration(dir + "/calibration.json", calibration);
    result.manifest.rig = rig_name;
    result.manifest.calibration_source = calibration_source;
    result.manifest.plan = options.plan;
    result.manifest.plan.frames = options.frames;
    WriteManifest(dir, result.manifest);
    if (rig.simulation) rig.simulation->WriteGroundTruth(dir + "/ground_truth", options.frames);
  }

  core::log::Info("scanning frames " + std::to_string(options.first_frame) + ".." + std::to_string(options.frames - 1) +
                  " into " + dir);
  for (int index = options.first_frame; index < options.frames; ++index) {
    try {
      if (!ScanAndSaveFrame(rig, calibration, options, index, result.manifest, progress)) {
        core::log::Warn("scan interrupted in frame " + std::to_string(index) + ": it is left out");
        result.cancelled = true;  // the interrupted frame is left out, cleanly
        break;
      }
    } catch (const std::exception& e) {
      core::log::Error("frame " + std::to_string(index) + " failed: " + e.what());
      // Said only as the laser itself reports it: its guard may have failed to switch it off.
      const std::string laser = rig.laser->IsOn() ? "THE LASER MAY STILL BE ON: switch it off at its key"
                                                  : "The laser is off";
      throw FrameFailedError("frame " + std::to_string(index) + " failed: " + e.what() + ". " + laser + "; the " +
                             std::to_string(result.manifest.frames.size()) + " completed frame(s) are kept in " + dir);
    }
  }
  return result;
}

}  // namespace colorscan::app
