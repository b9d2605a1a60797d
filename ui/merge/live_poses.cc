#include "ui/merge/live_poses.h"

#include <chrono>

#include <QMetaObject>

#include "core/registration/frame_registration.h"

namespace colorscan::ui {

LivePoseRelay::LivePoseRelay(QObject* receiver, std::function<void(const SharedLivePoses&)> deliver)
    : receiver_(receiver), deliver_(std::move(deliver)) {}

void LivePoseRelay::Offer(const core::PoseEstimate& estimate) {
  const auto start = std::chrono::steady_clock::now();
  std::lock_guard guard(lock_);
  ++offered_;
  if (!objects_ && estimate.objects) objects_ = std::make_shared<const std::vector<core::PointCloud>>(*estimate.objects);
  auto live = std::make_shared<LivePoses>();
  live->objects = objects_;
  live->model_from_frame = estimate.model_from_frame;
  live->placed = estimate.placed;
  live->stage = QString::fromStdString(estimate.stage);
  latest_ = std::move(live);
  if (!posted_) {  // else the delivery already queued takes this estimate
    posted_ = true;
    QMetaObject::invokeMethod(
        receiver_, [self = weak_from_this()] { if (const auto relay = self.lock()) relay->Deliver(); }, Qt::QueuedConnection);
  }
  seconds_offering_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

double LivePoseRelay::seconds_offering() const {
  std::lock_guard guard(lock_);
  return seconds_offering_;
}

int LivePoseRelay::offered() const {
  std::lock_guard guard(lock_);
  return offered_;
}

void LivePoseRelay::Deliver() {
  SharedLivePoses latest;
  {
    std::lock_guard guard(lock_);
    latest = std::move(latest_);
    posted_ = false;
  }
  if (latest) deliver_(latest);
}

}  // namespace colorscan::ui
