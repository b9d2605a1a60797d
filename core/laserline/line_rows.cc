#include "core/laserline/line_rows.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/common/errors.h"

namespace colorscan::core {

SiteLayout LayoutOf(const Image8& picture, PixelFormat format) {
  if (format == PixelFormat::kRgb8 && picture.channels != 3) throw InputError("an RGB8 picture must have 3 channels");
  if (format != PixelFormat::kRgb8 && picture.channels != 1) throw InputError("a mono or Bayer picture must have 1 channel");
  if (format == PixelFormat::kBayerRG8 && (picture.width % 2 || picture.height % 2))
    throw InputError("a Bayer picture must have even width and height");
  if (format == PixelFormat::kBayerRG8) return {2, 2, true};
  if (format == PixelFormat::kRgb8) return {3, 1, false};  // red is channel 0
  return {1, 1, false};
}

RowRange RowsOf(const Image8& picture, const RegionOfInterest& roi) {
  const int end = roi.height_px ? roi.v0_px + roi.height_px : picture.height;
  if (roi.v0_px >= picture.height || end > picture.height)
    throw InputError("laser line options: roi rows " + std::to_string(roi.v0_px) + ".." + std::to_string(end - 1) +
                     " leave the picture of " + std::to_string(picture.height) + " rows");
  return {roi.v0_px, end};
}

SiteRange SitesOf(const Image8& picture, const SiteLayout& layout, const RegionOfInterest& roi) {
  const int end_px = roi.width_px ? roi.u0_px + roi.width_px : picture.width;
  if (roi.u0_px >= picture.width || end_px > picture.width)
    throw InputError("laser line options: roi columns " + std::to_string(roi.u0_px) + ".." +
                     std::to_string(end_px - 1) + " leave the picture of " + std::to_string(picture.width) + " columns");
  const int s = layout.spacing_px;
  return {(roi.u0_px + s - 1) / s, (end_px + s - 1) / s};  // sites whose column lies in the region
}

double LineQuality(double height_dn, bool saturated, const LaserLineOptions& options) {
  const double strength = std::clamp((height_dn - options.min_peak_dn) / (3 * options.min_peak_dn), 0.0, 1.0);
  return strength * (saturated ? 0.5 : 1.0);
}

namespace {

// A Bayer odd row from its red neighbours: the mean of the two centres when they agree.
std::optional<LineSample> Between(const std::optional<LineSample>& above, const std::optional<LineSample>& below,
                                  const LaserLineOptions& options) {
  if (!above || !below || std::abs(above->u_px - below->u_px) > options.max_row_jump_px) return std::nullopt;
  LineSample s;
  s.u_px = 0.5f * (above->u_px + below->u_px);
  s.peak_dn = 0.5f * (above->peak_dn + below->peak_dn);
  s.width_px = 0.5f * (above->width_px + below->width_px);
  s.quality = std::min(above->quality, below->quality);
  s.saturated = above->saturated || below->saturated;
  return s;
}

}  // namespace

std::vector<LineSample> CollectRows(std::vector<std::optional<LineSample>>& found, const RowRange& rows,
                                    const SiteLayout& layout, const LaserLineOptions& options) {
  std::vector<LineSample> samples;
  samples.reserve(rows.end - rows.begin);
  for (int v = rows.begin; v < rows.end; ++v) {
    std::optional<LineSample> s = found[v];
    if (layout.bayer && v % 2) {
      if (v - 1 < rows.begin) continue;
      s = v + 1 < rows.end ? Between(found[v - 1], found[v + 1], options) : found[v - 1];
    }
    if (!s) continue;
    s->row = v;
    samples.push_back(*s);
  }
  return samples;
}

}  // namespace colorscan::core
