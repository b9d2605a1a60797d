#include "core/calibration/target_laser_line.h"

#include <algorithm>
#include <cmath>

#include "core/common/errors.h"

namespace colorscan::core {
namespace {

// The red samples of row v and their spacing in pixels: every column of a mono picture (or
// the red channel of RGB), the red sites of a Bayer RG8 mosaic (even columns of even rows; an
// odd row takes the mean of the rows above and below).
int ReadRow(const Image8& p, PixelFormat format, int v, std::vector<float>* values) {
  const bool bayer = format == PixelFormat::kBayerRG8;
  const int spacing = bayer ? 2 : 1;
  const int n = p.width / spacing;
  values->resize(std::size_t(n));
  if (!bayer) {
    for (int i = 0; i < n; ++i) (*values)[i] = p.row(v)[i * p.channels];
  } else if (v % 2 == 0) {
    for (int i = 0; i < n; ++i) (*values)[i] = p.row(v)[2 * i];
  } else {
    const std::uint8_t* above = p.row(v - 1);
    const std::uint8_t* below = p.row(v + 1 < p.height ? v + 1 : v - 1);
    for (int i = 0; i < n; ++i) (*values)[i] = 0.5f * (float(above[2 * i]) + float(below[2 * i]));
  }
  return spacing;
}

// The plate's level under the line: the median of the samples 4 to 10 sites either side of
// the peak. Not the whole row's: the row also holds the dark background beside the target and
// the other plate, and on a narrow line the peak's neighbours are only a few DN above the
// plate, so a background off by one DN shifts the centre by a tenth of a pixel, the same way
// along the whole line (the systematic error plate A showed).
float LocalBackground(const std::vector<float>& values, int peak) {
  std::vector<float> around;
  for (int d = 4; d <= 10; ++d)
    for (int i : {peak - d, peak + d})
      if (i >= 0 && i < int(values.size())) around.push_back(values[std::size_t(i)]);
  if (around.empty()) return 0;
  auto middle = around.begin() + std::ptrdiff_t(around.size() / 2);
  std::nth_element(around.begin(), middle, around.end());
  return *middle;
}

}  // namespace

std::vector<LineSample> ExtractTargetLaserLine(const Image8& picture, PixelFormat format, const TargetLineOptions& o) {
  if (picture.empty()) throw InputError("target laser line: the picture is empty");
  if (format == PixelFormat::kBayerRG8 && (picture.width % 2 || picture.height % 2))
    throw InputError("target laser line: a Bayer picture must have even width and height");
  std::vector<LineSample> samples;
  std::vector<float> values;
  for (int v = 0; v < picture.height; ++v) {
    const int spacing = ReadRow(picture, format, v, &values);
    const int n = int(values.size());
    const int peak = int(std::max_element(values.begin(), values.end()) - values.begin());
    if (peak < 1 || peak + 1 >= n || values[peak] >= o.saturation_dn) continue;
    const float background = LocalBackground(values, peak);
    const double a = values[peak - 1] - background, b = values[peak] - background, c = values[peak + 1] - background;
    if (b < o.min_peak_dn || a <= 0.5 || c <= 0.5) continue;
    // Ambiguous: another local maximum, clear of this peak, nearly as strong.
    bool ambiguous = false;
    for (int i = 1; i + 1 < n && !ambiguous; ++i)
      if (std::abs(i - peak) > 3 && values[i] >= values[i - 1] && values[i] >= values[i + 1] &&
          values[i] - background > o.max_second_peak_ratio * b)
        ambiguous = true;
    if (ambiguous) continue;
    const double la = std::log(a), lb = std::log(b), lc = std::log(c);
    const double curvature = la - 2 * lb + lc;
    if (curvature >= 0) continue;  // not a peak
    const double offset = 0.5 * (la - lc) / curvature;
    if (std::abs(offset) > 1) continue;
    LineSample s;
    s.row = v;
    s.u_px = float((peak + offset) * spacing);
    s.peak_dn = float(b);
    s.width_px = float(spacing / std::sqrt(-curvature));  // the Gaussian's sigma
    s.quality = 1;
    samples.push_back(s);
  }
  return samples;
}

}  // namespace colorscan::core
