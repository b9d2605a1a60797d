#include "ui/calibration/laser_calibration_wizard.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include "ui/calibration/calibration_charts.h"
#include "ui/calibration/save_calibration_page.h"
#include "ui/rig/calibration_session.h"

namespace colorscan::ui {
namespace {

const QString kBadStyle = QString::fromLatin1(kBadTextStyle);

// Page 1: the sweep over the target and the fit.
class SweepPage : public QWizardPage {
 public:
  SweepPage(CalibrationSession* session, const LaserWizardSettings& settings) : session_(session) {
    setTitle(tr("Laser: sweep over the target"));
    setSubTitle(tr("Leave the target where the camera wizard's view 1 saw it. The laser sweeps over it, on only "
                   "while each picture is taken; then each step's plane is fitted."));
    stride_ = new QSpinBox(this);
    stride_->setObjectName(QStringLiteral("laser_stride"));
    stride_->setRange(1, 64);
    stride_->setValue(settings.step_stride);
    stride_->setToolTip(tr("Every Nth step of the sweep: fewer pictures, fewer planes"));
    sweep_ = new QPushButton(tr("Sweep"), this);
    sweep_->setObjectName(QStringLiteral("laser_sweep"));
    cancel_ = new QPushButton(tr("Cancel sweep"), this);
    cancel_->setObjectName(QStringLiteral("laser_cancel"));
    cancel_->setEnabled(false);
    progress_ = new QProgressBar(this);
    progress_->setObjectName(QStringLiteral("laser_progress"));
    status_ = new QLabel(tr("Press Sweep."), this);
    status_->setObjectName(QStringLiteral("laser_status"));
    status_->setWordWrap(true);
    connect(sweep_, &QPushButton::clicked, this, [this] { Sweep(); });
    connect(cancel_, &QPushButton::clicked, this, [this] { session_->Cancel(); });  // thread-safe

    auto* row = new QHBoxLayout;
    row->addWidget(new QLabel(tr("Step stride:"), this));
    row->addWidget(stride_);
    row->addWidget(sweep_);
    row->addWidget(cancel_);
    row->addStretch(1);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(row);
    layout->addWidget(progress_);
    layout->addWidget(status_);
    layout->addStretch(1);

    connect(session, &CalibrationSession::laserProgress, this, [this](qulonglong done, qulonglong total) {
      progress_->setRange(0, int(total));
      progress_->setValue(int(done));
      status_->setText(tr("Sweeping: step %1 of %2").arg(done).arg(total));
    });
    connect(session, &CalibrationSession::laserFitted, this, [this](const SharedLaserResult& result, const QString&) {
      End(tr("Swept and fitted: %1 steps crossed both planes (%2 model chosen). Next shows the figures.")
              .arg(result->per_step.size()).arg(QString::fromStdString(result->chosen)), false);
      fitted_ = true;
      emit completeChanged();
    });
    connect(session, &CalibrationSession::sweepCancelled, this,
            [this] { End(tr("The sweep was cancelled (laser off). Sweep again when ready."), true); });
  }

  bool isComplete() const override { return fitted_ && !running_; }
  void OnFailed(const QString& message) { End(message, true); }

 private:
  void Sweep() {
    running_ = true;
    fitted_ = false;
    sweep_->setEnabled(false);
    cancel_->setEnabled(true);
    progress_->setValue(0);
    status_->setStyleSheet(QString());
    status_->setText(tr("Starting the sweep..."));
    emit completeChanged();
    PostToSession(session_, [s = session_, stride = stride_->value()] {
      s->StartLaser(stride);
      s->SweepLaser();
    });
  }

  void End(const QString& text, bool bad) {
    running_ = false;
    sweep_->setEnabled(true);
    cancel_->setEnabled(false);
    status_->setText(text);
    status_->setStyleSheet(bad ? kBadStyle : QString());
    emit completeChanged();
  }

  CalibrationSession* session_;
  QSpinBox* stride_;
  QPushButton *sweep_, *cancel_;
  QProgressBar* progress_;
  QLabel* status_;
  bool running_ = false, fitted_ = false;
};

// Page 2: each step's plane residual, the figures, Resweep.
class LaserResultPage : public QWizardPage {
 public:
  explicit LaserResultPage(CalibrationSession* session) {
    setTitle(tr("Laser: result"));
    setSubTitle(tr("Residual of each step's plane (total least squares). Resweep goes back to the sweep."));
    chart_ = new ResidualChart(this);
    chart_->setObjectName(QStringLiteral("step_residual_chart"));
    report_ = new QPlainTextEdit(this);
    report_->setObjectName(QStringLiteral("laser_report"));
    report_->setReadOnly(true);
    report_->setLineWrapMode(QPlainTextEdit::NoWrap);
    auto* resweep = new QPushButton(tr("Resweep"), this);
    resweep->setObjectName(QStringLiteral("laser_resweep"));
    connect(resweep, &QPushButton::clicked, this, [this] { wizard()->back(); });
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(chart_, 1);
    layout->addWidget(report_, 1);
    layout->addWidget(resweep, 0, Qt::AlignLeft);
    connect(session, &CalibrationSession::laserFitted, this, [this](const SharedLaserResult& result, const QString& report) {
      QVector<ChartBar> bars;
      for (const core::StepPlane& step : result->per_step) bars.append({QString::number(step.step), step.rms_mm, false});
      chart_->SetBars(bars, QStringLiteral("mm"));
      report_->setPlainText(report);
    });
  }

 private:
  ResidualChart* chart_;
  QPlainTextEdit* report_;
};

}  // namespace

LaserCalibrationWizard::LaserCalibrationWizard(CalibrationSession* session, const LaserWizardSettings& settings,
                                               QWidget* parent)
    : QWizard(parent) {
  setWindowTitle(tr("Laser calibration"));
  setObjectName(QStringLiteral("laser_wizard"));
  auto* sweep = new SweepPage(session, settings);
  save_page_ = new SaveCalibrationPage(QStringLiteral("laser"), settings.default_path, this);
  setPage(kSweepPage, sweep);
  setPage(kResultPage, new LaserResultPage(session));
  setPage(kSavePage, save_page_);
  connect(save_page_, &SaveCalibrationPage::saveRequested, this, [session](const QString& path) {
    PostToSession(session, [session, path] { session->SaveLaser(path); });
  });
  connect(session, &CalibrationSession::saved, save_page_, &SaveCalibrationPage::OnSaved);
  connect(session, &CalibrationSession::failed, this, [this, sweep](const QString& what, const QString& why) {
    const QString message = tr("%1 failed: %2").arg(what, why);
    if (currentPage() == sweep) sweep->OnFailed(message);
    if (currentPage() == save_page_) save_page_->OnFailed(message);
  });
  // Closing the wizard stops a sweep at its next step (laser off) and takes the target away.
  connect(this, &QWizard::finished, this, [session] {
    session->Cancel();
    PostToSession(session, [session] { session->Finish(); });
  });
  resize(820, 600);
}

}  // namespace colorscan::ui
