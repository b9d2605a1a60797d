#include "core/laserline/laser_line_reference.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "core/common/errors.h"
#include "core/laserline/line_rows.h"
#include "core/laserline/line_smoothing.h"

namespace colorscan::core {
namespace {

std::vector<double> SitesOfRow(const Image8& picture, int v, const SiteLayout& layout, const SiteRange& sites) {
  std::vector<double> values;
  for (int i = sites.begin; i < sites.end; ++i) values.push_back(picture.row(v)[std::size_t(i) * layout.stride_bytes]);
  return values;
}

// The albedo of a row's sites (laser_albedo.h; empty: none) and the black level to take off.
struct RowAlbedo {
  std::vector<double> values;  // per site, 0 unknown
  double black_dn = 0;
};

// Rule 10: the sites with the paint divided out when every site of [lo, hi] has a known albedo
// at least 1 / kMaxGain of the peak's, else as they are.
std::vector<double> DividedByAlbedo(const std::vector<double>& x, const RowAlbedo& albedo, int peak, double black,
                                    int lo, int hi) {
  const std::vector<double>& a = albedo.values;
  if (a.empty() || !(a[peak] > 0)) return x;
  for (int i = lo; i <= hi; ++i)
    if (!(a[i] * LaserAlbedo::kMaxGain >= a[peak])) return x;
  std::vector<double> y = x;
  for (int i = lo; i <= hi; ++i) y[i] = black + (x[i] - black) * a[peak] / a[i];
  return y;
}

// What rules 2-6 found in a row.
struct ReferencePeak {
  int peak = 0;
  double background = 0, height = 0;
  int saturated = 0;
  bool clipped = false;
};

// Rules 6-8 and 10 on the row's sites `raw`.
std::optional<LineSample> FitReferenceRow(const std::vector<double>& raw, const RowAlbedo& albedo, const ReferencePeak& p,
                                          int first_site, const SiteLayout& layout, const LaserLineOptions& options,
                                          int half) {
  const int n = int(raw.size()), peak = p.peak;
  const double black = std::min(p.background, albedo.black_dn);
  std::vector<double> x = DividedByAlbedo(raw, albedo, peak, black, peak - half - 1, peak + half + 1);
  const double background = 0.5 * (x[peak - half - 1] + x[peak + half + 1]), height = p.height;
  const int saturated = p.saturated;
  const bool clipped = p.clipped;
  double offset = 0, sigma = 0;
  if (options.method == LineMethod::kGaussianFit && !clipped) {
    const double a = x[peak - 1] - background, b = x[peak] - background, c = x[peak + 1] - background;
    if (a <= 0 || b <= 0 || c <= 0) return std::nullopt;
    const double curvature = std::log(a) - 2 * std::log(b) + std::log(c);
    if (!(curvature < 0)) return std::nullopt;
    offset = 0.5 * (std::log(a) - std::log(c)) / curvature;
    sigma = std::sqrt(-1 / curvature);
  }
  if (options.method == LineMethod::kCenterOfGravity || clipped || sigma > options.gaussian_max_width_sites) {
    int w_half = half;
    double w_background = background;
    if (options.method == LineMethod::kGaussianFit && !clipped) {  // rule 7's wide line
      w_half = std::max(half, int(std::ceil(3 * sigma)));
      if (peak - w_half - 1 < 0 || peak + w_half + 1 >= n) return std::nullopt;
      x = DividedByAlbedo(raw, albedo, peak, black, peak - w_half - 1, peak + w_half + 1);
      w_background = 0.5 * (x[peak - w_half - 1] + x[peak + w_half + 1]);
    }
    double sum = 0, moment = 0, second_moment = 0;
    for (int i = -w_half; i <= w_half; ++i) {
      const double w = std::max(0.0, x[peak + i] - w_background);
      sum += w;
      moment += w * i;
    }
    if (sum <= 0) return std::nullopt;
    offset = moment / sum;
    for (int i = -w_half; i <= w_half; ++i)
      second_moment += std::max(0.0, x[peak + i] - w_background) * (i - offset) * (i - offset);
    sigma = std::sqrt(second_moment / sum);
  }
  if (sigma < options.min_width_sites) return std::nullopt;
  const double width_px = sigma * layout.spacing_px;
  if (width_px < options.min_width_px || width_px > options.max_width_px) return std::nullopt;
  LineSample s;
  s.u_px = float((first_site + peak + offset) * layout.spacing_px);
  s.peak_dn = float(height);
  s.width_px = float(width_px);
  s.quality = float(LineQuality(height, saturated > 0, options));
  s.saturated = saturated > 0;
  if (s.quality < options.min_quality) return std::nullopt;
  return s;
}

std::optional<LineSample> ReferenceRow(const std::vector<double>& x, const RowAlbedo& albedo, int first_site,
                                       const SiteLayout& layout, const LaserLineOptions& options, int half) {
  const int n = int(x.size());
  const int peak = int(std::max_element(x.begin(), x.end()) - x.begin());
  if (peak - half - 1 < 0 || peak + half + 1 >= n) return std::nullopt;
  const double background = 0.5 * (x[peak - half - 1] + x[peak + half + 1]);
  const double height = x[peak] - background;
  if (height < options.min_peak_dn) return std::nullopt;
  double second = 0;
  for (int i = 0; i < n; ++i)
    if (std::abs(i - peak) > half + 1) second = std::max(second, x[i]);
  if (second - background > options.max_second_peak_ratio * height) return std::nullopt;
  int saturated = 0;
  for (int i = peak - half; i <= peak + half; ++i) saturated += x[i] >= options.saturation_dn;
  if (saturated > options.max_saturated_samples) return std::nullopt;

  const bool clipped = std::max({x[peak - 1], x[peak], x[peak + 1]}) >= options.saturation_dn;
  return FitReferenceRow(x, albedo, {peak, background, height, saturated, clipped}, first_site, layout, options, half);
}

RowAlbedo AlbedoOfRow(const LaserAlbedo& albedo, int v, const SiteLayout& layout, const SiteRange& sites) {
  RowAlbedo row;
  if (albedo.empty()) return row;
  row.black_dn = albedo.black_dn();
  for (int i = sites.begin; i < sites.end; ++i) row.values.push_back(albedo.Row(v)[std::size_t(i) * layout.spacing_px]);
  return row;
}

}  // namespace

std::vector<LineSample> ExtractLaserLineReference(const Image8& picture, PixelFormat format,
                                                  const LaserLineOptions& options) {
  return ExtractLaserLineReference(picture, LaserAlbedo(), format, options);
}

std::vector<LineSample> ExtractLaserLineReference(const Image8& picture, const LaserAlbedo& albedo, PixelFormat format,
                                                  const LaserLineOptions& options) {
  if (const std::string problem = options.Validate(); !problem.empty())
    throw InputError("laser line options: " + problem);
  if (options.method == LineMethod::kSteger)  // steger_ridge.cc is plain code itself
    throw InputError("the reference implementation covers the gaussian and cog methods, not steger");
  if (!albedo.empty() && (albedo.width() != picture.width || albedo.height() != picture.height))
    throw InputError("the color picture's reflectance does not match the laser picture's size");
  if (options.orientation == LineOrientation::kHorizontal) {  // search the columns as rows
    Image8 turned(picture.height, picture.width, picture.channels);
    for (int v = 0; v < picture.height; ++v)
      for (int u = 0; u < picture.width; ++u)
        for (int c = 0; c < picture.channels; ++c) turned.row(u)[v * picture.channels + c] = picture.at(u, v, c);
    LaserLineOptions vertical = options;
    vertical.orientation = LineOrientation::kVertical;
    vertical.roi = {options.roi.v0_px, options.roi.u0_px, options.roi.height_px, options.roi.width_px};
    return ExtractLaserLineReference(turned, albedo.empty() ? albedo : albedo.Transposed(), format, vertical);
  }
  const SiteLayout layout = LayoutOf(picture, format);
  const RowRange rows = RowsOf(picture, options.roi);
  const SiteRange sites = SitesOf(picture, layout, options.roi);
  const int half = std::max(1, options.window_half_width_px / layout.spacing_px);
  std::vector<std::optional<LineSample>> found(picture.height);
  for (int v = rows.begin; v < rows.end; ++v)
    if (!(layout.bayer && v % 2))
      found[v] = ReferenceRow(SitesOfRow(picture, v, layout, sites), AlbedoOfRow(albedo, v, layout, sites), sites.begin,
                              layout, options, half);
  SmoothAlongLine(found, rows, layout.bayer ? 2 : 1, options);
  return CollectRows(found, rows, layout, options);
}

}  // namespace colorscan::core
