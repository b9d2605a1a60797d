#include "ui/calibration/save_calibration_page.h"

#include "ui/calibration/calibration_charts.h"

#include <QCheckBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

namespace colorscan::ui {

SaveCalibrationPage::SaveCalibrationPage(const QString& which, const QString& default_path, QWidget* parent)
    : QWizardPage(parent), which_(which) {
  setTitle(tr("Save the calibration"));
  if (which == QLatin1String("color"))
    setSubTitle(tr("The rig's calibration with the chart's white balance and color matrix is written whole or not "
                   "at all; scans on this rig use it from now on."));
  else
    setSubTitle(which == QLatin1String("camera")
                    ? tr("The file is written whole or not at all. The laser wizard goes on from it.")
                    : tr("The file (camera and laser) is written whole or not at all; scans on this rig use it "
                         "from now on."));
  path_ = new QLineEdit(default_path, this);
  path_->setObjectName(QStringLiteral("calibration_path"));
  auto* browse = new QPushButton(tr("Browse..."), this);
  connect(browse, &QPushButton::clicked, this, [this] {
    // The dialog asks before choosing an existing file; the tick box below then says so too.
    const QString chosen = QFileDialog::getSaveFileName(this, tr("Save calibration"), path_->text(),
                                                        tr("Calibration (*.json)"));
    if (chosen.isEmpty()) return;
    path_->setText(chosen);
    if (QFileInfo::exists(chosen)) replace_->setChecked(true);
  });
  replace_ = new QCheckBox(tr("Replace the existing file"), this);
  replace_->setObjectName(QStringLiteral("calibration_replace"));
  save_ = new QPushButton(tr("Save"), this);
  save_->setObjectName(QStringLiteral("calibration_save"));
  connect(save_, &QPushButton::clicked, this, &SaveCalibrationPage::Save);
  status_ = new QLabel(this);
  status_->setObjectName(QStringLiteral("calibration_save_status"));
  status_->setWordWrap(true);

  auto* row = new QHBoxLayout;
  row->addWidget(path_, 1);
  row->addWidget(browse);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(row);
  layout->addWidget(replace_);
  layout->addWidget(save_, 0, Qt::AlignLeft);
  layout->addWidget(status_);
  layout->addStretch(1);
}

void SaveCalibrationPage::SetPath(const QString& path) { path_->setText(path); }
QString SaveCalibrationPage::path() const { return path_->text(); }
void SaveCalibrationPage::SetReplace(bool replace) { replace_->setChecked(replace); }
QString SaveCalibrationPage::status_text() const { return status_->text(); }

void SaveCalibrationPage::ShowStatus(const QString& text, bool bad) {
  status_->setText(text);
  status_->setStyleSheet(bad ? QString::fromLatin1(kBadTextStyle) : QString());
}

void SaveCalibrationPage::Save() {
  const QString path = path_->text().trimmed();
  if (path.isEmpty()) return ShowStatus(tr("Choose where the calibration file goes."), true);
  if (QFileInfo::exists(path) && !replace_->isChecked()) {
    return ShowStatus(tr("%1 exists: tick \"Replace the existing file\" to overwrite it, or choose another name "
                         "(nothing was written).").arg(path), true);
  }
  save_->setEnabled(false);
  ShowStatus(tr("Saving..."), false);
  emit saveRequested(path);
}

void SaveCalibrationPage::OnSaved(const QString& which, const QString& path) {
  if (which != which_) return;
  save_->setEnabled(true);
  saved_ = true;
  ShowStatus(tr("Saved to %1.").arg(path), false);
  emit completeChanged();
}

void SaveCalibrationPage::OnFailed(const QString& message) {
  save_->setEnabled(true);
  ShowStatus(message, true);
}

}  // namespace colorscan::ui
