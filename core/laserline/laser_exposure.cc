#include "core/laserline/laser_exposure.h"

#include <algorithm>
#include <map>

#include "core/common/errors.h"
#include "core/laserline/line_rows.h"
#include "core/laserline/site_scan.h"

namespace colorscan::core {

std::string LaserExposureOptions::Validate() const {
  if (!(target_peak_dn >= 1 && target_peak_dn <= 254)) return "target_peak_dn must be from 1 to 254";
  if (!(percentile >= 0 && percentile <= 1)) return "percentile must be from 0 to 1";
  if (!(black_level_dn >= 0 && black_level_dn <= 100)) return "black_level_dn must be from 0 to 100";
  if (!(min_line_dn > 0)) return "min_line_dn must be above 0";
  if (!(saturated_cut > 0 && saturated_cut < 1)) return "saturated_cut must be above 0 and below 1";
  if (!(min_exposure_us > 0 && min_exposure_us < max_exposure_us)) return "min_exposure_us must be above 0 and below max_exposure_us";
  return {};
}

std::optional<double> LaserExposureForLine(const Image8& picture, PixelFormat format, double exposure_us,
                                           const LaserExposureOptions& options) {
  if (const std::string problem = options.Validate(); !problem.empty())
    throw InputError("laser exposure options: " + problem);
  if (!(exposure_us > 0)) throw InputError("the laser picture's exposure must be above 0 us");
  const SiteLayout layout = LayoutOf(picture, format);
  const int sites = picture.width / layout.spacing_px;
  std::vector<double> peaks;
  std::vector<std::uint8_t> row_values(sites);
  for (int v = 0; v < picture.height; v += layout.bayer ? 2 : 1) {
    const std::uint8_t* row = picture.row(v);
    const std::uint8_t peak = MaxSite(row, layout.stride_bytes, 0, sites);
    // The row's median site as its background: a line covers only a few sites.
    for (int i = 0; i < sites; ++i) row_values[i] = row[std::size_t(i) * layout.stride_bytes];
    std::nth_element(row_values.begin(), row_values.begin() + sites / 2, row_values.end());
    if (peak - row_values[sites / 2] >= options.min_line_dn) peaks.push_back(peak);
  }
  if (peaks.empty()) return std::nullopt;
  const std::size_t k = std::min(peaks.size() - 1, std::size_t(options.percentile * (peaks.size() - 1) + 0.5));
  std::nth_element(peaks.begin(), peaks.begin() + k, peaks.end());
  const double peak_above_black = std::max(1.0, peaks[k] - options.black_level_dn);
  double next = exposure_us * options.target_peak_dn / peak_above_black;
  if (peaks[k] >= 255) next = std::min(next, options.saturated_cut * exposure_us);  // clipped: only "less" is known
  return std::clamp(next, options.min_exposure_us, options.max_exposure_us);
}

double NextLaserExposureUs(const Image8& picture, PixelFormat format, double exposure_us,
                           const LaserExposureOptions& options) {
  const std::optional<double> next = LaserExposureForLine(picture, format, exposure_us, options);
  // Nothing seen: try more light.
  return next ? *next : std::clamp(2 * exposure_us, options.min_exposure_us, options.max_exposure_us);
}

std::vector<LineSample> MergeExposures(const std::vector<std::vector<LineSample>>& per_exposure,
                                       const std::vector<double>& exposures_us) {
  if (per_exposure.size() != exposures_us.size())
    throw InputError("merging exposures: " + std::to_string(per_exposure.size()) + " lines but " +
                     std::to_string(exposures_us.size()) + " exposures");
  std::map<int, std::pair<LineSample, double>> best;  // row -> sample, its exposure
  for (std::size_t e = 0; e < per_exposure.size(); ++e)
    for (const LineSample& s : per_exposure[e]) {
      if (s.saturated) continue;
      auto [it, inserted] = best.try_emplace(s.row, s, exposures_us[e]);
      const auto& [kept, kept_exposure] = it->second;
      if (!inserted && (s.peak_dn > kept.peak_dn || (s.peak_dn == kept.peak_dn && exposures_us[e] > kept_exposure)))
        it->second = {s, exposures_us[e]};
    }
  std::vector<LineSample> merged;
  merged.reserve(best.size());
  for (const auto& [row, kept] : best) merged.push_back(kept.first);
  return merged;
}

}  // namespace colorscan::core

namespace colorscan::core {

ExposureMode ExposureModeFromName(const std::string& name) {
  if (name == "fixed") return ExposureMode::kFixed;
  if (name == "auto") return ExposureMode::kAuto;
  if (name == "multi") return ExposureMode::kMulti;
  throw InputError("laser exposure \"" + name + "\" is unknown (expected fixed, auto or multi)");
}

std::string LaserExposurePlan::Validate() const {
  if (std::string problem = control.Validate(); !problem.empty()) return problem;
  if (mode != ExposureMode::kFixed && mode != ExposureMode::kAuto && mode != ExposureMode::kMulti)
    return "mode is unknown";
  if (multi_factors.empty() || multi_factors.size() > 8) return "multi_factors must hold 1 to 8 factors";
  for (double f : multi_factors)
    if (!(f > 0 && f <= 1000)) return "multi_factors must each be above 0 and at most 1000";
  if (!(max_factor >= 1)) return "max_factor must be 1 or more";
  if (!(retake_ratio > 1)) return "retake_ratio must be above 1";
  return {};
}

}  // namespace colorscan::core
