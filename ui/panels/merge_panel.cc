#include "ui/panels/merge_panel.h"

#include <algorithm>
#include <exception>

#include <QCheckBox>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include "app/merge/merge_job.h"
#include "app/project/project.h"
#include "core/registration/frame_registration.h"
#include "ui/calibration/calibration_charts.h"

namespace colorscan::ui {
namespace {

std::string Local(const QString& path) { return QFile::encodeName(path).toStdString(); }

constexpr int kByHandRole = Qt::UserRole + 1;  // a frame's item: left for placing by hand

MergeOutcome RunOnWorker(app::MergeOptions options, core::Progress* progress) {
  MergeOutcome outcome;
  try {
    outcome.result = std::make_shared<const app::MergeResult>(app::RunMerge(options, *progress));
  } catch (const std::exception& error) {
    outcome.error = QString::fromStdString(error.what());
  }
  return outcome;
}

}  // namespace

// Runs on the worker thread: each report is queued to the panel (GUI thread).
class MergePanel::WorkerProgress final : public core::Progress {
 public:
  explicit WorkerProgress(MergePanel* panel) : panel_(panel) {}
  void Report(const std::string& stage, std::size_t done, std::size_t total) override {
    QMetaObject::invokeMethod(
        panel_, [p = panel_, s = QString::fromStdString(stage), done, total] { p->OnProgress(s, done, total); },
        Qt::QueuedConnection);
  }

