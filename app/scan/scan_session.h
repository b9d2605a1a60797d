#pragma once
// Scanning frames on a rig (docs ARCHITECTURE.md, "The data flow of one frame"): for each
// frame the object is placed, the color picture is taken (laser off, filter open), then one
// laser picture per step of the sweep (filter closed), each turned into points at once.
// The laser is on only while a laser picture is being taken, on every path out.

#include <atomic>
#include <functional>
#include <memory>
#include <string>

#include "app/project/project.h"
#include "core/calibration/calibration.h"
#include "core/common/errors.h"
#include "core/common/progress.h"
#include "core/frame/organized_frame.h"
#include "core/pipeline/frame_pipeline.h"
#include "hardware/rig.h"

namespace colorscan::app {

struct FrameScanOptions {
  core::FramePipelineOptions pipeline;
  int step_stride = 1;  // 1: every step of the sweep; 2: every other (a quicker, coarser frame)
  std::chrono::milliseconds grab_timeout{2000};  // the rig's grab_timeout is used when longer
  // A picture that times out or arrives incomplete (hw::CameraTimeoutError) is taken again this
  // many times before the frame fails.
  int grab_retries = 2;
  // After a lost camera, this many reconnects per frame (rig.reopen_camera) with the laser off
  // before the frame fails; 0 fails at once.
  int reconnects = 1;
  // After each laser picture, a dark one (laser off, filter still closed) subtracted from it:
  // ambient light that passes the filter is removed, at twice the pictures per step.
  bool dark_pictures = false;
  // The laser pictures' exposure: fixed, auto or several merged per step (laser_exposure_control.h).
  core::LaserExposurePlan laser_exposure;
  // Pause and resume between steps (the laser is off while paused); cancel stays with Progress.
  std::shared_ptr<std::atomic<bool>> pause_requested;
  // Called after each laser step with the frame so far, so a 3D view can grow live.
  std::function<void(const core::OrganizedFrame& frame_so_far, int step)> on_step;
  // Called with each picture as it is taken (for keeping raw pictures); may be empty.
  std::function<void(const hw::Picture&)> on_color_picture;
  std::function<void(int step, const hw::Picture&)> on_laser_picture;
};

// Scans the frame the object is placed for now. Returns the organized frame; when cancelled,
// returns what it has with `*cancelled` set. The laser is on only around a laser picture; a
// hw::LaserWatchdog (the rig's watchdog_timeout, and its interlock) turns it off if this thread
// stalls, and the frame then fails with core::RuntimeError. A rig without a camera, laser,
// filter or stepper is a core::InputError.
core::OrganizedFrame ScanFrame(hw::Rig& rig, const core::Calibration& calibration, const FrameScanOptions& options,
                               core::Progress& progress, bool* cancelled);

struct ScanOptions {
  int frames = 1;
  std::string project_dir;
  FrameScanOptions frame;
  // Resuming (`scan --resume`): the frames before this one are already in the project, whose
  // manifest (recovered, app/project/recovery.h) is carried on; nothing else is rewritten.
  int first_frame = 0;
  // Kept in the manifest so a resume carries on exactly; `plan.frames` is set from `frames`.
  ScanPlan plan;
};

// A frame of ScanProject failed (a device fault, a full disk, an error in the pipeline): the
// message says which frame and why; the laser is off, the frames before it are saved and the
// project can be resumed (app/project/recovery.h).
class FrameFailedError : public core::RuntimeError {
 public:
  using core::RuntimeError::RuntimeError;
};

struct ScanResult {
  ProjectManifest manifest;
  bool cancelled = false;
};

// Scans `frames` frames into the project folder (which must already exist): the calibration
// copy, one PLY per frame, the manifest after each frame, and for simulated rigs the ground
// truth. Throws FrameFailedError when a frame fails; completed frames stay on disk. After each
// sweep the rig's stepper is homed to check it (rig.check_stepper_home), before saving.
ScanResult ScanProject(hw::Rig& rig, const core::Calibration& calibration, const std::string& rig_name,
                       const std::string& calibration_source, const ScanOptions& options, core::Progress& progress);

}  // namespace colorscan::app
