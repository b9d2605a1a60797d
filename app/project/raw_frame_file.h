#pragma once
// The raw pictures of one frame, kept so the frame can be re-triangulated after a
// recalibration (`colorscan-cli reprocess`): the color picture whole, and of each laser
// picture only the region around its line (core/image/line_region.h), each losslessly
// compressed (PNG). One file per frame, raw/frame_NNN.raw, written atomically before the
// frame's points, so a frame on disk always has its complete raw pictures. Layout in
// docs/project-format.md.

#include <functional>
#include <string>
#include <vector>

#include "core/image/image.h"
#include "core/image/line_region.h"
#include "hardware/devices.h"

namespace colorscan::app {

class RawFrameRecorder {
 public:
  explicit RawFrameRecorder(core::LineRegionOptions options = {}) : options_(options) {}

  void SetColor(const hw::Picture& picture);
  // Cuts and compresses at once: the full picture is not kept.
  void AddLaser(int step, const hw::Picture& picture);
  // Writes atomically. Throws core::RuntimeError.
  void Write(const std::string& path) const;
  std::size_t compressed_bytes() const;

 private:
  struct Laser {
    int step;
    std::uint8_t fill_dn;
    std::vector<std::int16_t> start_px;
    int window_px;
    std::string png;
  };
  core::LineRegionOptions options_;
  core::PixelFormat color_format_ = core::PixelFormat::kBayerRG8, laser_format_ = core::PixelFormat::kBayerRG8;
  std::string color_png_;
  int width_px_ = 0, height_px_ = 0;
  std::vector<Laser> lasers_;
};

struct RawFrameCallbacks {
  std::function<void(const core::Image8& picture, core::PixelFormat format)> color;
  std::function<void(int step, const core::Image8& picture, core::PixelFormat format)> laser;
};

// Reads a raw frame file picture by picture (a frame's laser pictures restored whole would
// be half a gigabyte). Throws core::InputError naming the file and what is wrong.
void ReadRawFrame(const std::string& path, const RawFrameCallbacks& callbacks);

}  // namespace colorscan::app
