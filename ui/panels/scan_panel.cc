#include "ui/panels/scan_panel.h"

#include <QDateTime>
#include <QDir>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>

namespace colorscan::ui {
namespace {

constexpr int kThumbnailPx = 64;
constexpr int kProgressScale = 1000;

// A new folder for every scan unless the user names one: colorscan/scan-20261212-093000.
QString DefaultProjectDir() {
  return QDir::home().filePath(QStringLiteral("colorscan/scan-") +
                               QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss")));
}

QString Duration(double seconds) {
  const int s = static_cast<int>(seconds + 0.5);
  if (s >= 60) return QObject::tr("%1 min %2 s").arg(s / 60).arg(s % 60);
  return QObject::tr("%1 s").arg(s);
}

}  // namespace

ScanPanel::ScanPanel(RigController* controller, QWidget* parent)
    : QWidget(parent), controller_(controller) {
  auto* layout = new QVBoxLayout(this);
  auto* form = new QFormLayout;
  auto* dir_row = new QHBoxLayout;
  project_dir_ = new QLineEdit(DefaultProjectDir(), this);
  project_dir_->setObjectName(QStringLiteral("project_dir"));
  auto* browse = new QPushButton(tr("..."), this);
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Project folder"), project_dir_->text());
    if (!dir.isEmpty()) project_dir_->setText(dir);
  });
  dir_row->addWidget(project_dir_, 1);
  dir_row->addWidget(browse);
  form->addRow(tr("Project"), dir_row);
  frames_count_ = new QSpinBox(this);
  frames_count_->setRange(1, 1000);
  frames_count_->setValue(16);
  form->addRow(tr("Frames"), frames_count_);
  stride_ = new QSpinBox(this);
  stride_->setRange(1, 64);
  stride_->setValue(1);
  stride_->setToolTip(tr("1: every laser step; 4: every fourth (quicker, coarser frames)"));
  form->addRow(tr("Step stride"), stride_);
  layout->addLayout(form);

  auto* buttons = new QHBoxLayout;
  start_ = new QPushButton(tr("Start"), this);
  start_->setObjectName(QStringLiteral("scan_start"));
  pause_ = new QPushButton(tr("Pause"), this);
  pause_->setObjectName(QStringLiteral("scan_pause"));
  cancel_ = new QPushButton(tr("Cancel"), this);
  cancel_->setObjectName(QStringLiteral("scan_cancel"));
  connect(start_, &QPushButton::clicked, this, &ScanPanel::Start);
  connect(pause_, &QPushButton::clicked, this, &ScanPanel::TogglePause);
  connect(cancel_, &QPushButton::clicked, this, &ScanPanel::Cancel);
  buttons->addWidget(start_);
  buttons->addWidget(pause_);
  buttons->addWidget(cancel_);
  layout->addLayout(buttons);

  progress_ = new QProgressBar(this);
  progress_->setRange(0, kProgressScale);
  progress_->setValue(0);
  layout->addWidget(progress_);
  status_ = new QLabel(tr("Ready"), this);
  status_->setWordWrap(true);
  time_left_ = new QLabel(this);
  layout->addWidget(status_);
  layout->addWidget(time_left_);

  frames_ = new QListWidget(this);
  frames_->setObjectName(QStringLiteral("frame_list"));
  frames_->setIconSize(QSize(kThumbnailPx, kThumbnailPx * 4 / 5));
  connect(frames_, &QListWidget::itemChanged, this,
          [this] { emit framesToShowChanged(scan_dir_, checked_frames()); });
  layout->addWidget(frames_, 1);
  UpdateButtons();
}

void ScanPanel::SetProjectDir(const QString& dir) { project_dir_->setText(dir); }
void ScanPanel::SetFrames(int frames) { frames_count_->setValue(frames); }
void ScanPanel::SetStepStride(int stride) { stride_->setValue(stride); }

void ScanPanel::Start() {
  if (scanning_ || !rig_open_) return;
  ScanRequest request;
  request.project_dir = project_dir_->text();
  request.frames = frames_count_->value();
  request.step_stride = stride_->value();
  scan_dir_ = request.project_dir;
  total_frames_ = request.frames;
  frames_done_ = 0;
  frames_->clear();
  scanning_ = true;
  paused_ = false;
  started_ = std::chrono::steady_clock::now();
  progress_->setValue(0);
  status_->setText(tr("Starting..."));
  time_left_->clear();
  UpdateButtons();
  emit scanStarted(scan_dir_);
  QMetaObject::invokeMethod(controller_, [c = controller_, request] { c->Scan(request); },
                            Qt::QueuedConnection);
}

void ScanPanel::Cancel() {
  if (!scanning_) return;
  controller_->RequestCancel();
  status_->setText(tr("Cancelling..."));
}

