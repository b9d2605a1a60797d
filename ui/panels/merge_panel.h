#pragma once
// The merge panel: the project's frames with a check box each (the checked ones are merged)
// and each frame's state as the merge goes (read, features, placed with its RMS, or not
// placed); Merge and Cancel; a progress bar, the stage, the current error. The merge
// (app::RunMerge) runs on a worker thread; posesFound() hands the frames and their poses to
// the viewport (frames moving into place), merged() the written model.

#include <memory>

#include <QFutureWatcher>
#include <QMetaType>
#include <QString>
#include <QVector>
#include <QWidget>

class QCheckBox;
class QLabel;
class QListWidget;
class QProgressBar;
class QPushButton;

namespace colorscan::app {
struct MergeResult;
}

namespace colorscan::ui {

using SharedMergeResult = std::shared_ptr<const app::MergeResult>;

// What the worker hands back at the end.
struct MergeOutcome {
  SharedMergeResult result;  // null on failure
  QString error;             // the failure's reason
};

class MergePanel : public QWidget {
  Q_OBJECT

 public:
  explicit MergePanel(QWidget* parent = nullptr);
  ~MergePanel() override;

  // Lists the frames of the project at `dir` (all checked); a bad project empties the list
  // and says why.
  void SetProject(const QString& dir);
  QString project_dir() const { return project_dir_; }
  // Merges the checked frames into PROJECT/model.ply. An existing model is replaced only when
  // "Replace the existing model" is ticked.
  void Merge();
  void Cancel();
  void SetReplace(bool replace);

  QListWidget* frame_list() const { return frames_; }
  QVector<int> checked_frames() const;
  QString status_text() const;
  QString error_text() const;
  bool merging() const { return merging_; }

 signals:
  // On the GUI thread: the registered frames (registration.objects, model_from_frame), the
  // frames' indexes in the project.
  void posesFound(const colorscan::ui::SharedMergeResult& result, const QVector<int>& frames);
  void merged(const QString& model_path);
  void mergeFinished(bool ok, bool cancelled);

 private:
  class WorkerProgress;
  void OnProgress(const QString& stage, qulonglong done, qulonglong total);
  void OnPosesFound(const SharedMergeResult& result);
  void OnFinished();
  void SetFrameState(int row, const QString& state, bool bad = false);
  void ShowStatus(const QString& text, bool bad);
  void UpdateButtons();

  QListWidget* frames_ = nullptr;
  QPushButton* merge_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QCheckBox* replace_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* stage_ = nullptr;
  QLabel* error_ = nullptr;
  QLabel* status_ = nullptr;

  QString project_dir_;
  QVector<int> merging_frames_;  // project frame indexes, in the merge's order
  bool merging_ = false;
  std::unique_ptr<WorkerProgress> worker_progress_;
  QFutureWatcher<MergeOutcome> watcher_;
};

}  // namespace colorscan::ui

Q_DECLARE_METATYPE(colorscan::ui::SharedMergeResult)
