#include "app/calibration/calibration_report.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace colorscan::app {
namespace {

std::string Format(const char* format, double a, double b = 0) {
  char buffer[128];
  std::snprintf(buffer, sizeof buffer, format, a, b);
  return buffer;
}

}  // namespace

std::string CameraCalibrationReport(const core::CameraCalibrationResult& r) {
  std::ostringstream out;
  const auto& c = r.camera;
  const auto& s = r.intrinsics_std;
  out << "camera calibration: " << r.message << "\n";
  const std::string start = r.initial_method.empty() ? "linear method (Eq. (4), reference view, no distortion)" : r.initial_method;
  out << "  " << start << ": RMS " << Format("%.3f px", r.linear_rms_px) << "\n";
  out << "  fx " << Format("%.2f +- %.2f px", c.fx_px, s[0]) << "   fy " << Format("%.2f +- %.2f px", c.fy_px, s[1]) << "\n";
  out << "  cx " << Format("%.2f +- %.2f px", c.cx_px, s[2]) << "   cy " << Format("%.2f +- %.2f px", c.cy_px, s[3]) << "\n";
  const char* names[5] = {"k1", "k2", "p1", "p2", "k3"};
  out << "  distortion";
  for (int i = 0; i < 5; ++i) out << "  " << names[i] << " " << Format("%.5f +- %.5f", c.distortion[i], s[4 + i]);
  out << "\n  reprojection RMS " << Format("%.4f px", r.rms_px) << ", image coverage "
      << Format("%.0f %%", 100 * r.coverage) << "\n";
  for (const auto& v : r.views) {
    double worst = 0;
    for (const auto& e : v.residuals_px) worst = std::max(worst, e.norm());
    out << "  " << v.name << ": RMS " << Format("%.4f px, worst point %.4f px", v.rms_px, worst)
        << (v.flagged ? "  <- BAD VIEW: retake it" : "") << "\n";
  }
  return out.str();
}

std::string LaserCalibrationReport(const core::LaserPlaneCalibrationResult& r) {
  std::ostringstream out;
  out << "laser calibration: " << r.message << "\n";
  if (r.laser.rotating) {
    const auto& m = *r.laser.rotating;
    out << "  rotating model: axis through (" << Format("%.2f, %.2f", m.axis_point_mm.x(), m.axis_point_mm.y())
        << Format(", %.2f) mm", m.axis_point_mm.z()) << ", " << Format("%.6f deg per step", m.step_deg) << ", RMS "
        << Format("%.4f mm", r.rotating_rms_mm) << "\n";
  }
  out << "  steps with a plane of their own (plane a b c d, TLS residual, points on A/B, plate lines used):\n";
  for (const auto& p : r.per_step)
    out << "    step " << p.step << ": " << Format("%.6f %.6f", p.plane[0], p.plane[1])
        << Format(" %.6f %.4f mm", p.plane[2], p.plane[3]) << ", RMS " << Format("%.4f mm", p.rms_mm) << ", "
        << p.points_a << "/" << p.points_b << ", " << p.lines << " lines" << (p.crosses_both ? ", crosses both" : "")
        << "\n";
  return out.str();
}

std::string FilterShiftReport(const core::Calibration& c) {
  std::ostringstream out;
  out << "  filter glass shift of the laser pictures: "
      << Format("(%.3f, %.3f) px", c.filter_shift_px.x(), c.filter_shift_px.y()) << " (undone in triangulation)\n";
  if (c.laser.rotating && c.laser.rotating->microsteps_per_full_step > 0) {
    double largest_deg = 0;
    for (int k = 0; k < 4 * c.laser.rotating->microsteps_per_full_step; ++k)
      largest_deg = std::max(largest_deg, std::abs(c.laser.rotating->AngleDegAtStep(k) - k * c.laser.rotating->step_deg));
    out << "  microstep correction of the rotating model: largest " << Format("%.4f deg", largest_deg) << " over "
        << c.laser.rotating->microsteps_per_full_step << " microsteps per full step\n";
  }
  return out.str();
}

}  // namespace colorscan::app
