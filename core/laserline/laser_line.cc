#include "core/laserline/laser_line.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/common/errors.h"

namespace colorscan::core {
namespace {

// The laser channel of one picture row: the samples a red laser is seen in, with their
// columns. For Bayer RG8 the red sites are at even rows and even columns; an odd row takes the
// mean of the red rows above and below (the line is nearly straight over two rows).
class LaserRowReader {
 public:
  LaserRowReader(const Image8& picture, PixelFormat format) : picture_(picture), bayer_(format == PixelFormat::kBayerRG8) {
    if (format == PixelFormat::kRgb8 && picture.channels != 3) throw InputError("an RGB8 picture must have 3 channels");
    if (format != PixelFormat::kRgb8 && picture.channels != 1) throw InputError("a mono or Bayer picture must have 1 channel");
    if (bayer_ && (picture.width % 2 || picture.height % 2)) throw InputError("a Bayer picture must have even width and height");
    spacing_ = bayer_ ? 2 : 1;
    values_.resize(picture.width / spacing_);
  }

  int spacing() const { return spacing_; }
  std::size_t size() const { return values_.size(); }
  // Column of sample i in picture pixels.
  double ColumnOf(double i) const { return i * spacing_; }

  const std::vector<float>& Read(int v) {
    const int n = static_cast<int>(values_.size());
    if (!bayer_) {
      const std::uint8_t* row = picture_.row(v);
      const int stride = picture_.channels;  // RGB8: red is channel 0
      for (int i = 0; i < n; ++i) values_[i] = row[i * stride];
    } else if (v % 2 == 0) {
      const std::uint8_t* row = picture_.row(v);
      for (int i = 0; i < n; ++i) values_[i] = row[2 * i];
    } else {
      const std::uint8_t* above = picture_.row(v - 1);
      const std::uint8_t* below = picture_.row(v + 1 < picture_.height ? v + 1 : v - 1);
      for (int i = 0; i < n; ++i) values_[i] = 0.5f * (float(above[2 * i]) + float(below[2 * i]));
    }
    return values_;
  }

 private:
  const Image8& picture_;
  bool bayer_;
  int spacing_ = 1;
  std::vector<float> values_;
};

// Looks for the strongest sample outside [lo, hi] that is a local maximum.
float StrongestOutside(const std::vector<float>& values, int lo, int hi) {
  float best = 0;
  const int n = static_cast<int>(values.size());
  for (int i = 1; i + 1 < n; ++i) {
    if (i >= lo && i <= hi) continue;
    if (values[i] >= values[i - 1] && values[i] >= values[i + 1]) best = std::max(best, values[i]);
  }
  return best;
}

}  // namespace

std::string LaserLineOptions::Validate() const {
  if (window_half_width_px < 2 || window_half_width_px > 50) return "window_half_width_px must be from 2 to 50";
  if (!(min_peak_dn > 0 && min_peak_dn < 255)) return "min_peak_dn must be above 0 and below 255";
  if (!(max_second_peak_ratio >= 0 && max_second_peak_ratio <= 1)) return "max_second_peak_ratio must be from 0 to 1";
  if (saturation_dn < 1 || saturation_dn > 255) return "saturation_dn must be from 1 to 255";
  if (max_saturated_samples < 0) return "max_saturated_samples must be 0 or more";
  if (!(min_width_px > 0 && min_width_px < max_width_px)) return "min_width_px must be above 0 and below max_width_px";
  return {};
}

std::vector<LineSample> ExtractLaserLine(const Image8& picture, PixelFormat format, const LaserLineOptions& options) {
  if (const std::string problem = options.Validate(); !problem.empty())
    throw InputError("laser line options: " + problem);
  LaserRowReader reader(picture, format);
  const int half = std::max(1, options.window_half_width_px / reader.spacing());
  const int n = static_cast<int>(reader.size());
  std::vector<LineSample> samples;
  samples.reserve(picture.height);

  for (int v = 0; v < picture.height; ++v) {
    const std::vector<float>& values = reader.Read(v);
    const int peak = static_cast<int>(std::max_element(values.begin(), values.end()) - values.begin());
    const int lo = peak - half, hi = peak + half;
    if (lo - 1 < 0 || hi + 1 >= n) continue;  // the window must fit, with a background sample each side
    // Background: the mean of the two samples just outside the window.
    const float background = 0.5f * (values[lo - 1] + values[hi + 1]);
    const float height = values[peak] - background;
    if (height < options.min_peak_dn) continue;
    if (StrongestOutside(values, lo - 1, hi + 1) - background > options.max_second_peak_ratio * height) continue;

    double sum = 0, moment = 0, second = 0;
    int saturated = 0;
    for (int i = lo; i <= hi; ++i) {
      saturated += values[i] >= options.saturation_dn;
      const double w = std::max(0.f, values[i] - background);
      sum += w;
      moment += w * i;
    }
    if (saturated > options.max_saturated_samples || sum <= 0) continue;
    const double center = moment / sum;
    for (int i = lo; i <= hi; ++i) {
      const double w = std::max(0.f, values[i] - background);
      second += w * (i - center) * (i - center);
    }
    const double width_px = std::sqrt(second / sum) * reader.spacing();
    if (width_px < options.min_width_px || width_px > options.max_width_px) continue;

    LineSample sample;
    sample.row = v;
    sample.u_px = static_cast<float>(reader.ColumnOf(center));
    sample.peak_dn = height;
    sample.width_px = static_cast<float>(width_px);
    // Quality: how far the peak clears the acceptance threshold (saturating at 4x), lowered
    // for saturated samples.
    const double strength = std::clamp((height - options.min_peak_dn) / (3 * options.min_peak_dn), 0.0, 1.0);
    sample.quality = static_cast<float>(strength * (saturated ? 0.5 : 1.0));
    samples.push_back(sample);
  }
  return samples;
}

}  // namespace colorscan::core
