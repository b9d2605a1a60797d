#pragma once
// The calibration check wizard (QWizard, Calibrate > Check calibration) on the app's check
// engine, run in the rig thread through CheckSession:
//   1. Scan: the artifact (sphere bar or flat plate), how many positions and which laser
//      steps; Run scans it (progress, cancel; the window stays responsive).
//   2. Result: the VDI/VDE 2634 part 2 figures (PF, PS, SD or F) with the artifact's limits
//      and pass/fail, and the full report (every position, the points used).

#include <QWizard>

namespace colorscan::ui {

class CheckSession;

class CheckCalibrationWizard : public QWizard {
  Q_OBJECT

 public:
  enum PageId { kScanPage, kResultPage };
  CheckCalibrationWizard(CheckSession* session, QWidget* parent = nullptr);
};

}  // namespace colorscan::ui