 private:
  MergePanel* panel_;
};

MergePanel::MergePanel(QWidget* parent) : QWidget(parent) {
  qRegisterMetaType<SharedMergeResult>();
  qRegisterMetaType<SharedLivePoses>();
  frames_ = new QListWidget(this);
  frames_->setObjectName(QStringLiteral("merge_frames"));
  merge_ = new QPushButton(tr("Merge checked frames"), this);
  merge_->setObjectName(QStringLiteral("merge_start"));
  cancel_ = new QPushButton(tr("Cancel"), this);
  cancel_->setObjectName(QStringLiteral("merge_cancel"));
  by_hand_ = new QPushButton(tr("Place by hand"), this);
  by_hand_->setObjectName(QStringLiteral("merge_place_by_hand"));
  by_hand_->setToolTip(tr("Leave the selected frame out of the automatic placement, to align it by hand after the merge"));
  align_ = new QPushButton(tr("Align by hand..."), this);
  align_->setObjectName(QStringLiteral("merge_align"));
  align_->setToolTip(tr("Place the selected frame, which the merge did not place, by picking matching points"));
  replace_ = new QCheckBox(tr("Replace the existing model"), this);
  replace_->setObjectName(QStringLiteral("merge_replace"));
  progress_ = new QProgressBar(this);
  progress_->setObjectName(QStringLiteral("merge_progress"));
  stage_ = new QLabel(this);
  stage_->setObjectName(QStringLiteral("merge_stage"));
  stage_->setWordWrap(true);
  error_ = new QLabel(this);
  error_->setObjectName(QStringLiteral("merge_error"));
  status_ = new QLabel(tr("Scan or open a project to merge its frames."), this);
  status_->setObjectName(QStringLiteral("merge_status"));
  status_->setWordWrap(true);
  connect(merge_, &QPushButton::clicked, this, &MergePanel::Merge);
  connect(cancel_, &QPushButton::clicked, this, &MergePanel::Cancel);
  connect(by_hand_, &QPushButton::clicked, this, &MergePanel::TogglePlaceByHand);
  connect(align_, &QPushButton::clicked, this, [this] {
    if (const int index = SelectedUnplaced(); index >= 0) emit alignRequested(index);
  });
  connect(frames_, &QListWidget::currentRowChanged, this, &MergePanel::UpdateButtons);
  connect(&watcher_, &QFutureWatcher<MergeOutcome>::finished, this, &MergePanel::OnFinished);

  auto* buttons = new QHBoxLayout;
  buttons->addWidget(merge_);
  buttons->addWidget(cancel_);
  auto* by_hand = new QHBoxLayout;
  by_hand->addWidget(by_hand_);
  by_hand->addWidget(align_);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(new QLabel(tr("Frames (checked ones are merged):"), this));
  layout->addWidget(frames_, 1);
  layout->addWidget(replace_);
  layout->addLayout(buttons);
  layout->addLayout(by_hand);
  layout->addWidget(progress_);
  layout->addWidget(stage_);
  layout->addWidget(error_);
  layout->addWidget(status_);
  UpdateButtons();
}

// A merge still running is cancelled and waited for (it reports to this panel).
MergePanel::~MergePanel() {
  if (worker_progress_) worker_progress_->RequestCancel();
  watcher_.waitForFinished();
}

void MergePanel::SetProject(const QString& dir) {
  if (merging_) return;
  project_dir_ = dir;
  frames_->clear();
  last_result_.reset();
  try {
    const app::ProjectManifest manifest = app::ReadManifest(Local(dir));
    for (const app::FrameRecord& frame : manifest.frames) {
      auto* item = new QListWidgetItem(frames_);
      item->setData(Qt::UserRole, QString::fromStdString(frame.file));
      item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
      item->setCheckState(Qt::Checked);
      SetFrameState(frames_->count() - 1, tr("%1 points").arg(frame.points));
    }
    ShowStatus(tr("%1: %2 frame(s).").arg(QFileInfo(dir).fileName()).arg(frames_->count()), false);
  } catch (const std::exception& error) {
    project_dir_.clear();
    ShowStatus(QString::fromStdString(error.what()), true);
  }
  UpdateButtons();
}

QVector<int> MergePanel::checked_frames() const {
  QVector<int> checked;
  for (int row = 0; row < frames_->count(); ++row)
    if (frames_->item(row)->checkState() == Qt::Checked) checked.append(row);
  return checked;
}

void MergePanel::SetReplace(bool replace) { replace_->setChecked(replace); }
QString MergePanel::status_text() const { return status_->text(); }
QString MergePanel::error_text() const { return error_->text(); }

void MergePanel::SetFrameState(int row, const QString& state, bool bad) {
  QListWidgetItem* item = frames_->item(row);
  if (item == nullptr) return;
  const QString by_hand = item->data(kByHandRole).toBool() ? tr(" (place by hand)") : QString();
  item->setText(tr("frame %1 \u2014 %2%3").arg(row).arg(state, by_hand));
  item->setData(Qt::UserRole + 2, state);
  item->setForeground(bad ? QColor(0xc0, 0, 0) : palette().text().color());
}

void MergePanel::ShowStatus(const QString& text, bool bad) {
  status_->setText(text);
  status_->setStyleSheet(bad ? QString::fromLatin1(kBadTextStyle) : QString());
}

void MergePanel::UpdateButtons() {
  merge_->setEnabled(!merging_ && !project_dir_.isEmpty());
  cancel_->setEnabled(merging_);
  by_hand_->setEnabled(!merging_ && frames_->currentRow() > 0);  // frame 0 defines the model frame
  align_->setEnabled(!merging_ && SelectedUnplaced() >= 0);
}

void MergePanel::Merge() {
  if (merging_ || project_dir_.isEmpty()) return;
  merging_frames_ = checked_frames();
  if (merging_frames_.isEmpty()) return ShowStatus(tr("Check at least one frame to merge."), true);
  const QString model = QDir(project_dir_).filePath(QStringLiteral("model.ply"));
  if (QFileInfo::exists(model) && !replace_->isChecked()) {
    return ShowStatus(tr("%1 exists: tick \"Replace the existing model\" to merge again (nothing was changed).")
                          .arg(model), true);
  }
  app::MergeOptions options;
  options.project_dir = Local(project_dir_);
  options.frames.assign(merging_frames_.begin(), merging_frames_.end());
  options.allow_unregistered = true;  // a frame that cannot be placed is named, the others merged
  for (const int frame : place_by_hand())
    if (const int index = int(merging_frames_.indexOf(frame)); index > 0) options.place_by_hand.push_back(index);
  pose_relay_ = std::make_shared<LivePoseRelay>(this, [this](const SharedLivePoses& live) {
    if (merging_) emit livePoses(live, merging_frames_);
  });
  options.registration.on_poses = [relay = pose_relay_](const core::PoseEstimate& estimate) { relay->Offer(estimate); };
  last_result_.reset();
  options.on_registered = [this](const app::MergeResult& result) {
    auto shared = std::make_shared<const app::MergeResult>(result);
    QMetaObject::invokeMethod(this, [this, shared] { OnPosesFound(shared); }, Qt::QueuedConnection);
  };
  for (int row = 0; row < frames_->count(); ++row)
    SetFrameState(row, merging_frames_.contains(row) ? tr("waiting") : tr("left out"));
  merging_ = true;
  progress_->setRange(0, 0);
  error_->clear();
  ShowStatus(tr("Merging %1 frame(s)...").arg(merging_frames_.size()), false);
  UpdateButtons();
  worker_progress_ = std::make_unique<WorkerProgress>(this);
  watcher_.setFuture(QtConcurrent::run(RunOnWorker, options, worker_progress_.get()));
}

void MergePanel::Cancel() {
  if (!merging_ || !worker_progress_) return;
  worker_progress_->RequestCancel();  // thread-safe; the merge stops at its next frame or pair
  ShowStatus(tr("Cancelling..."), false);
}

void MergePanel::OnProgress(const QString& stage, qulonglong done, qulonglong total) {
  if (!merging_) return;
  stage_->setText(stage);
  progress_->setRange(0, int(total));
  progress_->setValue(int(done));
  // Each frame's state follows the stage: read, then its features (core/registration).
  static const QRegularExpression features(QStringLiteral("^features \\(frame (\\d+) of"));
  static const QRegularExpression rms(QStringLiteral("last RMS ([0-9.]+ ?mm)"));
  if (stage == QLatin1String("reading frames")) {
    for (qulonglong i = 0; i < done && i < qulonglong(merging_frames_.size()); ++i)
      SetFrameState(merging_frames_[int(i)], tr("read"));
  } else if (const auto match = features.match(stage); match.hasMatch()) {
    const int current = match.captured(1).toInt() - 1;
    for (int i = 0; i < merging_frames_.size(); ++i)
      if (i <= current) SetFrameState(merging_frames_[i], i < current ? tr("features found") : tr("finding features"));
  } else if (stage.startsWith(QLatin1String("pairs"))) {
    for (const int frame : merging_frames_) SetFrameState(frame, tr("pairing"));
  }
  if (const auto match = rms.match(stage); match.hasMatch())
    error_->setText(tr("Current error: last pair RMS %1").arg(match.captured(1)));
}

void MergePanel::OnPosesFound(const SharedMergeResult& result) {
  const auto& registration = result->registration;
  double worst_mm = 0;
  int placed = 0;
  for (std::size_t f = 0; f < registration.registered.size(); ++f)
    if (registration.registered[f]) ++placed, worst_mm = std::max(worst_mm, registration.rms_mm[f]);
  error_->setText(tr("Current error: %1 of %2 frames placed, worst frame RMS %3 mm")
                      .arg(placed).arg(registration.registered.size()).arg(worst_mm, 0, 'f', 4));
  for (int i = 0; i < merging_frames_.size() && std::size_t(i) < registration.registered.size(); ++i) {
    if (registration.registered[std::size_t(i)]) {
      SetFrameState(merging_frames_[i], tr("placed, RMS %1 mm").arg(registration.rms_mm[std::size_t(i)], 0, 'f', 3));
    } else {
      const bool by_hand = frames_->item(merging_frames_[i])->data(kByHandRole).toBool();
      SetFrameState(merging_frames_[i], by_hand ? tr("NOT placed: align it by hand") : tr("NOT placed"), true);
    }
  }
  emit posesFound(result, merging_frames_);
}

void MergePanel::OnFinished() {
  const MergeOutcome outcome = watcher_.result();
  merging_ = false;
  worker_progress_.reset();
  UpdateButtons();
  if (!outcome.result) {
    ShowStatus(tr("Merge failed: %1").arg(outcome.error), true);
    progress_->setRange(0, 1);
    progress_->setValue(0);
    emit mergeFinished(false, false);
    return;
  }
  const app::MergeResult& result = *outcome.result;
  if (!result.cancelled) last_result_ = outcome.result;
  UpdateButtons();
  if (result.cancelled) {
    for (const int frame : merging_frames_) SetFrameState(frame, tr("not merged (cancelled)"));
    ShowStatus(tr("The merge was cancelled; nothing was written."), false);
    progress_->setRange(0, 1);
    progress_->setValue(0);
    emit mergeFinished(false, true);
    return;
  }
  progress_->setRange(0, 1);
  progress_->setValue(1);
  stage_->setText(tr("done"));
  const QString model = QString::fromStdString(result.model_path);
  const QString problem = QString::fromStdString(result.registration.message);
  ShowStatus(problem.isEmpty() ? tr("Merged into %1 (%2 points).").arg(model).arg(result.model_points)
                               : tr("Merged into %1 (%2 points) without the frames not placed: %3")
                                     .arg(model).arg(result.model_points).arg(problem),
             !problem.isEmpty());
  emit merged(model);
  emit mergeFinished(true, false);
}

}  // namespace colorscan::ui

