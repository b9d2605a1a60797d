#pragma once
// Taking N pictures on a rig and writing them as PNG (color pictures demosaiced) with a JSON
// sidecar of the camera settings per picture (docs CLI.md, `capture`). The laser is on only
// while a laser picture is being taken, and a watchdog turns it off if this thread stalls.

#include <chrono>
#include <string>

#include "core/common/progress.h"
#include "hardware/rig.h"

namespace colorscan::app {

struct CaptureOptions {
  int count = 1;                       // pictures to take, 1 to 100000
  std::string out_dir;                 // must exist (PrepareOutputDirectory)
  bool laser_on = false;               // laser pictures (needs a laser)
  bool filter_closed = false;          // the filter closed (needs a filter; open needs none)
  std::chrono::milliseconds grab_timeout{0};  // 0: the rig's
  int grab_retries = 2;                // retries after a timeout or an incomplete picture
};

struct CaptureResult {
  int written = 0;
  bool cancelled = false;
};

// Files DIR/picture_000.png and DIR/picture_000.json, ... Throws core::InputError when the rig
// lacks a device the options need, core::RuntimeError when a device fails (pictures written
// so far stay).
CaptureResult CapturePictures(hw::Rig& rig, const CaptureOptions& options, core::Progress& progress);

}  // namespace colorscan::app
