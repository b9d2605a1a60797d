#pragma once
// The color chart wizard (QWizard, Calibrate > Color) on app::ColorWizard's engine, run in the
// rig thread through ColorSession, for every rig:
//   1. Chart: capture the 24-patch chart from the camera, or load a photograph of it; the
//      picture with the found patches drawn over it, each patch's error before and after the
//      correction; Retake, or Accept (the commit: the capture is kept).
//   2. Save (SaveCalibrationPage): the rig's calibration with the chart's white balance and
//      color matrix, made the rig's (the next scans' colors go through it).

#include <QString>
#include <QWizard>

namespace colorscan::ui {

class ColorSession;
class SaveCalibrationPage;

struct ColorWizardSettings {
  bool simulated = false;  // shows the simulator's "hold the chart partly out of view"
  QString default_path;
};

class ColorCalibrationWizard : public QWizard {
  Q_OBJECT

 public:
  enum PageId { kChartPage, kSavePage };
  ColorCalibrationWizard(ColorSession* session, const ColorWizardSettings& settings, QWidget* parent = nullptr);

  SaveCalibrationPage* save_page() const { return save_page_; }

 private:
  SaveCalibrationPage* save_page_ = nullptr;
};

}  // namespace colorscan::ui
