#include "ui/merge/manual_align_panel.h"

#include <exception>
#include <limits>

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include "ui/calibration/calibration_charts.h"
#include "ui/merge/merge_animation.h"
#include "ui/viewport/cloud_view.h"
#include "ui/viewport/scene_overlay.h"
#include "ui/viewport/vtk_viewport.h"

namespace colorscan::ui {
namespace {

constexpr float kGapMm = 20.0f;       // between the model and the frame drawn beside it

QString Xyz(const Eigen::Vector3d& p) {
  return QStringLiteral("%1, %2, %3").arg(p.x(), 0, 'f', 1).arg(p.y(), 0, 'f', 1).arg(p.z(), 0, 'f', 1);
}

JoinOutcome JoinOnWorker(SharedMergeResult result, int merge_index, std::vector<app::PickedPair> pairs) {
  JoinOutcome outcome;
  try {
    auto joined = std::make_shared<app::MergeResult>(*result);
    const app::ManualPlacement placement = app::PlaceFrameByHand(*joined, merge_index, pairs);
    app::JoinModel(joined.get(), merge_index, placement);
    outcome.result = std::move(joined);
  } catch (const std::exception& error) {
    outcome.error = QString::fromStdString(error.what());
  }
  return outcome;
}

}  // namespace

ManualAlignPanel::ManualAlignPanel(VtkViewport* viewport, CloudView* view, SceneOverlay* overlay, QWidget* parent)
    : QWidget(parent), viewport_(viewport), view_(view), overlay_(overlay) {
  message_ = new QLabel(tr("Select a frame the merge did not place in the Merge panel and press \"Align by hand...\"."), this);
  message_->setObjectName(QStringLiteral("align_message"));
  message_->setWordWrap(true);
  table_ = new QTableWidget(0, 3, this);
  table_->setObjectName(QStringLiteral("align_pairs"));
  table_->setHorizontalHeaderLabels({tr("Frame (mm)"), tr("Model (mm)"), tr("Residual (mm)")});
  table_->setMinimumWidth(0);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  undo_ = new QPushButton(tr("Undo last pick"), this);
  undo_->setObjectName(QStringLiteral("align_undo"));
  join_ = new QPushButton(tr("Refine and join the model"), this);
  join_->setObjectName(QStringLiteral("align_join"));
  cancel_ = new QPushButton(tr("Leave"), this);
  cancel_->setObjectName(QStringLiteral("align_leave"));
  connect(undo_, &QPushButton::clicked, this, &ManualAlignPanel::UndoPick);
  connect(join_, &QPushButton::clicked, this, &ManualAlignPanel::RefineAndJoin);
  connect(cancel_, &QPushButton::clicked, this, &ManualAlignPanel::End);
  connect(&watcher_, &QFutureWatcher<JoinOutcome>::finished, this, &ManualAlignPanel::OnJoined);
  // Two rows, so the dock stays as narrow as the Merge panel (the viewport keeps its width).
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(undo_);
  buttons->addWidget(cancel_);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(message_);
  layout->addWidget(table_, 1);
  layout->addLayout(buttons);
  layout->addWidget(join_);
  viewport_->installEventFilter(this);
  setEnabled(false);
}

ManualAlignPanel::~ManualAlignPanel() { watcher_.waitForFinished(); }

void ManualAlignPanel::Begin(const SharedMergeResult& result, int merge_index, const QVector<int>& frames) {
  if (busy() || !result || merge_index < 0 || std::size_t(merge_index) >= result->registration.objects.size()) return;
  result_ = result;
  merge_index_ = merge_index;
  frames_ = frames;
  project_frame_ = merge_index < frames.size() ? frames[merge_index] : merge_index;
  pairs_.clear();
  shown_picks_mm_.clear();
  residuals_mm_.clear();
  pending_frame_mm_.reset(), pending_model_mm_.reset();
  setEnabled(true);
  viewport_->setCursor(Qt::CrossCursor);
  ShowScene();
  ShowPairs();
  ShowMessage(tr("Frame %1 is drawn to the right of the model. Click a point on it, then the same point on the model "
                 "(three pairs or more, spread around the part; drag to turn the view).").arg(project_frame_), false);
}

void ManualAlignPanel::End() {
  if (!active() || busy()) return;
  result_.reset();
  merge_index_ = -1;
  overlay_->SetMarkerPairs({});
  viewport_->setCursor(Qt::ArrowCursor);
  setEnabled(false);
  emit ended();
}

// The placed frames where the merge put them, the frame to place to their right.
void ManualAlignPanel::ShowScene() {
  const auto& registration = result_->registration;
  std::vector<Eigen::Isometry3d> poses = registration.model_from_frame;
  std::vector<core::PointCloud> objects(registration.objects.size());
  Eigen::AlignedBox3f model_box, frame_box;
  for (std::size_t f = 0; f < objects.size(); ++f) {
    if (!registration.registered[f] && int(f) != merge_index_) continue;  // other unplaced frames are left out
    objects[f] = registration.objects[f];
    const bool to_place = int(f) == merge_index_;
    const Eigen::Isometry3f pose = to_place ? Eigen::Isometry3f::Identity() : poses[f].cast<float>();
    for (const Eigen::Vector3f& p : objects[f].positions_mm) (to_place ? frame_box : model_box).extend(pose * p);
  }
  offset_mm_ = Eigen::Vector3f::Zero();
  if (!model_box.isEmpty() && !frame_box.isEmpty())
    offset_mm_.x() = model_box.max().x() + kGapMm - frame_box.min().x();
  poses[std::size_t(merge_index_)] = Eigen::Isometry3d(Eigen::Translation3d(offset_mm_.cast<double>()));
  std::vector<std::uint16_t> frame_of_point;
  core::PointCloud scene = PlaceFrames(objects, poses, frames_, &frame_of_point);
  view_->Show(scene, ShowOptions{.fit_camera = true, .frame_of_point = std::move(frame_of_point)});
}

bool ManualAlignPanel::PickAt(QPointF position) {
  if (!active() || busy()) return false;
  const std::optional<std::size_t> index = view_->PickPoint(position);
  if (index) TakePick(*index);
  return index.has_value();
}

bool ManualAlignPanel::PickNearest(const Eigen::Vector3f& shown_mm) {
  if (!active() || busy() || view_->point_count() == 0) return false;
  const auto& points = view_->cloud().positions_mm;
  std::size_t best = 0;
  float best_sq = std::numeric_limits<float>::max();
  for (std::size_t i = 0; i < points.size(); ++i)
    if (const float d = (points[i] - shown_mm).squaredNorm(); d < best_sq) best_sq = d, best = i;
  TakePick(best);
  return true;
}

void ManualAlignPanel::TakePick(std::size_t shown_index) {
  const Eigen::Vector3f shown = view_->cloud().positions_mm[shown_index];
  const auto& frame_of_point = view_->frame_of_point();
  const bool on_frame = shown_index < frame_of_point.size() && int(frame_of_point[shown_index]) == project_frame_;
  (on_frame ? pending_frame_mm_ : pending_model_mm_) = shown;
  if (pending_frame_mm_ && pending_model_mm_) {
    pairs_.push_back({(*pending_frame_mm_ - offset_mm_).cast<double>(), pending_model_mm_->cast<double>()});
    shown_picks_mm_.push_back(*pending_frame_mm_);
    shown_picks_mm_.push_back(*pending_model_mm_);
    pending_frame_mm_.reset(), pending_model_mm_.reset();
    if (pairs_.size() >= 3) return Solve();
    ShowPairs();
    return ShowMessage(tr("%1 pair(s); pick at least 3.").arg(pairs_.size()), false);
  }
  std::vector<Eigen::Vector3f> markers = shown_picks_mm_;
  markers.push_back(shown);  // the half pair, unjoined
  overlay_->SetMarkerPairs(markers);
  ShowMessage(on_frame ? tr("Now click the same point on the model.") : tr("Now click the same point on frame %1.").arg(project_frame_),
              false);
}

void ManualAlignPanel::UndoPick() {
  if (pending_frame_mm_ || pending_model_mm_) {
    pending_frame_mm_.reset(), pending_model_mm_.reset();
  } else if (!pairs_.empty()) {
    pairs_.pop_back();
    shown_picks_mm_.resize(shown_picks_mm_.size() - 2);
  }
  residuals_mm_.clear();
  ShowPairs();
  ShowMessage(tr("%1 pair(s).").arg(pairs_.size()), false);
}

void ManualAlignPanel::Solve() {
  residuals_mm_.clear();
  try {
    const app::PickedPose pose = app::SolvePickedPairs(pairs_);
    residuals_mm_ = pose.residual_mm;
    ShowPairs();
    ShowMessage(tr("%1 pairs fit with an RMS of %2 mm. Add pairs, or refine and join the model.")
                    .arg(pairs_.size()).arg(pose.rms_mm, 0, 'f', 2), false);
  } catch (const std::exception& error) {
    ShowPairs();
    ShowMessage(QString::fromStdString(error.what()), true);
  }
}

void ManualAlignPanel::RefineAndJoin() {
  if (!active() || busy()) return;
  try {
    app::SolvePickedPairs(pairs_);  // bad picks are said at once, before any work
  } catch (const std::exception& error) {
    return ShowMessage(QString::fromStdString(error.what()), true);
  }
  ShowMessage(tr("Refining frame %1 against the model and fusing the model again...").arg(project_frame_), false);
  join_->setEnabled(false);
  watcher_.setFuture(QtConcurrent::run(JoinOnWorker, result_, merge_index_, pairs_));
}

void ManualAlignPanel::OnJoined() {
  const JoinOutcome outcome = watcher_.result();
  join_->setEnabled(true);
  if (!outcome.result) {
    ShowMessage(outcome.error, true);
    emit failed(outcome.error);
    return;
  }
  const int index = merge_index_;
  const double rms_mm = outcome.result->registration.rms_mm[std::size_t(index)];
  End();
  ShowMessage(tr("Frame %1 joined the model (ICP RMS %2 mm).").arg(project_frame_).arg(rms_mm, 0, 'f', 3), false);
  emit joined(outcome.result, index);
}

void ManualAlignPanel::ShowPairs() {
  table_->setRowCount(int(pairs_.size()));
  for (std::size_t i = 0; i < pairs_.size(); ++i) {
    const QString residual = i < residuals_mm_.size() ? QString::number(residuals_mm_[i], 'f', 2) : QStringLiteral("-");
    const QStringList cells = {Xyz(pairs_[i].frame_mm), Xyz(pairs_[i].model_mm), residual};
    for (int c = 0; c < 3; ++c) table_->setItem(int(i), c, new QTableWidgetItem(cells[c]));
  }
  overlay_->SetMarkerPairs(shown_picks_mm_);
  undo_->setEnabled(!pairs_.empty());
  join_->setEnabled(pairs_.size() >= 1);
}

void ManualAlignPanel::ShowMessage(const QString& text, bool bad) {
  message_->setText(text);
  message_->setStyleSheet(bad ? QString::fromLatin1(kBadTextStyle) : QString());
}

QString ManualAlignPanel::message_text() const { return message_->text(); }

bool ManualAlignPanel::eventFilter(QObject* watched, QEvent* event) {
  if (watched != viewport_ || !active()) return false;
  if (const std::optional<QPointF> click = clicks_.Feed(event)) PickAt(*click);
  return false;  // the viewport still turns the camera on drags
}

}  // namespace colorscan::ui
