#pragma once
// The part of a laser picture that matters: a window around the laser line in each pair of
// rows (a Bayer RG8 row pair holds one red row), and a fill value for everything else. A
// 1280 x 1024 picture of 1.3 MB keeps 48 columns of each row pair with a line: under 4% of
// it, which is what lets a project keep the raw pictures of a frame of 390 steps.

#include <cstdint>
#include <vector>

#include "core/image/image.h"

namespace colorscan::core {

struct LineRegionOptions {
  // Columns kept either side of a row pair's brightest pixel (even, >= 8). The line extractor
  // reads +-(window_half_width_px + 1) around the peak; the rest is margin for slope.
  int half_width_px = 24;
  // A row pair is kept when its brightest pixel rises this far above the picture's most
  // common value (the dark background), in DN (>= 1). Below the extractor's own threshold.
  int min_rise_dn = 6;
};

struct LineRegion {
  int width_px = 0, height_px = 0;  // of the whole picture (1 channel, even height)
  int window_px = 0;                // columns kept per row pair
  std::uint8_t fill_dn = 0;         // the value of every pixel not kept
  std::vector<std::int16_t> start_px;  // per row pair: first kept column (even), or -1 (none)
  Image8 strip;                     // window_px wide, two rows per kept row pair, in order
};

// One-channel pictures (mono or Bayer) with even height. Throws InputError otherwise.
LineRegion CutLineRegion(const Image8& picture, const LineRegionOptions& options = {});
// The whole picture again: kept windows exact, the rest fill_dn.
Image8 RestorePicture(const LineRegion& region);

}  // namespace colorscan::core
