#pragma once
// The merge, watched in the 3D view: each frame is drawn (in per-frame shading, which the main
// window chooses) where the merge currently puts it. While the registration runs it reports
// its pose estimates (after the pairs' initial alignment, after each pose-graph step:
// LivePoses); the view follows them, moving every frame in a few steps from where it is drawn
// to where the latest estimate puts it (rotations slerped, translations lerped). The final
// poses (the merge's result) are followed the same way and end the animation. Frames not
// placed stay where they were scanned (the rig's world frame).

#include <memory>
#include <vector>

#include <Eigen/Geometry>
#include <QObject>
#include <QTimer>
#include <QVector>

#include "ui/merge/live_poses.h"
#include "ui/panels/merge_panel.h"

namespace colorscan::ui {

class CloudView;

class MergeAnimation : public QObject {
  Q_OBJECT

 public:
  static constexpr int kSteps = 12;  // drawings from one pose estimate to the next

  MergeAnimation(CloudView* view, QObject* parent = nullptr);

  // `frames`: the frames' indexes in the project (their colors in per-frame shading).
  // Follows a pose estimate of the running merge.
  void Follow(const SharedLivePoses& live, const QVector<int>& frames);
  // Follows the merge's final poses; finished() once they are drawn.
  void Start(const SharedMergeResult& result, const QVector<int>& frames);
  void Stop();
  bool running() const { return timer_.isActive(); }
  bool watching() const { return objects_ != nullptr; }  // a merge's frames are drawn, its final poses not yet
  int steps_shown() const { return steps_shown_; }
  int estimates_followed() const { return estimates_followed_; }
  // The poses last drawn, one per frame of the merge.
  const std::vector<Eigen::Isometry3d>& shown_poses() const { return shown_; }

 signals:
  void stepShown(int step);  // counts every drawing since the merge's first estimate
  void finished();           // the final poses are drawn

 private:
  void MoveTo(std::shared_ptr<const std::vector<core::PointCloud>> objects, std::vector<Eigen::Isometry3d> poses,
              const std::vector<bool>& placed, const QVector<int>& frames);
  void ShowStep();

  CloudView* view_;
  QTimer timer_;
  std::shared_ptr<const std::vector<core::PointCloud>> objects_;
  QVector<int> frames_;
  std::vector<Eigen::Isometry3d> from_, to_, shown_;
  int step_in_move_ = 0;
  int steps_shown_ = 0;
  int estimates_followed_ = 0;
  bool final_ = false;
};

// The frames' points moved by their poses (identity where a pose is missing), as one cloud;
// *frame_of_point gets each point's project frame index (frames[f], or f beyond `frames`).
core::PointCloud PlaceFrames(const std::vector<core::PointCloud>& objects, const std::vector<Eigen::Isometry3d>& poses,
                             const QVector<int>& frames, std::vector<std::uint16_t>* frame_of_point);

// The pose a share t (0..1) of the way from `from` to `to`.
Eigen::Isometry3d PartWay(const Eigen::Isometry3d& from, const Eigen::Isometry3d& to, double t);

}  // namespace colorscan::ui
