#pragma once
// The scan panel: where the project goes, how many frames and how fine a sweep; start,
// pause, resume and cancel; a progress bar with the time left; and the list of frames (a
// thumbnail of each frame's color picture, its state, and a check box that shows or hides it
// in the 3D view).

#include <chrono>

#include <QWidget>

#include "ui/rig/rig_controller.h"

class QLabel;
class QLineEdit;
class QListWidget;
class QListWidgetItem;
class QProgressBar;
class QPushButton;
class QSpinBox;

namespace colorscan::ui {

class ScanPanel : public QWidget {
  Q_OBJECT

 public:
  ScanPanel(RigController* controller, QWidget* parent = nullptr);

  void SetProjectDir(const QString& dir);
  void SetFrames(int frames);
  void SetStepStride(int stride);
  // Starts a scan with the panel's settings (the Start button).
  void Start();
  void Cancel();
  void TogglePause();

  // The frames whose check box is on, by index.
  QVector<int> checked_frames() const;
  QListWidget* frame_list() const { return frames_; }
  QString status_text() const;
  QString time_left_text() const;
  bool scanning() const { return scanning_; }

  // Slots for the controller's signals.
  void OnState(const RigState& state);
  void OnProgress(const QString& stage, qulonglong done, qulonglong total);
  void OnPicture(const LivePicture& picture);
  void OnFrameScanned(int frame_index, const QString& project_dir, const QString& file,
                      qulonglong points);
  void OnFinished(const QString& project_dir, int frames_done, bool cancelled);
  void OnFailed(const QString& what, const QString& message);

 signals:
  void scanStarted(const QString& project_dir);
  // The check boxes of the frame list changed (or a frame was added).
  void framesToShowChanged(const QString& project_dir, const QVector<int>& frames);

 private:
  QListWidgetItem* ItemForFrame(int index);
  void UpdateButtons();

  RigController* controller_;
  QLineEdit* project_dir_ = nullptr;
  QSpinBox* frames_count_ = nullptr;
  QSpinBox* stride_ = nullptr;
  QPushButton* start_ = nullptr;
  QPushButton* pause_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* status_ = nullptr;
  QLabel* time_left_ = nullptr;
  QListWidget* frames_ = nullptr;

  bool rig_open_ = false;
  bool scanning_ = false;
  bool paused_ = false;
  QString scan_dir_;
  int total_frames_ = 1;
  int frames_done_ = 0;
  QImage last_color_picture_;
  std::chrono::steady_clock::time_point started_;
};

}  // namespace colorscan::ui
