#pragma once
// The merge's pose estimates, from the registering thread to the GUI thread while the merge
// runs (core::FrameRegistrationOptions::on_poses). The registration may report a new estimate
// after every pose-graph step; the relay keeps only the latest and posts one delivery at a
// time, so the merge never waits for the GUI and the GUI draws at its own pace.

#include <functional>
#include <memory>
#include <mutex>
#include <vector>

#include <Eigen/Geometry>
#include <QObject>
#include <QString>

#include "core/geometry/point_cloud.h"

namespace colorscan::core {
struct PoseEstimate;
}

namespace colorscan::ui {

struct LivePoses {
  std::shared_ptr<const std::vector<core::PointCloud>> objects;  // the frames without the support
  std::vector<Eigen::Isometry3d> model_from_frame;                // identity for frames not placed
  std::vector<bool> placed;
  QString stage;
};
using SharedLivePoses = std::shared_ptr<const LivePoses>;

// Made with std::make_shared (a delivery still queued when the relay is gone is dropped).
class LivePoseRelay : public std::enable_shared_from_this<LivePoseRelay> {
 public:
  // `deliver` runs on `receiver`'s thread with the latest estimate.
  LivePoseRelay(QObject* receiver, std::function<void(const SharedLivePoses&)> deliver);

  // On the registering thread. The frames' points are copied once (they do not change while
  // the registration runs), the poses each time.
  void Offer(const core::PoseEstimate& estimate);
  int offered() const;
  // Time the registering thread spent in Offer (the whole cost of the live view to the merge).
  double seconds_offering() const;

 private:
  void Deliver();

  QObject* receiver_;
  std::function<void(const SharedLivePoses&)> deliver_;
  mutable std::mutex lock_;
  std::shared_ptr<const std::vector<core::PointCloud>> objects_;
  SharedLivePoses latest_;
  bool posted_ = false;
  int offered_ = 0;
  double seconds_offering_ = 0;
};

}  // namespace colorscan::ui
