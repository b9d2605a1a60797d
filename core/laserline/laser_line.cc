#include "core/laserline/laser_line.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "core/common/errors.h"
#include "core/laserline/line_rows.h"
#include "core/laserline/line_smoothing.h"
#include "core/laserline/site_scan.h"
#include "core/laserline/steger_ridge.h"

namespace colorscan::core {
namespace {

// The sub-pixel position (in sites, relative to the peak site) and the width (in sites) of the
// line, or nothing when the profile cannot be fitted.
struct Fit {
  double offset_sites = 0;
  double sigma_sites = 0;
  bool from_saturated = false;
};

// The sites of one row as the fits read them: as they are, or with the paint divided out
// (rule 10, laser_albedo.h): black + (value - black) * albedo(peak) / albedo(site), the laser's
// own profile scaled to the peak's height. Only the camera's black level is taken off before
// dividing: the ambient light the closed filter lets through is reflected by the same paint,
// so divided it becomes a flat background like the rest (the fits take it off as before).
struct RowSites {
  const std::uint8_t* row = nullptr;
  int stride = 1;
  const float* albedo = nullptr;  // per picture column of the row; null: no division
  int spacing_px = 1;
  float black = 0, peak_albedo = 0;

  float operator[](int i) const {
    const float value = float(row[std::size_t(i) * stride]);
    if (!albedo) return value;
    return black + (value - black) * (peak_albedo / albedo[std::size_t(i) * spacing_px]);
  }
  // Rule 10's condition on the sites [lo, hi] a fit reads: every albedo known and no site's
  // value scaled up by more than LaserAlbedo::kMaxGain.
  bool Divides(int lo, int hi) const {
    for (int i = lo; i <= hi; ++i)
      if (!(albedo[std::size_t(i) * spacing_px] * LaserAlbedo::kMaxGain >= peak_albedo)) return false;
    return true;
  }
  RowSites Raw() const { return {row, stride}; }
};

std::optional<Fit> CenterOfGravity(const RowSites& row, int peak, int half, float background) {
  double sum = 0, moment = 0;
  for (int i = -half; i <= half; ++i) {
    const double w = std::max(0.f, row[peak + i] - background);
    sum += w;
    moment += w * i;
  }
  if (sum <= 0) return std::nullopt;
  const double center = moment / sum;
  double second = 0;
  for (int i = -half; i <= half; ++i) {
    const double w = std::max(0.f, row[peak + i] - background);
    second += w * (i - center) * (i - center);
  }
  return Fit{center, std::sqrt(second / sum)};
}

// The log-parabola ("Gaussian") peak fit: ln of a Gaussian is a parabola, so the vertex of the
// parabola through (−1, ln a), (0, ln b), (1, ln c) is the exact centre of a sampled Gaussian,
// whatever its phase against the sites, and its curvature gives the width.
std::optional<Fit> GaussianFit(const RowSites& row, int peak, float background) {
  const float a = row[peak - 1] - background;
  const float b = row[peak] - background;
  const float c = row[peak + 1] - background;
  if (a <= 0 || c <= 0 || b <= 0) return std::nullopt;
  const double la = std::log(a), lb = std::log(b), lc = std::log(c);
  const double curvature = la - 2 * lb + lc;  // -1 / sigma^2
  if (!(curvature < 0)) return std::nullopt;
  return Fit{0.5 * (la - lc) / curvature, std::sqrt(-1.0 / curvature)};
}

// Rule 7's wide line: the centre of gravity over +-3 sigma, with the background just outside.
// Its wider window is divided by the albedo only where rule 10 holds for all of it.
std::optional<Fit> WideCenterOfGravity(const RowSites& sites, int peak, int begin, int end, int half, double sigma_sites) {
  const int wide = std::max(half, int(std::ceil(3 * sigma_sites)));
  if (peak - wide - 1 < begin || peak + wide + 1 >= end) return std::nullopt;
  const RowSites row = sites.albedo && !sites.Divides(peak - wide - 1, peak + wide + 1) ? sites.Raw() : sites;
  const float background = 0.5f * (row[peak - wide - 1] + row[peak + wide + 1]);
  return CenterOfGravity(row, peak, wide, background);
}

// Rules 2-6 (peak, background, height, second peak, saturation) of one row, which every
// method shares; nothing when the row has no clean line.
struct RowPeak {
  int peak = 0;
  float background = 0, height = 0;
  int saturated = 0;
  bool top_clipped = false;  // a saturated site among the peak and its two neighbours
};

std::optional<RowPeak> FindRowPeak(const std::uint8_t* row, int stride, int begin, int end,
                                   const LaserLineOptions& options, int half) {
  const std::uint8_t peak_value = MaxSite(row, stride, begin, end);
  const int peak = FirstSiteAtLeast(row, stride, begin, end, peak_value);
  const int lo = peak - half, hi = peak + half;
  if (lo - 1 < begin || hi + 1 >= end) return std::nullopt;
  const float background = 0.5f * (float(row[std::size_t(lo - 1) * stride]) + float(row[std::size_t(hi + 1) * stride]));
  const float height = float(peak_value) - background;
  if (height < options.min_peak_dn) return std::nullopt;
  const std::uint8_t second = std::max(MaxSite(row, stride, begin, lo - 1), MaxSite(row, stride, hi + 2, end));
  if (float(second) - background > options.max_second_peak_ratio * height) return std::nullopt;
  int saturated = 0;
  for (int i = lo; i <= hi; ++i) saturated += row[std::size_t(i) * stride] >= options.saturation_dn;
  if (saturated > options.max_saturated_samples) return std::nullopt;
  const bool top_clipped = std::max({row[std::size_t(peak - 1) * stride], row[std::size_t(peak) * stride],
                                     row[std::size_t(peak + 1) * stride]}) >= options.saturation_dn;
  return RowPeak{peak, background, height, saturated, top_clipped};
}

// The per-row methods' fit of rule 6 and 7, with rule 4's background taken from the sites as
// the fit reads them.
std::optional<Fit> FitRow(const RowSites& row, const RowPeak& p, int begin, int end, const LaserLineOptions& options,
                          int half) {
  // Divided sites need their own; raw ones have rule 4's already.
  const float background = row.albedo ? 0.5f * (row[p.peak - half - 1] + row[p.peak + half + 1]) : p.background;
  if (options.method != LineMethod::kGaussianFit || p.top_clipped) return CenterOfGravity(row, p.peak, half, background);
  std::optional<Fit> fit = GaussianFit(row, p.peak, background);
  if (fit && fit->sigma_sites > options.gaussian_max_width_sites)
    fit = WideCenterOfGravity(row, p.peak, begin, end, half, fit->sigma_sites);
  return fit;
}

// Rule 10: the row's sites with the paint divided out when it holds for the window and its two
// background sites, else as they are. The black level taken off is the camera's, or the
// background when that is lower (a picture whose dark picture was subtracted has none).
RowSites SitesForFit(const std::uint8_t* row, const SiteGrid& grid, const LaserAlbedo& albedo, int v, const RowPeak& p,
                     int half) {
  const int spacing = grid.layout.spacing_px;
  const RowSites raw{row, grid.layout.stride_bytes};
  const float* albedo_row = albedo.empty() ? nullptr : albedo.Row(v);
  if (!albedo_row || !(albedo_row[std::size_t(p.peak) * spacing] > 0)) return raw;
  const RowSites divided{row, grid.layout.stride_bytes, albedo_row, spacing, std::min(p.background, albedo.black_dn()),
                         albedo_row[std::size_t(p.peak) * spacing]};
  return divided.Divides(p.peak - half - 1, p.peak + half + 1) ? divided : raw;
}

std::optional<LineSample> FindInRow(const SiteGrid& grid, const LaserAlbedo& albedo, int v,
                                    const LaserLineOptions& options, int half) {
  const int stride = grid.layout.stride_bytes, begin = grid.sites.begin, end = grid.sites.end;
  const std::uint8_t* row = grid.picture->row(v);
  const std::optional<RowPeak> p = FindRowPeak(row, stride, begin, end, options, half);
  if (!p) return std::nullopt;
  std::optional<Fit> fit;
  if (options.method == LineMethod::kSteger) {
    if (const auto ridge = StegerRidge(grid, v / grid.row_step, p->peak, p->background, options.steger_sigma_sites))
      fit = Fit{ridge->offset_sites, ridge->sigma_sites};
  } else {
    fit = FitRow(SitesForFit(row, grid, albedo, v, *p, half), *p, begin, end, options, half);
  }
  if (!fit || fit->sigma_sites < options.min_width_sites) return std::nullopt;
  const double width_px = fit->sigma_sites * grid.layout.spacing_px;
  if (width_px < options.min_width_px || width_px > options.max_width_px) return std::nullopt;

  LineSample sample;
  sample.u_px = static_cast<float>((p->peak + fit->offset_sites) * grid.layout.spacing_px);
  sample.peak_dn = p->height;
  sample.width_px = static_cast<float>(width_px);
  sample.quality = static_cast<float>(LineQuality(p->height, p->saturated > 0, options));
  sample.saturated = p->saturated > 0;
  if (sample.quality < options.min_quality) return std::nullopt;
  return sample;
}

}  // namespace

std::string LaserLineOptions::Validate() const {
  if (window_half_width_px < 2 || window_half_width_px > 50) return "window_half_width_px must be from 2 to 50";
  if (!(min_peak_dn > 0 && min_peak_dn < 255)) return "min_peak_dn must be above 0 and below 255";
  if (!(max_second_peak_ratio >= 0 && max_second_peak_ratio <= 1)) return "max_second_peak_ratio must be from 0 to 1";
  if (saturation_dn < 1 || saturation_dn > 255) return "saturation_dn must be from 1 to 255";
  if (max_saturated_samples < 0) return "max_saturated_samples must be 0 or more";
  if (!(min_width_px > 0 && min_width_px < max_width_px)) return "min_width_px must be above 0 and below max_width_px";
  if (!(min_width_sites >= 0 && min_width_sites < gaussian_max_width_sites))
    return "min_width_sites must be 0 or more and below gaussian_max_width_sites";
  if (!(max_row_jump_px > 0)) return "max_row_jump_px must be above 0";
  if (along_line_half_px < 0 || along_line_half_px > 16) return "along_line_half_px must be from 0 to 16";
  if (!(min_quality >= 0 && min_quality <= 1)) return "min_quality must be from 0 to 1";
  if (method != LineMethod::kGaussianFit && method != LineMethod::kCenterOfGravity && method != LineMethod::kSteger)
    return "method is unknown";
  if (!(steger_sigma_sites >= 0.5 && steger_sigma_sites <= 5)) return "steger_sigma_sites must be from 0.5 to 5";
  if (orientation != LineOrientation::kVertical && orientation != LineOrientation::kHorizontal)
    return "orientation is unknown";
  if (roi.u0_px < 0 || roi.v0_px < 0 || roi.width_px < 0 || roi.height_px < 0)
    return "roi must have non-negative u0_px, v0_px, width_px and height_px";
  return {};
}

LineMethod LineMethodFromName(const std::string& name) {
  for (LineMethod m : {LineMethod::kGaussianFit, LineMethod::kCenterOfGravity, LineMethod::kSteger})
    if (name == LineMethodName(m)) return m;
  throw InputError("line method \"" + name + "\" is unknown (expected gaussian, cog or steger)");
}

const char* LineMethodName(LineMethod method) {
  switch (method) {
    case LineMethod::kGaussianFit: return "gaussian";
    case LineMethod::kCenterOfGravity: return "cog";
    case LineMethod::kSteger: return "steger";
  }
  return "unknown";
}

// A horizontal line's picture turned into a vertical line's: rows and columns swapped.
static Image8 Transposed(const Image8& picture) {
  Image8 out(picture.height, picture.width, picture.channels);
  const int c = picture.channels;
  for (int v = 0; v < picture.height; ++v)
    for (int u = 0; u < picture.width; ++u)
      for (int k = 0; k < c; ++k) out.row(u)[v * c + k] = picture.row(v)[u * c + k];
  return out;
}

std::vector<LineSample> ExtractLaserLine(const Image8& picture, PixelFormat format, const LaserLineOptions& options) {
  return ExtractLaserLine(picture, LaserAlbedo(), format, options);
}

std::vector<LineSample> ExtractLaserLine(const Image8& picture, const LaserAlbedo& albedo, PixelFormat format,
                                         const LaserLineOptions& options) {
  if (const std::string problem = options.Validate(); !problem.empty())
    throw InputError("laser line options: " + problem);
  if (!albedo.empty() && (albedo.width() != picture.width || albedo.height() != picture.height))
    throw InputError("the color picture's reflectance (" + std::to_string(albedo.width()) + "x" +
                     std::to_string(albedo.height()) + ") does not match the laser picture (" +
                     std::to_string(picture.width) + "x" + std::to_string(picture.height) + ")");
  if (options.orientation == LineOrientation::kHorizontal) {
    LaserLineOptions turned = options;
    turned.orientation = LineOrientation::kVertical;
    turned.roi = {options.roi.v0_px, options.roi.u0_px, options.roi.height_px, options.roi.width_px};
    return ExtractLaserLine(Transposed(picture), albedo.empty() ? albedo : albedo.Transposed(), format, turned);
  }
  const SiteLayout layout = LayoutOf(picture, format);
  const RowRange rows = RowsOf(picture, options.roi);
  const SiteRange sites = SitesOf(picture, layout, options.roi);
  const int half = std::max(1, options.window_half_width_px / layout.spacing_px);

  const int row_step = layout.bayer ? 2 : 1;
  const SiteGrid grid{&picture, layout, row_step, (rows.begin + row_step - 1) / row_step, (rows.end - 1) / row_step,
                      sites};
  std::vector<std::optional<LineSample>> found(picture.height);
  for (int v = rows.begin; v < rows.end; ++v) {
    if (layout.bayer && v % 2) continue;  // no red sites: from its neighbours below
    found[v] = FindInRow(grid, albedo, v, options, half);
  }
  SmoothAlongLine(found, rows, row_step, options);
  return CollectRows(found, rows, layout, options);
}

std::vector<LineSample> ExtractLaserLine(const Image8& picture, const Image8& laser_off, PixelFormat format,
                                         const LaserLineOptions& options) {
  return ExtractLaserLine(SubtractAmbient(picture, laser_off), format, options);
}

Image8 SubtractAmbient(const Image8& laser, const Image8& laser_off) {
  if (laser.width != laser_off.width || laser.height != laser_off.height || laser.channels != laser_off.channels)
    throw InputError("the laser-off picture (" + std::to_string(laser_off.width) + "x" +
                     std::to_string(laser_off.height) + ") does not match the laser picture (" +
                     std::to_string(laser.width) + "x" + std::to_string(laser.height) + ")");
  Image8 out(laser.width, laser.height, laser.channels);
  for (std::size_t i = 0; i < laser.pixels.size(); ++i)
    out.pixels[i] = laser.pixels[i] > laser_off.pixels[i] ? std::uint8_t(laser.pixels[i] - laser_off.pixels[i]) : 0;
  return out;
}

}  // namespace colorscan::core
