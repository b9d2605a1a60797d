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

#include "ui/merge/live_poses.h"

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
  // Frames (project indexes) whose automatic pose is not to be used: they are left for the
  // user to place by hand (app::MergeOptions::place_by_hand). The button "Place by hand"
  // toggles the selected frame.
  void SetPlaceByHand(const QVector<int>& frames);
  QVector<int> place_by_hand() const;
  // The last merge's result (null before one finished), and a frame placed by hand since
  // (`result` is that merge's result with the frame joined).
  SharedMergeResult last_result() const { return last_result_; }
  QVector<int> merged_frames() const { return merging_frames_; }
  void FramePlacedByHand(const SharedMergeResult& result, int merge_index);
  // The last merge's live pose relay (null before a merge): what the live view cost it.
  const LivePoseRelay* pose_relay() const { return pose_relay_.get(); }

  QListWidget* frame_list() const { return frames_; }
  QVector<int> checked_frames() const;
  QString status_text() const;
  QString error_text() const;
  bool merging() const { return merging_; }

 signals:
  // On the GUI thread: the registered frames (registration.objects, model_from_frame), the
  // frames' indexes in the project.
  void posesFound(const colorscan::ui::SharedMergeResult& result, const QVector<int>& frames);
  // On the GUI thread, while the registration runs: its latest pose estimate (at most one
  // queued at a time; estimates that came meanwhile are skipped).
  void livePoses(const colorscan::ui::SharedLivePoses& poses, const QVector<int>& frames);
  // "Align by hand" on a frame the last merge did not place (its index in the merge).
  void alignRequested(int merge_index);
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
  void TogglePlaceByHand();
  int SelectedUnplaced() const;  // the selected frame's merge index when the last merge left it unplaced, else -1

  QListWidget* frames_ = nullptr;
  QPushButton* merge_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QPushButton* by_hand_ = nullptr;
  QPushButton* align_ = nullptr;
  QCheckBox* replace_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* stage_ = nullptr;
  QLabel* error_ = nullptr;
  QLabel* status_ = nullptr;

  QString project_dir_;
  QVector<int> merging_frames_;  // project frame indexes, in the merge's order
  bool merging_ = false;
  std::unique_ptr<WorkerProgress> worker_progress_;
  std::shared_ptr<LivePoseRelay> pose_relay_;
  SharedMergeResult last_result_;
  QFutureWatcher<MergeOutcome> watcher_;
};

}  // namespace colorscan::ui

Q_DECLARE_METATYPE(colorscan::ui::SharedMergeResult)
Q_DECLARE_METATYPE(colorscan::ui::SharedLivePoses)
