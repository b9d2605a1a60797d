#include "app/scan/scan_session.h"

#include <chrono>
#include <filesystem>
#include <optional>

#include "app/project/raw_frame_file.h"
#include "core/calibration/calibration_file.h"
#include "core/common/errors.h"
#include "core/io/ply.h"
#include "hardware/sim/sim_world.h"

namespace colorscan::app {
namespace {

// Turns the laser off when the scope ends, whichever way it ends (return, exception).
class LaserOffGuard {
 public:
  explicit LaserOffGuard(hw::Laser& laser) : laser_(laser) {}
  ~LaserOffGuard() {
    try {
      laser_.SetOn(false);
    } catch (...) {
      // Nothing more can be done from a destructor; the hardware layer's watchdog is the
      // last line of defence.
    }
  }
  LaserOffGuard(const LaserOffGuard&) = delete;
  LaserOffGuard& operator=(const LaserOffGuard&) = delete;

 private:
  hw::Laser& laser_;
};

hw::Picture GrabLaserPicture(hw::Rig& rig, std::chrono::milliseconds timeout) {
  rig.laser->SetOn(true);
  LaserOffGuard off(*rig.laser);
  return rig.camera->Grab(timeout);
}

}  // namespace

core::OrganizedFrame ScanFrame(hw::Rig& rig, const core::Calibration& calibration, const FrameScanOptions& options,
                               core::Progress& progress, bool* cancelled) {
  LaserOffGuard off(*rig.laser);
  *cancelled = false;
  core::FramePipeline pipeline(calibration, rig.sweep.first_step, rig.sweep.step_count, options.pipeline);

  rig.laser->SetOn(false);
  rig.filter->MoveTo(hw::Filter::Position::kOpen);
  const hw::Picture color = rig.camera->Grab(options.grab_timeout);
  pipeline.SetColorPicture(color.image, color.format);
  if (options.on_color_picture) options.on_color_picture(color);

  rig.filter->MoveTo(hw::Filter::Position::kClosed);
  const int stride = std::max(1, options.step_stride);
  const int total = (rig.sweep.step_count + stride - 1) / stride;
  for (int i = 0; i < total; ++i) {
    if (progress.IsCancelRequested()) {
      *cancelled = true;
      break;
    }
    const int step = rig.sweep.first_step + i * stride;
    rig.laser_stepper->MoveTo(step);
    const hw::Picture picture = GrabLaserPicture(rig, options.grab_timeout);
    pipeline.AddLaserPicture(step, picture.image, picture.format);
    if (options.on_laser_picture) options.on_laser_picture(step, picture);
    progress.Report("laser sweep", std::size_t(i + 1), std::size_t(total));
  }
  rig.filter->MoveTo(hw::Filter::Position::kOpen);
  return pipeline.frame();
}

ScanResult ScanProject(hw::Rig& rig, const core::Calibration& calibration, const std::string& rig_name,
                       const std::string& calibration_source, const ScanOptions& options, core::Progress& progress) {
  namespace fs = std::filesystem;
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

  for (int index = options.first_frame; index < options.frames; ++index) {
    const auto start = std::chrono::steady_clock::now();
    rig.positioner->PlaceForFrame(index);
    bool cancelled = false;
    FrameScanOptions frame_options = options.frame;
    std::optional<RawFrameRecorder> raw;  // the raw pictures, for `reprocess`
    if (result.manifest.plan.keep_raw) {
      raw.emplace();
      frame_options.on_color_picture = [&raw](const hw::Picture& p) { raw->SetColor(p); };
      frame_options.on_laser_picture = [&raw](int step, const hw::Picture& p) { raw->AddLaser(step, p); };
    }
    const core::OrganizedFrame frame = ScanFrame(rig, calibration, frame_options, progress, &cancelled);
    if (cancelled) {
      result.cancelled = true;  // the interrupted frame is left out, cleanly
      break;
    }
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
    record.color_exposure_us = record.laser_exposure_us = rig.camera->ExposureUs();
    record.scan_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    result.manifest.frames.push_back(record);
    WriteManifest(dir, result.manifest);
    progress.Report("frames", std::size_t(index + 1), std::size_t(options.frames));
  }
  return result;
}

}  // namespace colorscan::app
