#include "core/image/line_region.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <string>

#include "core/common/errors.h"

namespace colorscan::core {
namespace {

std::uint8_t MostCommonValue(const Image8& picture) {
  std::array<std::size_t, 256> histogram{};
  for (std::uint8_t v : picture.pixels) ++histogram[v];
  return std::uint8_t(std::max_element(histogram.begin(), histogram.end()) - histogram.begin());
}

}  // namespace

LineRegion CutLineRegion(const Image8& picture, const LineRegionOptions& options) {
  if (picture.channels != 1 || picture.height % 2 || picture.width < 2)
    throw InputError("line region: a picture of 1 channel and even height is needed, not " + std::to_string(picture.width) +
                     "x" + std::to_string(picture.height) + "x" + std::to_string(picture.channels));
  if (options.half_width_px < 8 || options.half_width_px % 2 || options.min_rise_dn < 1)
    throw InputError("line region: half_width_px must be even and >= 8, min_rise_dn >= 1");
  LineRegion region;
  region.width_px = picture.width;
  region.height_px = picture.height;
  region.window_px = std::min(2 * options.half_width_px, picture.width - picture.width % 2);
  region.fill_dn = MostCommonValue(picture);
  std::vector<std::uint8_t> kept;
  for (int pair = 0; pair < picture.height / 2; ++pair) {
    int peak_u = 0, peak = -1;
    for (int r = 2 * pair; r < 2 * pair + 2; ++r) {
      const std::uint8_t* row = picture.row(r);
      const auto it = std::max_element(row, row + picture.width);
      if (*it > peak) peak = *it, peak_u = int(it - row);
    }
    if (peak < region.fill_dn + options.min_rise_dn) {
      region.start_px.push_back(-1);
      continue;
    }
    // Even start, so the window keeps the Bayer pattern's phase.
    int start = std::clamp(peak_u - options.half_width_px, 0, picture.width - region.window_px);
    start -= start % 2;
    region.start_px.push_back(std::int16_t(start));
    for (int r = 2 * pair; r < 2 * pair + 2; ++r) kept.insert(kept.end(), picture.row(r) + start, picture.row(r) + start + region.window_px);
  }
  region.strip.width = region.window_px;
  region.strip.height = int(kept.size() / std::max(region.window_px, 1));
  region.strip.channels = 1;
  region.strip.pixels = std::move(kept);
  return region;
}

Image8 RestorePicture(const LineRegion& region) {
  // The region may come from a damaged file: every window must fit the picture and the strip.
  const auto kept = std::count_if(region.start_px.begin(), region.start_px.end(), [](std::int16_t s) { return s >= 0; });
  bool fits = region.width_px > 0 && region.height_px > 0 && region.height_px <= (1 << 15) && region.width_px <= (1 << 15) &&
              region.start_px.size() == std::size_t(region.height_px / 2) && region.strip.width == region.window_px &&
              region.strip.channels == 1 && region.strip.height == 2 * kept &&
              region.strip.pixels.size() == std::size_t(region.strip.width) * region.strip.height;
  for (std::int16_t s : region.start_px) fits = fits && s + region.window_px <= region.width_px;
  if (!fits) throw InputError("line region: the windows do not fit a " + std::to_string(region.width_px) + "x" +
                              std::to_string(region.height_px) + " picture");
  Image8 picture(region.width_px, region.height_px, 1);
  std::fill(picture.pixels.begin(), picture.pixels.end(), region.fill_dn);
  int strip_row = 0;
  for (std::size_t pair = 0; pair < region.start_px.size(); ++pair) {
    const int start = region.start_px[pair];
    if (start < 0) continue;
    for (int r = 0; r < 2; ++r, ++strip_row)
      std::memcpy(picture.row(int(2 * pair) + r) + start, region.strip.row(strip_row), std::size_t(region.window_px));
  }
  return picture;
}

}  // namespace colorscan::core
