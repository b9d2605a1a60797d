#pragma once
// The color chart wizard's engine (app/calibration/color_wizard.h) driven from the rig thread,
// for the GUI's colour wizard: pictures, file reads, detection and fit run here, in the
// RigController's thread, and come back as queued signals. On a simulated rig the session
// stands in for the engineer's hands, as `calibrate color --rig sim` does: the simulator holds
// the chart in view for the capture (or, when asked, partly out of view, to see a refused
// capture and retake it). The saved calibration becomes the rig's: the next scans use it.

#include <memory>

#include <QColor>
#include <QImage>
#include <QMetaType>
#include <QObject>
#include <QPolygonF>
#include <QString>
#include <QVector>

namespace colorscan::app {
class ColorWizard;
struct ColorCapture;
}  // namespace colorscan::app

namespace colorscan::ui {

class RigController;

// One patch's line in the review: its colors and its error before and after the chart.
struct ColorPatchRow {
  QString name;
  QColor reference, corrected;  // 8-bit sRGB (corrected clamped for showing)
  double before_rms = 0;        // through the calibration's color response as it was
  double after_rms = 0;         // through the fitted one
};

// One capture, as the colour page shows it.
struct ColorReview {
  QString source;                      // "camera picture N" or the photograph's path
  QImage picture;                      // RGB888
  bool accepted = false;
  QString reason;                      // when refused: why
  QVector<QPolygonF> patch_outlines_px;  // every patch (chart order) as found; empty when not found
  QVector<bool> patch_measured;          // per patch
  QVector<ColorPatchRow> patches;        // the patches measured (accepted captures)
  double rms_before = 0, rms_after = 0;  // over them, 8-bit sRGB
  QString report;                        // the CLI's table (app::ColorCalibrationReport)
};

class ColorSession : public QObject {
  Q_OBJECT

 public:
  // `controller` must live in the thread this session is moved to.
  explicit ColorSession(RigController* controller, QObject* parent = nullptr);
  ~ColorSession() override;

 public slots:
  // A new wizard on the rig's current calibration and the 24-patch chart.
  void Start();
  // One picture through the rig's camera; `sim_partly_out_of_view` holds the simulated chart
  // partly out of the picture instead of in view.
  void Capture(bool sim_partly_out_of_view);
  // A photograph of the chart (PNG or JPEG).
  void Load(const QString& path);
  void Retake();
  // Accepts the capture, writes the calibration atomically to `path`, makes it the rig's.
  void AcceptAndSave(const QString& path);
  void Finish();

 signals:
  void captured(const colorscan::ui::ColorReview& review);
  void retaken();
  // `which` is "color", as SaveCalibrationPage names it.
  void saved(const QString& which, const QString& path);
  // `what` is the step that failed ("Capture", "Save", ...), `message` the reason.
  void failed(const QString& what, const QString& message);

 private:
  template <typename F>
  void Try(const QString& what, F&& work);
  app::ColorWizard& Wizard();

  RigController* controller_;
  std::unique_ptr<app::ColorWizard> wizard_;
};

// What the page shows of an engine's capture (exposed for tests).
ColorReview ToColorReview(const app::ColorCapture& capture, const app::ColorWizard& wizard);

}  // namespace colorscan::ui

Q_DECLARE_METATYPE(colorscan::ui::ColorReview)
