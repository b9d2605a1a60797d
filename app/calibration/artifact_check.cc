#include "app/calibration/artifact_check.h"

#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>

#include "hardware/sim/sim_world.h"

namespace colorscan::app {
namespace {

std::vector<Eigen::Vector3d> ScannedPoints(const core::OrganizedFrame& frame) {
  // Every valid point of the frame as triangulated: the check judges the measuring system, so
  // none of the frame geometry's outlier filtering is applied first.
  std::vector<Eigen::Vector3d> points;
  for (int step = frame.first_step(); step < frame.first_step() + frame.step_count(); ++step)
    for (int row = 0; row < frame.rows(); ++row)
      if (frame.at(step, row).valid) points.push_back(frame.at(step, row).x_in_world_mm.cast<double>());
  return points;
}

// The value of largest magnitude, keeping its sign.
double LargestMagnitude(const std::vector<double>& values) {
  double worst = 0;
  for (double v : values)
    if (std::abs(v) > std::abs(worst)) worst = v;
  return worst;
}

std::string Millimetres(double value_mm) {
  char text[32];
  std::snprintf(text, sizeof text, "%+.4f mm", value_mm);
  return text;
}

// The rig's limit for a figure, else the artifact file's, with where it came from.
CheckFigure Figure(const ArtifactCheckReport& r, std::string symbol, std::string name, double value_mm,
                   std::optional<double> core::ArtifactMpe::*limit) {
  CheckFigure figure{std::move(symbol), std::move(name), value_mm, r.rig_limits.*limit, ""};
  if (figure.mpe_mm) figure.limit_source = "rig " + r.rig_name;
  else if ((figure.mpe_mm = r.artifact.mpe.*limit)) figure.limit_source = "artifact " + r.artifact.name;
  return figure;
}

void SummarizeSphereBar(ArtifactCheckReport& r) {
  std::vector<double> form, size, spacing;
  for (const auto& position : r.sphere_bar) {
    for (const auto& s : position.spheres) form.push_back(s.form_error_mm), size.push_back(s.size_error_mm);
    spacing.push_back(position.spacing_error_mm);
  }
  double largest_form = 0;
  for (double v : form) largest_form = std::max(largest_form, v);
  using M = core::ArtifactMpe;
  r.figures.push_back(Figure(r, "PF", "probing error form", largest_form, &M::probing_form_mm));
  r.figures.push_back(Figure(r, "PS", "probing error size", LargestMagnitude(size), &M::probing_size_mm));
  r.figures.push_back(Figure(r, "SD", "sphere-spacing error", LargestMagnitude(spacing), &M::sphere_spacing_mm));
}

void SummarizePlate(ArtifactCheckReport& r) {
  std::vector<double> flatness;
  for (const auto& position : r.plate) flatness.push_back(position.flatness_error_mm);
  r.figures.push_back(Figure(r, "F", "flatness measurement error", LargestMagnitude(flatness), &core::ArtifactMpe::flatness_mm));
}

nlohmann::json SphereJson(const core::SphereFigures& s) {
  const Eigen::Vector3d& c = s.fit.center_mm;
  return {{"center_mm", {c.x(), c.y(), c.z()}}, {"diameter_mm", 2 * s.fit.radius_mm},
          {"calibrated_diameter_mm", s.calibrated_diameter_mm}, {"points_used", s.points_used},
          {"points_removed", s.points_removed}, {"rms_mm", s.rms_mm}, {"PF_mm", s.form_error_mm}, {"PS_mm", s.size_error_mm}};
}

}  // namespace

bool ArtifactCheckReport::Passed() const {
  if (cancelled || figures.empty()) return false;
  for (const auto& f : figures)
    if (!f.Passed()) return false;
  return true;
}

std::optional<core::CheckArtifact> BuiltinArtifactOfRig(const hw::Rig& rig) {
  if (!rig.simulation || !core::IsBuiltinCheckArtifact(rig.simulation->rig().object)) return std::nullopt;
  return core::CheckArtifactByName(rig.simulation->rig().object);
}

ArtifactCheckReport RunArtifactCheck(hw::Rig& rig, const core::Calibration& calibration,
                                     const core::CheckArtifact& artifact, const ArtifactCheckOptions& options,
                                     core::Progress& progress) {
  if (options.positions < 1 || options.positions > 20)
    throw core::InputError("check: positions must be from 1 to 20, not " + std::to_string(options.positions));
  if (!rig.positioner) throw core::InputError("rig " + rig.name + " has no object positioner");
  ArtifactCheckReport report;
  report.artifact = artifact;
  report.rig_name = rig.name;
  report.rig_limits = rig.check_limits;
  report.outlier_share = options.fit.outlier_share;
  for (int position = 0; position < options.positions; ++position) {
    progress.Report("check: position " + std::to_string(position + 1) + "/" + std::to_string(options.positions),
                    position, options.positions);
    rig.positioner->PlaceForFrame(position);
    bool cancelled = false;
    const core::OrganizedFrame frame = ScanFrame(rig, calibration, options.frame, progress, &cancelled);
    if (cancelled || progress.IsCancelRequested()) {
      report.cancelled = true;
      break;
    }
    const std::vector<Eigen::Vector3d> points = ScannedPoints(frame);
    if (artifact.type == core::CheckArtifact::Type::kSphereBar)
      report.sphere_bar.push_back(core::MeasureSphereBar(points, artifact, options.fit));
    else
      report.plate.push_back(core::MeasureFlatPlate(points, artifact, options.fit));
  }
  SummarizeCheck(report);
  return report;
}

void SummarizeCheck(ArtifactCheckReport& report) {
  report.figures.clear();
  if (!report.sphere_bar.empty()) SummarizeSphereBar(report);
  if (!report.plate.empty()) SummarizePlate(report);
}

std::string CheckReportText(const ArtifactCheckReport& r) {
  std::ostringstream out;
  out << "check on " << r.artifact.name << " (VDI/VDE 2634 part 2), " << r.sphere_bar.size() + r.plate.size()
      << " position(s)" << (r.cancelled ? ", cancelled" : "") << "\n";
  for (std::size_t i = 0; i < r.sphere_bar.size(); ++i) {
    const auto& p = r.sphere_bar[i];
    out << "  position " << i + 1 << ": distance " << p.distance_mm << " mm (SD " << Millimetres(p.spacing_error_mm)
        << ")\n";
    for (int s = 0; s < 2; ++s)
      out << "    sphere " << s + 1 << ": diameter " << 2 * p.spheres[s].fit.radius_mm << " mm, PF "
          << Millimetres(p.spheres[s].form_error_mm) << " (residual RMS " << p.spheres[s].rms_mm << " mm), PS " << Millimetres(p.spheres[s].size_error_mm) << ", "
          << p.spheres[s].points_used << " points (" << p.spheres[s].points_removed << " removed as 0.3 % outliers)\n";
  }
  for (std::size_t i = 0; i < r.plate.size(); ++i)
    out << "  position " << i + 1 << ": F " << Millimetres(r.plate[i].flatness_error_mm) << " (residual RMS "
        << r.plate[i].rms_mm << " mm), " << r.plate[i].points_used
        << " points (" << r.plate[i].points_removed << " removed as 0.3 % outliers)\n";
  for (const auto& f : r.figures) {
    out << "  " << f.symbol << " (" << f.name << "): " << Millimetres(f.value_mm);
    if (f.mpe_mm) out << "  limit " << *f.mpe_mm << " mm (" << f.limit_source << "): " << (f.Passed() ? "pass" : "FAIL");
    else out << "  no limit stated (the rig file's check_limits)";
    out << "\n";
  }
  out << "check: " << (r.Passed() ? "passed" : r.cancelled ? "cancelled" : "FAILED") << "\n";
  return out.str();
}

std::string CheckReportJson(const ArtifactCheckReport& r) {
  nlohmann::json positions = nlohmann::json::array();
  for (const auto& p : r.sphere_bar)
    positions.push_back({{"spheres", {SphereJson(p.spheres[0]), SphereJson(p.spheres[1])}},
                         {"distance_mm", p.distance_mm}, {"SD_mm", p.spacing_error_mm}});
  for (const auto& p : r.plate)
    positions.push_back({{"plane", {p.plane(0), p.plane(1), p.plane(2), p.plane(3)}},
                         {"points_used", p.points_used}, {"points_removed", p.points_removed},
                         {"rms_mm", p.rms_mm}, {"F_mm", p.flatness_error_mm}});
  nlohmann::json figures = nlohmann::json::object();
  for (const auto& f : r.figures) {
    figures[f.symbol] = {{"name", f.name}, {"value_mm", f.value_mm}, {"passed", f.Passed()}};
    if (f.mpe_mm) figures[f.symbol]["mpe_mm"] = *f.mpe_mm, figures[f.symbol]["limit_source"] = f.limit_source;
  }
  const nlohmann::json root{{"format", "colorscan-check"}, {"version", 1},
                            {"guideline", "VDI/VDE 2634 part 2"}, {"artifact", r.artifact.name},
                            {"outlier_share", r.outlier_share}, {"positions", positions},
                            {"figures", figures}, {"cancelled", r.cancelled}, {"passed", r.Passed()}};
  return root.dump(2) + "\n";
}

}  // namespace colorscan::app