void ScanPanel::TogglePause() {
  if (!scanning_) return;
  paused_ = !paused_;
  controller_->SetPaused(paused_);
  status_->setText(paused_ ? tr("Paused (laser off)") : tr("Resumed"));
  UpdateButtons();
}

void ScanPanel::UpdateButtons() {
  start_->setEnabled(rig_open_ && !scanning_);
  pause_->setEnabled(scanning_);
  pause_->setText(paused_ ? tr("Resume") : tr("Pause"));
  cancel_->setEnabled(scanning_);
  project_dir_->setEnabled(!scanning_);
  frames_count_->setEnabled(!scanning_);
  stride_->setEnabled(!scanning_);
}

QVector<int> ScanPanel::checked_frames() const {
  QVector<int> frames;
  for (int i = 0; i < frames_->count(); ++i) {
    if (frames_->item(i)->checkState() == Qt::Checked) frames.append(frames_->item(i)->data(Qt::UserRole).toInt());
  }
  return frames;
}

QString ScanPanel::status_text() const { return status_->text(); }
QString ScanPanel::time_left_text() const { return time_left_->text(); }

void ScanPanel::OnState(const RigState& state) {
  rig_open_ = state.open;
  UpdateButtons();
}

QListWidgetItem* ScanPanel::ItemForFrame(int index) {
  for (int i = 0; i < frames_->count(); ++i) {
    if (frames_->item(i)->data(Qt::UserRole).toInt() == index) return frames_->item(i);
  }
  const QSignalBlocker blocker(frames_);
  auto* item = new QListWidgetItem(tr("Frame %1").arg(index), frames_);
  item->setData(Qt::UserRole, index);
  item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
  item->setCheckState(Qt::Unchecked);
  return item;
}

void ScanPanel::OnProgress(const QString& stage, qulonglong done, qulonglong total) {
  if (!scanning_ || total == 0) return;
  // The share of the whole scan: finished frames plus the share of the current sweep.
  double fraction = static_cast<double>(frames_done_) / total_frames_;
  if (stage == QLatin1String("laser sweep")) {
    fraction += static_cast<double>(done) / total / total_frames_;
    const QSignalBlocker blocker(frames_);
    ItemForFrame(frames_done_)->setText(tr("Frame %1: scanning %2 %").arg(frames_done_).arg(100 * done / total));
  }
  progress_->setValue(static_cast<int>(fraction * kProgressScale));
  if (!paused_) status_->setText(tr("Frame %1 of %2: %3 %4/%5").arg(frames_done_ + 1).arg(total_frames_).arg(stage).arg(done).arg(total));
  const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
  if (fraction > 0.01) time_left_->setText(tr("About %1 left").arg(Duration(elapsed_s * (1 - fraction) / fraction)));
}

void ScanPanel::OnPicture(const LivePicture& picture) {
  if (!picture.laser) last_color_picture_ = picture.image;
}

void ScanPanel::OnFrameScanned(int frame_index, const QString& project_dir, const QString& file,
                               qulonglong points) {
  (void)file;
  scan_dir_ = project_dir;
  frames_done_ = frame_index + 1;
  const QSignalBlocker blocker(frames_);
  QListWidgetItem* item = ItemForFrame(frame_index);
  item->setText(tr("Frame %1: %2 points").arg(frame_index).arg(points));
  item->setCheckState(Qt::Checked);
  if (!last_color_picture_.isNull()) {
    item->setIcon(QPixmap::fromImage(last_color_picture_.scaled(kThumbnailPx, kThumbnailPx, Qt::KeepAspectRatio, Qt::SmoothTransformation)));
  }
}

void ScanPanel::OnFinished(const QString& project_dir, int frames_done, bool cancelled) {
  scanning_ = false;
  paused_ = false;
  if (cancelled) {
    status_->setText(tr("Cancelled: %1 frames kept in %2").arg(frames_done).arg(project_dir));
  } else if (frames_done == total_frames_) {
    status_->setText(tr("Done: %1 frames in %2").arg(frames_done).arg(project_dir));
    progress_->setValue(kProgressScale);
  } else {
    status_->setText(tr("Stopped: %1 frames kept in %2").arg(frames_done).arg(project_dir));
  }
  // A frame interrupted part way is not in the project.
  for (int i = frames_->count() - 1; i >= 0; --i) {
    if (frames_->item(i)->data(Qt::UserRole).toInt() >= frames_done) delete frames_->takeItem(i);
  }
  time_left_->clear();
  if (frames_done > 0 && project_dir_->text() == project_dir) project_dir_->setText(DefaultProjectDir());
  UpdateButtons();
  emit framesToShowChanged(scan_dir_, checked_frames());
}

void ScanPanel::OnFailed(const QString& what, const QString& message) {
  if (what == tr("Scan")) status_->setText(tr("Scan failed: %1").arg(message));
}

}  // namespace colorscan::ui