namespace colorscan::ui {

void MergePanel::SetPlaceByHand(const QVector<int>& frames) {
  for (int row = 0; row < frames_->count(); ++row) {
    QListWidgetItem* item = frames_->item(row);
    item->setData(kByHandRole, row > 0 && frames.contains(row));
    SetFrameState(row, item->data(Qt::UserRole + 2).toString());
  }
}

QVector<int> MergePanel::place_by_hand() const {
  QVector<int> frames;
  for (int row = 0; row < frames_->count(); ++row)
    if (frames_->item(row)->data(kByHandRole).toBool()) frames.append(row);
  return frames;
}

void MergePanel::TogglePlaceByHand() {
  const int row = frames_->currentRow();
  if (merging_ || row <= 0) return;
  QVector<int> frames = place_by_hand();
  if (frames.contains(row)) frames.removeAll(row); else frames.append(row);
  SetPlaceByHand(frames);
}

int MergePanel::SelectedUnplaced() const {
  if (!last_result_) return -1;
  const int index = int(merging_frames_.indexOf(frames_->currentRow()));
  const auto& registered = last_result_->registration.registered;
  return index >= 0 && std::size_t(index) < registered.size() && !registered[std::size_t(index)] ? index : -1;
}

void MergePanel::FramePlacedByHand(const SharedMergeResult& result, int merge_index) {
  last_result_ = result;
  if (merge_index < 0 || merge_index >= merging_frames_.size()) return;
  SetFrameState(merging_frames_[merge_index],
                tr("placed by hand, RMS %1 mm").arg(result->registration.rms_mm[std::size_t(merge_index)], 0, 'f', 3));
  ShowStatus(tr("Frame %1 placed by hand and the model fused again: %2 (%3 points).")
                 .arg(merging_frames_[merge_index]).arg(QString::fromStdString(result->model_path)).arg(result->model_points),
             false);
  UpdateButtons();
}

}  // namespace colorscan::ui
