#pragma once
// The camera calibration wizard (QWizard) on app::CameraWizard's engine, which runs in the
// rig thread through CalibrationSession; these pages only show and ask:
//   1. Views: place the target, Capture; the detection is drawn over the picture with the
//      coverage map of the accepted views; Accept, or Retake (a refused view cannot be
//      accepted: its reason is shown and named). "Compute" when enough views are in.
//   2. Result: the figures, the per-view error chart with bad views named in red; a bad view
//      is retaken by choosing it and "Retake selected view" (back to page 1).
//   3. Save (SaveCalibrationPage). The laser wizard goes on from the saved calibration.
// Non-modal: the main window keeps running while it is open.

#include <QString>
#include <QWizard>

namespace colorscan::ui {

class CalibrationSession;
class SaveCalibrationPage;

struct CameraWizardSettings {
  int min_views = 6;     // views needed before Compute (>= 1)
  bool simulated = false;  // the session places the target; offer a bad placement to try
  QString default_path;
};

class CameraCalibrationWizard : public QWizard {
  Q_OBJECT

 public:
  enum PageId { kViewsPage, kResultPage, kSavePage };
  CameraCalibrationWizard(CalibrationSession* session, const CameraWizardSettings& settings, QWidget* parent = nullptr);

  SaveCalibrationPage* save_page() const { return save_page_; }

 private:
  SaveCalibrationPage* save_page_ = nullptr;
};

}  // namespace colorscan::ui
