#include "ui/calibration/check_calibration_wizard.h"

#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>

#include "ui/calibration/calibration_charts.h"
#include "ui/rig/check_session.h"

namespace colorscan::ui {
namespace {

const QString kBadStyle = QString::fromLatin1(kBadTextStyle);

QSpinBox* SpinBox(QWidget* parent, const char* name, int low, int high, int value, const QString& tip) {
  auto* box = new QSpinBox(parent);
  box->setObjectName(QString::fromLatin1(name));
  box->setRange(low, high);
  box->setValue(value);
  box->setToolTip(tip);
  return box;
}

// Page 1: which artifact, how it is scanned, and the scan itself.
class CheckScanPage : public QWizardPage {
 public:
  explicit CheckScanPage(CheckSession* session) : session_(session) {
    setTitle(tr("Check: scan a known artifact"));
    setSubTitle(tr("The rig scans a sphere bar or a flat plate in a few positions and measures it with the current "
                   "calibration (VDI/VDE 2634 part 2). On the simulated rig the artifact is put in place for you."));
    artifact_ = new QComboBox(this);
    artifact_->setObjectName(QStringLiteral("check_artifact"));
    artifact_->addItem(tr("Sphere bar (2 x 25 mm, 90 mm apart)"), QStringLiteral("sphere-bar"));
    artifact_->addItem(tr("Flat plate (100 x 80 mm)"), QStringLiteral("flat-plate"));
    positions_ = SpinBox(this, "check_positions", 1, 10, 3, tr("Positions of the artifact (the guideline asks several)"));
    stride_ = SpinBox(this, "check_stride", 1, 64, 1, tr("Every Nth step of the sweep: quicker, fewer points"));
    run_ = new QPushButton(tr("Run check"), this);
    run_->setObjectName(QStringLiteral("check_run"));
    cancel_ = new QPushButton(tr("Cancel"), this);
    cancel_->setObjectName(QStringLiteral("check_cancel"));
    cancel_->setEnabled(false);
    progress_ = new QProgressBar(this);
    progress_->setObjectName(QStringLiteral("check_progress"));
    status_ = new QLabel(tr("Choose the artifact and press Run check."), this);
    status_->setObjectName(QStringLiteral("check_status"));
    status_->setWordWrap(true);
    connect(run_, &QPushButton::clicked, this, [this] { Run(); });
    connect(cancel_, &QPushButton::clicked, this, [this] { session_->Cancel(); });  // thread-safe

    auto* form = new QFormLayout;
    form->addRow(tr("Artifact:"), artifact_);
    form->addRow(tr("Positions:"), positions_);
    form->addRow(tr("Step stride:"), stride_);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(run_);
    buttons->addWidget(cancel_);
    buttons->addStretch(1);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addLayout(buttons);
    layout->addWidget(progress_);
    layout->addWidget(status_);
    layout->addStretch(1);

    connect(session, &CheckSession::progress, this, [this](const QString& stage, qulonglong done, qulonglong total) {
      progress_->setRange(0, int(total));
      progress_->setValue(int(done));
      if (stage.startsWith(QLatin1String("check"))) position_ = stage.mid(7);  // "check: position 2/3"
      status_->setText(tr("%1: %2 %3 of %4").arg(position_, stage).arg(done).arg(total));
    });
    connect(session, &CheckSession::checkFinished, this, [this](const SharedCheckReport& report, const QString&) {
      finished_ = !report->cancelled;
      End(report->cancelled ? tr("The check was cancelled (laser off). Run it again when ready.")
                            : tr("Measured in %1 position(s): %2. Next shows the figures.")
                                  .arg(report->sphere_bar.size() + report->plate.size())
                                  .arg(report->Passed() ? tr("passed") : tr("FAILED")),
          report->cancelled);
    });
    connect(session, &CheckSession::failed, this, [this](const QString& why) { End(tr("The check failed: %1").arg(why), true); });
  }

  bool isComplete() const override { return finished_ && !running_; }

 private:
  void Run() {
    running_ = true;
    finished_ = false;
    run_->setEnabled(false);
    cancel_->setEnabled(true);
    progress_->setValue(0);
    status_->setStyleSheet(QString());
    status_->setText(tr("Starting the check..."));
    emit completeChanged();
    QMetaObject::invokeMethod(
        session_,
        [s = session_, artifact = artifact_->currentData().toString(), positions = positions_->value(),
         stride = stride_->value()] { s->Run(artifact, positions, stride); },
        Qt::QueuedConnection);
  }

