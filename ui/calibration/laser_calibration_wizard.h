#pragma once
// The laser plane calibration wizard (QWizard) on app::LaserWizard's engine, run in the rig
// thread through CalibrationSession:
//   1. Sweep: the target stays where the camera wizard's first view saw it (the world
//      frame); the laser sweeps over it (progress, cancel), then the planes are fitted.
//   2. Result: the figures and the residual of each step's plane as a chart; Resweep.
//   3. Save (SaveCalibrationPage): camera and laser calibration in one file, made the rig's.
// It starts from the camera wizard's saved calibration (else the rig's current one).

#include <QString>
#include <QWizard>

namespace colorscan::ui {

class CalibrationSession;
class SaveCalibrationPage;

struct LaserWizardSettings {
  int step_stride = 1;  // every Nth step of the sweep (>= 1)
  QString default_path;
};

class LaserCalibrationWizard : public QWizard {
  Q_OBJECT

 public:
  enum PageId { kSweepPage, kResultPage, kSavePage };
  LaserCalibrationWizard(CalibrationSession* session, const LaserWizardSettings& settings, QWidget* parent = nullptr);

  SaveCalibrationPage* save_page() const { return save_page_; }

 private:
  SaveCalibrationPage* save_page_ = nullptr;
};

}  // namespace colorscan::ui
