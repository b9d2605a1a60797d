#include "ui/merge/merge_animation.h"

#include "app/merge/merge_job.h"
#include "ui/viewport/cloud_view.h"

namespace colorscan::ui {
namespace {

// A pacing of the drawing for the eye (each step also waits for the previous draw).
constexpr int kStepIntervalMs = 80;

}  // namespace

Eigen::Isometry3d PartWay(const Eigen::Isometry3d& from, const Eigen::Isometry3d& to, double t) {
  const Eigen::Quaterniond rotation = Eigen::Quaterniond(from.rotation()).slerp(t, Eigen::Quaterniond(to.rotation()));
  Eigen::Isometry3d part = Eigen::Isometry3d::Identity();
  part.linear() = rotation.toRotationMatrix();
  part.translation() = (1 - t) * from.translation() + t * to.translation();
  return part;
}

core::PointCloud PlaceFrames(const std::vector<core::PointCloud>& objects, const std::vector<Eigen::Isometry3d>& poses,
                             const QVector<int>& frames, std::vector<std::uint16_t>* frame_of_point) {
  core::PointCloud placed;
  frame_of_point->clear();
  for (std::size_t f = 0; f < objects.size(); ++f) {
    const core::PointCloud& object = objects[f];
    const Eigen::Isometry3f pose = f < poses.size() ? poses[f].cast<float>() : Eigen::Isometry3f::Identity();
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

void MergeAnimation::Follow(const SharedLivePoses& live, const QVector<int>& frames) {
  if (final_ || !live || !live->objects) return;  // a late estimate never undoes the result
  if (!objects_) estimates_followed_ = 0;         // a new merge
  ++estimates_followed_;
  MoveTo(live->objects, live->model_from_frame, live->placed, frames);
}

void MergeAnimation::Start(const SharedMergeResult& result, const QVector<int>& frames) {
  final_ = true;
  // The result's frames, kept alive by the result.
  std::shared_ptr<const std::vector<core::PointCloud>> objects(result, &result->registration.objects);
  MoveTo(std::move(objects), result->registration.model_from_frame, result->registration.registered, frames);
}

void MergeAnimation::MoveTo(std::shared_ptr<const std::vector<core::PointCloud>> objects,
                            std::vector<Eigen::Isometry3d> poses, const std::vector<bool>& placed,
                            const QVector<int>& frames) {
  for (std::size_t f = 0; f < poses.size(); ++f)
    if (f >= placed.size() || !placed[f]) poses[f] = Eigen::Isometry3d::Identity();
  const bool first = !objects_;
  objects_ = std::move(objects);
  frames_ = frames;
  // From where each frame is drawn now (where it was scanned, at the first estimate).
  if (first || shown_.size() != poses.size()) shown_.assign(poses.size(), Eigen::Isometry3d::Identity());
  if (first) steps_shown_ = 0;
  from_ = shown_;
  to_ = std::move(poses);
  step_in_move_ = first ? 0 : 1;  // step 0 of a later move would draw what is drawn
  if (first) ShowStep();
  if (!timer_.isActive()) timer_.start();
}

void MergeAnimation::Stop() {
  timer_.stop();
  objects_.reset();
  final_ = false;
  steps_shown_ = estimates_followed_ = 0;
  shown_.clear();
}

void MergeAnimation::ShowStep() {
  if (!objects_) return;
  const double t = double(step_in_move_) / kSteps;
  for (std::size_t f = 0; f < to_.size(); ++f) shown_[f] = PartWay(from_[f], to_[f], t);
  std::vector<std::uint16_t> frame_of_point;
  core::PointCloud placed = PlaceFrames(*objects_, shown_, frames_, &frame_of_point);
  // The camera is fitted once, to the frames as scanned; then it stays for the move.
  view_->Show(placed, ShowOptions{.fit_camera = steps_shown_ == 0, .frame_of_point = std::move(frame_of_point)});
  emit stepShown(steps_shown_++);
  if (++step_in_move_ <= kSteps) return;
  timer_.stop();  // at the latest estimate: wait for the next
  if (!final_) return;
  objects_.reset();
  final_ = false;
  emit finished();
}

}  // namespace colorscan::ui
