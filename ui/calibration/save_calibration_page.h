#pragma once
// The last page of both calibration wizards: where the calibration file goes. It is written
// atomically (core::WriteCalibration) by the calibration session on the rig thread; an
// existing file is replaced only when "Replace the existing file" is ticked (nothing is
// overwritten without asking, and no modal question blocks the window).

#include <QString>
#include <QWizardPage>

class QCheckBox;
class QLabel;
class QLineEdit;
class QPushButton;

namespace colorscan::ui {

class SaveCalibrationPage : public QWizardPage {
  Q_OBJECT

 public:
  // `which`: "camera" or "laser", as CalibrationSession::saved() names it, or "color" (ColorSession).
  SaveCalibrationPage(const QString& which, const QString& default_path, QWidget* parent = nullptr);

  void SetPath(const QString& path);
  QString path() const;
  void SetReplace(bool replace);
  // Asks for the save (saveRequested) unless the path is empty or the file exists and may not
  // be replaced; the reason is shown on the page then.
  void Save();
  QString status_text() const;
  bool isComplete() const override { return saved_; }

  // The session's answers.
  void OnSaved(const QString& which, const QString& path);
  void OnFailed(const QString& message);

 signals:
  void saveRequested(const QString& path);

 private:
  void ShowStatus(const QString& text, bool bad);

  QString which_;
  QLineEdit* path_ = nullptr;
  QCheckBox* replace_ = nullptr;
  QPushButton* save_ = nullptr;
  QLabel* status_ = nullptr;
  bool saved_ = false;
};

}  // namespace colorscan::ui