  void End(const QString& text, bool bad) {
    running_ = false;
    run_->setEnabled(true);
    cancel_->setEnabled(false);
    status_->setText(text);
    status_->setStyleSheet(bad ? kBadStyle : QString());
    emit completeChanged();
  }

  CheckSession* session_;
  QComboBox* artifact_;
  QSpinBox *positions_, *stride_;
  QPushButton *run_, *cancel_;
  QProgressBar* progress_;
  QLabel* status_;
  QString position_;
  bool running_ = false, finished_ = false;
};

// Page 2: the figures against the limits, and the whole report.
class CheckResultPage : public QWizardPage {
 public:
  explicit CheckResultPage(CheckSession* session) {
    setTitle(tr("Check: result"));
    setSubTitle(tr("VDI/VDE 2634 part 2 figures over all positions, against the rig's acceptance limits (the artifact file's where the rig states none)."));
    verdict_ = new QLabel(this);
    verdict_->setObjectName(QStringLiteral("check_verdict"));
    table_ = new QTableWidget(0, 4, this);
    table_->setObjectName(QStringLiteral("check_figures"));
    table_->setHorizontalHeaderLabels({tr("Figure"), tr("Measured"), tr("Limit (MPE)"), tr("Verdict")});
    table_->horizontalHeader()->setStretchLastSection(true);
    for (int column = 0; column < 3; ++column)
      table_->horizontalHeader()->setSectionResizeMode(column, QHeaderView::ResizeToContents);
    table_->verticalHeader()->hide();
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    report_ = new QPlainTextEdit(this);
    report_->setObjectName(QStringLiteral("check_report"));
    report_->setReadOnly(true);
    report_->setLineWrapMode(QPlainTextEdit::NoWrap);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(verdict_);
    layout->addWidget(table_, 1);
    layout->addWidget(report_, 1);
    connect(session, &CheckSession::checkFinished, this,
            [this](const SharedCheckReport& report, const QString& text) { Show(*report, text); });
  }

 private:
  void Show(const app::ArtifactCheckReport& report, const QString& text) {
    table_->setRowCount(0);
    for (const app::CheckFigure& f : report.figures) {
      const int row = table_->rowCount();
      table_->insertRow(row);
      // Where the limit comes from (the rig's datasheet, or the artifact's file where the rig
      // states none) is what a service engineer signs against, so it is shown beside it.
      const QString limit = f.mpe_mm ? tr("%1 mm (%2)").arg(*f.mpe_mm, 0, 'f', 3).arg(QString::fromStdString(f.limit_source))
                                     : tr("none stated");
      const QString verdict = f.mpe_mm ? (f.Passed() ? tr("pass") : tr("FAIL")) : tr("-");
      const QStringList cells = {QStringLiteral("%1 (%2)").arg(QString::fromStdString(f.symbol), QString::fromStdString(f.name)),
                                 tr("%1 mm").arg(f.value_mm, 0, 'f', 4), limit, verdict};
      for (int column = 0; column < cells.size(); ++column) {
        auto* item = new QTableWidgetItem(cells[column]);
        if (!f.Passed()) item->setForeground(QColor(0xc0, 0, 0));
        table_->setItem(row, column, item);
      }
    }
    verdict_->setText(report.Passed() ? tr("Check passed on %1").arg(QString::fromStdString(report.artifact.name))
                                      : tr("Check FAILED on %1").arg(QString::fromStdString(report.artifact.name)));
    verdict_->setStyleSheet(report.Passed() ? QStringLiteral("color: #006000; font-weight: bold;")
                                            : kBadStyle + QStringLiteral(" font-weight: bold;"));
    report_->setPlainText(text);
  }

  QLabel* verdict_;
  QTableWidget* table_;
  QPlainTextEdit* report_;
};

}  // namespace

CheckCalibrationWizard::CheckCalibrationWizard(CheckSession* session, QWidget* parent) : QWizard(parent) {
  setWindowTitle(tr("Check calibration"));
  setObjectName(QStringLiteral("check_wizard"));
  setPage(kScanPage, new CheckScanPage(session));
  setPage(kResultPage, new CheckResultPage(session));
  // Closing the wizard stops a running check at its next step (laser off).
  connect(this, &QWizard::finished, this, [session] { session->Cancel(); });
  resize(820, 600);
}

}  // namespace colorscan::ui
