#include "app/calibration/filter_shift.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "core/common/errors.h"

namespace colorscan::app {
namespace {

double MeanDn(const core::Image8& image) {
  double sum = 0;
  for (int v = 0; v < image.height; ++v) {
    const std::uint8_t* row = image.row(v);
    for (int u = 0; u < image.width * image.channels; ++u) sum += row[u];
  }
  return sum / (double(image.width) * image.height * image.channels);
}

// Puts the exposure back, closes nothing: the laser stays off, the filter goes back open.
class RestoreCamera {
 public:
  explicit RestoreCamera(hw::Rig& rig) : rig_(rig), exposure_us_(rig.camera->ExposureUs()) {}
  ~RestoreCamera() {
    try {
      rig_.camera->SetExposureUs(exposure_us_);
      rig_.filter->MoveTo(hw::Filter::Position::kOpen);
    } catch (...) {  // a lost device: the caller's next call reports it
    }
  }
  RestoreCamera(const RestoreCamera&) = delete;
  RestoreCamera& operator=(const RestoreCamera&) = delete;

 private:
  hw::Rig& rig_;
  double exposure_us_;
};

hw::Picture ClosedPicture(hw::Rig& rig, double exposure_us, std::chrono::milliseconds timeout) {
  rig.camera->SetExposureUs(exposure_us);
  return rig.camera->Grab(timeout);
}

}  // namespace

FilterShiftMeasurement MeasureFilterShift(hw::Rig& rig, const core::TwoPlaneTarget& target,
                                          const hw::Picture& open_picture, const core::PitDetection& open,
                                          const FilterShiftOptions& o) {
  if (o.min_pits < 3 || !(o.max_exposure_gain >= 1))
    throw core::InputError("filter shift options: min_pits at least 3, max_exposure_gain at least 1");
  RestoreCamera restore(rig);
  rig.laser->SetOn(false);
  rig.filter->MoveTo(hw::Filter::Position::kClosed);
  const double exposure_us = rig.camera->ExposureUs();
  // Closed pictures at raised exposures until they are as bright as the open one (the black
  // level makes the first ratio too small, so twice more), so the pits show as clearly.
  const double open_dn = MeanDn(open_picture.image);
  FilterShiftMeasurement m;
  hw::Picture closed = ClosedPicture(rig, exposure_us, o.grab_timeout);
  for (int round = 0; round < 3; ++round) {
    const double gain = m.exposure_gain * open_dn / std::max(0.25, MeanDn(closed.image));
    m.exposure_gain = std::clamp(gain, 1.0, o.max_exposure_gain);
    closed = ClosedPicture(rig, exposure_us * m.exposure_gain, o.grab_timeout);
  }
  const core::PitDetection pits = core::DetectTwoPlaneTarget(closed.image, closed.format, target, o.detection);
  if (!pits.accepted)
    throw core::RuntimeError("filter shift: the target's pits are not found through the closed filter (" + pits.reason +
                             "); give the target more light");

  std::map<std::tuple<int, int, int>, Eigen::Vector2d> open_pits;
  for (const auto& p : open.pits) open_pits[{int(p.plane), p.row, p.column}] = p.pixel;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero(), sum_sq = Eigen::Vector2d::Zero();
  for (const auto& p : pits.pits) {
    const auto it = open_pits.find({int(p.plane), p.row, p.column});
    if (it == open_pits.end()) continue;
    const Eigen::Vector2d d = p.pixel - it->second;
    sum += d, sum_sq += d.cwiseProduct(d), ++m.pits;
  }
  if (m.pits < o.min_pits)
    throw core::RuntimeError("filter shift: only " + std::to_string(m.pits) + " pits were found both with the filter open and closed (" +
                             std::to_string(o.min_pits) + " needed); keep the target still between the pictures");
  m.shift_px = sum / m.pits;
  const Eigen::Vector2d variance = (sum_sq / m.pits - m.shift_px.cwiseProduct(m.shift_px)).cwiseMax(0.0);
  m.standard_error_px = (variance / std::max(1, m.pits - 1)).cwiseSqrt();
  return m;
}

}  // namespace colorscan::app
