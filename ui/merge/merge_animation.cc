#include "ui/merge/merge_animation.h"

#include <Eigen/Geometry>

#include "app/merge/merge_job.h"
#include "ui/viewport/cloud_view.h"

namespace colorscan::ui {
namespace {

// A pacing of the drawing for the eye (each step also waits for the previous draw).
constexpr int kStepIntervalMs = 80;

// The pose a share t of the way from the identity to `pose`.
Eigen::Isometry3f PartWay(const Eigen::Isometry3d& pose, double t) {
  const Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity().slerp(t, Eigen::Quaterniond(pose.rotation()));
  Eigen::Isometry3d part = Eigen::Isometry3d::Identity();
  part.linear() = rotation.toRotationMatrix();
  part.translation() = t * pose.translation();
  return part.cast<float>();
}

}  // namespace

core::PointCloud PlaceFrames(const app::MergeResult& result, const QVector<int>& frames, double t,
                             std::vector<std::uint16_t>* frame_of_point) {
  const auto& registration = result.registration;
  core::PointCloud placed;
  frame_of_point->clear();
  for (std::size_t f = 0; f < registration.objects.size(); ++f) {
    const core::PointCloud& object = registration.objects[f];
    const Eigen::Isometry3f pose =
        registration.registered[f] ? PartWay(registration.model_from_frame[f], t) : Eigen::Isometry3f::Identity();
    const auto frame = static_cast<std::uint16_t>(f < std::size_t(frames.size()) ? frames[int(f)] : int(f));
    for (std::size_t i = 0; i < object.size(); ++i) {
      placed.positions_mm.push_back(pose * object.positions_mm[i]);
      if (object.has_colors()) placed.colors.push_back(object.colors[i]);
      frame_of_point->push_back(frame);
    }
  }
  // Colors only when every frame had them (PointCloud's attributes are all or none).
  if (placed.colors.size() != placed.positions_mm.size()) placed.colors.clear();
  return placed;
}

MergeAnimation::MergeAnimation(CloudView* view, QObject* parent) : QObject(parent), view_(view) {
  timer_.setInterval(kStepIntervalMs);
  connect(&timer_, &QTimer::timeout, this, &MergeAnimation::ShowStep);
}

void MergeAnimation::Start(const SharedMergeResult& result, const QVector<int>& frames) {
  result_ = result;
  frames_ = frames;
  steps_shown_ = 0;
  ShowStep();
  timer_.start();
}

void MergeAnimation::Stop() {
  timer_.stop();
  result_.reset();
}

void MergeAnimation::ShowStep() {
  if (!result_) return;
  const double t = double(steps_shown_) / kSteps;
  std::vector<std::uint16_t> frame_of_point;
  core::PointCloud placed = PlaceFrames(*result_, frames_, t, &frame_of_point);
  // The camera is fitted once, to the frames as scanned; then it stays for the move.
  view_->Show(placed, ShowOptions{.fit_camera = steps_shown_ == 0, .frame_of_point = std::move(frame_of_point)});
  emit stepShown(steps_shown_);
  if (++steps_shown_ > kSteps) {
    Stop();
    emit finished();
  }
}

}  // namespace colorscan::ui
