#include "app/scan/laser_exposure_control.h"

#include <algorithm>
#include <cmath>

#include "core/common/errors.h"

namespace colorscan::app {

LaserExposureControl::LaserExposureControl(hw::Rig& rig, const core::LaserExposurePlan& plan)
    : rig_(rig), plan_(plan), start_us_(rig.camera->ExposureUs()), base_us_(start_us_) {
  if (const std::string problem = plan_.Validate(); !problem.empty())
    throw core::InputError("laser exposure: " + problem);
}

LaserExposureControl::~LaserExposureControl() {
  try {
    if (rig_.camera && rig_.camera->ExposureUs() != start_us_) rig_.camera->SetExposureUs(start_us_);
  } catch (...) {
    // A lost camera: it is opened again with its configured exposure.
  }
}

void LaserExposureControl::SetExposure(double exposure_us) {
  exposure_us = std::clamp(exposure_us, plan_.control.min_exposure_us, plan_.control.max_exposure_us);
  if (rig_.camera->ExposureUs() != exposure_us) rig_.camera->SetExposureUs(exposure_us);
}

std::optional<double> LaserExposureControl::NextBase(const hw::Picture& picture) const {
  // The exposure the picture was taken at (a reconnected camera may have started afresh).
  const double taken_us = picture.exposure_us > 0 ? picture.exposure_us : rig_.camera->ExposureUs();
  const std::optional<double> next = core::LaserExposureForLine(picture.image, picture.format, taken_us, plan_.control);
  if (!next) return std::nullopt;  // the laser misses the object: keep the exposure
  return std::clamp(*next, start_us_ / plan_.max_factor, start_us_ * plan_.max_factor);
}

hw::Picture LaserExposureControl::TakeAuto(const std::function<hw::Picture()>& grab) {
  SetExposure(base_us_);
  hw::Picture picture = grab();
  const std::optional<double> next = NextBase(picture);
  if (!next) return picture;
  const double ratio = *next / base_us_;
  base_us_ = *next;
  if (ratio <= plan_.retake_ratio && ratio >= 1 / plan_.retake_ratio) return picture;
  SetExposure(base_us_);  // this step was badly exposed: taken again at once
  picture = grab();
  if (const std::optional<double> again = NextBase(picture)) base_us_ = *again;
  return picture;
}

hw::Picture LaserExposureControl::TakeStep(int step, const std::function<hw::Picture()>& grab,
                                           core::FramePipeline& pipeline) {
  if (plan_.mode != core::ExposureMode::kMulti) {
    hw::Picture picture = plan_.mode == core::ExposureMode::kAuto ? TakeAuto(grab) : grab();
    pipeline.AddLaserPicture(step, picture.image, picture.format);
    return picture;
  }
  // The base picture is the one whose factor is nearest 1: it steers the auto exposure.
  const auto& factors = plan_.multi_factors;
  const std::size_t base = std::min_element(factors.begin(), factors.end(), [](double a, double b) {
                             return std::abs(std::log(a)) < std::abs(std::log(b));
                           }) - factors.begin();
  std::vector<core::Image8> images;
  std::vector<double> exposures_us;
  hw::Picture base_picture;
  for (std::size_t i = 0; i < factors.size(); ++i) {
    SetExposure(base_us_ * factors[i]);
    hw::Picture picture = grab();
    exposures_us.push_back(picture.exposure_us > 0 ? picture.exposure_us : rig_.camera->ExposureUs());
    images.push_back(picture.image);
    if (i == base) base_picture = std::move(picture);
  }
  pipeline.AddLaserPictures(step, images, exposures_us, base_picture.format);
  // The factor's share taken out again: the base exposure is what the factor 1 would have been.
  if (const std::optional<double> next = NextBase(base_picture)) base_us_ = *next / factors[base];
  return base_picture;
}

}  // namespace colorscan::app
