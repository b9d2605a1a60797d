#pragma once
// A plain 8-bit picture (row-major, interleaved channels). The devices hand these on, so that
// no public header needs OpenCV; core wraps them in cv::Mat internally without copying.

#include <cstdint>
#include <vector>

namespace colorscan::core {

// How the bytes of a camera picture are to be read.
enum class PixelFormat {
  kMono8,     // 1 channel
  kBayerRG8,  // 1 channel mosaic: R at (even row, even column), B at (odd, odd), G elsewhere
  kRgb8,      // 3 channels
};

struct Image8 {
  int width = 0;
  int height = 0;
  int channels = 1;
  std::vector<std::uint8_t> pixels;  // height * width * channels

  Image8() = default;
  Image8(int w, int h, int c) : width(w), height(h), channels(c), pixels(std::size_t(w) * h * c, 0) {}

  bool empty() const { return pixels.empty(); }
  std::uint8_t* row(int v) { return pixels.data() + std::size_t(v) * width * channels; }
  const std::uint8_t* row(int v) const { return pixels.data() + std::size_t(v) * width * channels; }
  std::uint8_t at(int u, int v, int c = 0) const { return row(v)[u * channels + c]; }
};

}  // namespace colorscan::core
