#pragma once
// The calibration check (docs/calibration.md, "Checking a calibration"): the rig scans a known
// artifact (a sphere bar or a flat plate) in a few positions and reports the acceptance figures
// of VDI/VDE 2634 part 2 (core/evaluation/vdi2634.h) against the rig's acceptance limits (its
// datasheet's maximum permissible errors, hw::Rig::check_limits), or the artifact file's where
// the rig states none. The CLI (`colorscan-cli check`) and the GUI's check wizard drive this engine.

#include <optional>
#include <string>
#include <vector>

#include "app/scan/scan_session.h"
#include "core/calibration/calibration.h"
#include "core/common/progress.h"
#include "core/evaluation/artifact.h"
#include "core/evaluation/vdi2634.h"
#include "hardware/rig.h"

namespace colorscan::app {

struct ArtifactCheckOptions {
  // The guideline asks for several positions of the artifact in the measuring volume: the rig
  // places it for frames 0, 1, ... (the simulator turns it by about 47 degrees each time; an
  // operator turns a real one between frames).
  int positions = 3;
  FrameScanOptions frame;
  core::CheckFitOptions fit;
};

// One of the guideline's figures, over all positions: the largest PF, and the PS, SD or F of
// the largest magnitude (with its sign).
struct CheckFigure {
  std::string symbol;  // "PF", "PS", "SD", "F"
  std::string name;    // "probing error form", ...
  double value_mm = 0;
  std::optional<double> mpe_mm;  // the rig's limit, else the artifact file's, when one is stated
  std::string limit_source;      // "rig NAME" or "artifact NAME"; empty without a limit
  bool Passed() const { return !mpe_mm || std::abs(value_mm) <= *mpe_mm; }
};

struct ArtifactCheckReport {
  core::CheckArtifact artifact;
  std::string rig_name;
  core::ArtifactMpe rig_limits;  // the rig's acceptance limits (they come before the artifact's)
  std::vector<core::SphereBarFigures> sphere_bar;  // one per position scanned
  std::vector<core::PlateFigures> plate;
  std::vector<CheckFigure> figures;
  double outlier_share = 0;  // of the fits (CheckFitOptions)
  bool cancelled = false;
  bool Passed() const;
};

// The artifact a simulated rig scans (its built-in object sphere-bar or flat-plate), by its
// nominal definition; empty for a real rig or another object.
std::optional<core::CheckArtifact> BuiltinArtifactOfRig(const hw::Rig& rig);

// Scans the artifact in options.positions positions and measures each. Throws
// core::RuntimeError when a sphere or the plate is not found in a scan; when cancelled,
// returns the positions measured so far with `cancelled` set. The laser is off on every way out.
ArtifactCheckReport RunArtifactCheck(hw::Rig& rig, const core::Calibration& calibration,
                                     const core::CheckArtifact& artifact, const ArtifactCheckOptions& options,
                                     core::Progress& progress);

// The figures over the positions measured (fills report.figures).
void SummarizeCheck(ArtifactCheckReport& report);

// The printed report: every position's measurements, then the figures with pass/fail.
std::string CheckReportText(const ArtifactCheckReport& report);
// The report as JSON (docs/calibration.md): artifact, positions, figures, passed.
std::string CheckReportJson(const ArtifactCheckReport& report);

}  // namespace colorscan::app
