#pragma once
// The merge, watched in the 3D view: once the registration has found the frames' poses, each
// frame is drawn (in per-frame shading, which the main window chooses) moving in a few steps from where it was scanned (the rig's
// world frame) to where the registration placed it (model_from_frame): rotations slerped,
// translations lerped. Frames that were not placed stay where they were scanned.

#include <QObject>
#include <QTimer>
#include <QVector>

#include "ui/panels/merge_panel.h"

namespace colorscan::core {
struct PointCloud;
}

namespace colorscan::ui {

class CloudView;

class MergeAnimation : public QObject {
  Q_OBJECT

 public:
  static constexpr int kSteps = 12;  // drawings from the scanned place to the found one

  MergeAnimation(CloudView* view, QObject* parent = nullptr);

  // `frames`: the frames' indexes in the project (their colors in per-frame shading).
  void Start(const SharedMergeResult& result, const QVector<int>& frames);
  void Stop();
  bool running() const { return timer_.isActive(); }
  int steps_shown() const { return steps_shown_; }

 signals:
  void stepShown(int step);
  void finished();  // the last step is shown

 private:
  void ShowStep();

  CloudView* view_;
  QTimer timer_;
  SharedMergeResult result_;
  QVector<int> frames_;
  int steps_shown_ = 0;
};

// The registered frames' object points moved a share `t` (0..1) of the way to their found
// poses, as one cloud; *frame_of_point gets each point's project frame index.
core::PointCloud PlaceFrames(const app::MergeResult& result, const QVector<int>& frames, double t,
                             std::vector<std::uint16_t>* frame_of_point);

}  // namespace colorscan::ui
