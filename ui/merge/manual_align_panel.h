#pragma once
// Aligning by hand a frame the merge did not place (issue 7, item 4). The viewport shows the
// placed frames (the model) and, beside them, the frame to place, each frame in its own color.
// With the mode on, a click (no drag) on the frame and a click on the same surface point of the
// model make a pair (in either order); from three pairs on, the pose is solved (Kabsch) and
// each pair's residual listed, or what is wrong with the picks said. "Refine and join" refines
// the pose with ICP against the model, marks the frame placed in registration.json and fuses
// the model again, off the GUI thread (app/merge/manual_alignment.h).

#include <optional>
#include <vector>

#include <Eigen/Core>
#include <QFutureWatcher>
#include <QPointF>
#include <QString>
#include <QVector>
#include <QWidget>

#include "app/merge/manual_alignment.h"
#include "ui/panels/merge_panel.h"
#include "ui/viewport/click_detector.h"

class QLabel;
class QPushButton;
class QTableWidget;

namespace colorscan::ui {

class CloudView;
class SceneOverlay;
class VtkViewport;

// What the worker hands back: the result with the frame joined, or why not.
struct JoinOutcome {
  SharedMergeResult result;
  QString error;
};

class ManualAlignPanel : public QWidget {
  Q_OBJECT

 public:
  // All three must outlive the panel.
  ManualAlignPanel(VtkViewport* viewport, CloudView* view, SceneOverlay* overlay, QWidget* parent = nullptr);
  ~ManualAlignPanel() override;

  // Starts the mode for frame `merge_index` of `result` (`frames`: the merge's project frame
  // indexes) and shows the scene.
  void Begin(const SharedMergeResult& result, int merge_index, const QVector<int>& frames);
  void End();
  bool active() const { return result_ != nullptr; }

  // A pick at `position` (viewport widget coordinates); false when no point is there.
  bool PickAt(QPointF position);
  // A pick of the shown point nearest to `shown_mm` (scene coordinates): what a click resolves to.
  bool PickNearest(const Eigen::Vector3f& shown_mm);
  void UndoPick();
  // Solves the pose from the pairs so far (shown with the residuals, or the message).
  void Solve();
  // Refines and joins the model in the background; joined() or failed() tells the end.
  void RefineAndJoin();

  // Where the frame to place is drawn: its own coordinates plus this (mm).
  Eigen::Vector3f frame_offset_mm() const { return offset_mm_; }
  int merge_index() const { return merge_index_; }
  const std::vector<app::PickedPair>& pairs() const { return pairs_; }
  const std::vector<double>& residuals_mm() const { return residuals_mm_; }
  QString message_text() const;
  bool busy() const { return watcher_.isRunning(); }

 signals:
  void joined(const colorscan::ui::SharedMergeResult& result, int merge_index);
  void failed(const QString& message);
  void ended();

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void ShowScene();
  void TakePick(std::size_t shown_index);
  void ShowPairs();
  void ShowMessage(const QString& text, bool bad);
  void OnJoined();

  VtkViewport* viewport_;
  CloudView* view_;
  SceneOverlay* overlay_;
  QLabel* message_ = nullptr;
  QTableWidget* table_ = nullptr;
  QPushButton* undo_ = nullptr;
  QPushButton* join_ = nullptr;
  QPushButton* cancel_ = nullptr;

  SharedMergeResult result_;
  int merge_index_ = -1;
  int project_frame_ = -1;
  QVector<int> frames_;
  Eigen::Vector3f offset_mm_ = Eigen::Vector3f::Zero();
  std::optional<Eigen::Vector3f> pending_frame_mm_, pending_model_mm_;  // half a pair (scene coordinates)
  std::vector<app::PickedPair> pairs_;
  std::vector<Eigen::Vector3f> shown_picks_mm_;  // the pairs' points as drawn, two by two
  std::vector<double> residuals_mm_;
  ClickDetector clicks_;  // clicks pick, drags turn the camera
  QFutureWatcher<JoinOutcome> watcher_;
};

}  // namespace colorscan::ui
