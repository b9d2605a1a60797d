#include "ui/calibration/camera_calibration_wizard.h"

#include <QCheckBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include "ui/calibration/calibration_charts.h"
#include "ui/calibration/save_calibration_page.h"
#include "ui/rig/calibration_session.h"

namespace colorscan::ui {
namespace {

const QString kBadStyle = QString::fromLatin1(kBadTextStyle);

// Page 1: capture views until enough are accepted.
class ViewsPage : public QWizardPage {
 public:
  ViewsPage(CalibrationSession* session, const CameraWizardSettings& settings) : session_(session), settings_(settings) {
    setTitle(tr("Camera: views of the target"));
    setSubTitle(settings.simulated
                    ? tr("The simulator places the target for each view (view 1 at the home place: leave it there "
                         "for the laser wizard). Capture, check the pits found, accept or retake.")
                    : tr("Place the two-plane target in view (view 1 where it stays for the laser wizard), turn and "
                         "tilt it for the next views, and reach the corners of the picture."));
    detection_ = new DetectionView(this);
    detection_->setObjectName(QStringLiteral("detection_view"));
    coverage_ = new CoverageMap(this);
    coverage_->setObjectName(QStringLiteral("coverage_map"));
    views_ = new QListWidget(this);
    views_->setObjectName(QStringLiteral("accepted_views"));
    verdict_ = new QLabel(tr("No view yet: press Capture."), this);
    verdict_->setObjectName(QStringLiteral("view_verdict"));
    verdict_->setWordWrap(true);
    capture_ = Button(tr("Capture"), "capture_view", [this] { Capture(); });
    accept_ = Button(tr("Accept"), "accept_view", [this] { Send([](CalibrationSession* s) { s->AcceptView(); }); });
    retake_ = Button(tr("Retake"), "retake_view",
                     [this] { Send([](CalibrationSession* s) { s->RetakePendingView(); }); });
    out_of_view_ = new QCheckBox(tr("Simulate a bad placement (part of the target out of view)"), this);
    out_of_view_->setObjectName(QStringLiteral("sim_out_of_view"));
    out_of_view_->setVisible(settings.simulated);

    auto* side = new QVBoxLayout;
    side->addWidget(new QLabel(tr("Coverage of the picture:"), this));
    side->addWidget(coverage_);
    side->addWidget(new QLabel(tr("Accepted views:"), this));
    side->addWidget(views_, 1);
    auto* top = new QHBoxLayout;
    top->addWidget(detection_, 3);
    top->addLayout(side, 1);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(capture_);
    buttons->addWidget(accept_);
    buttons->addWidget(retake_);
    buttons->addWidget(out_of_view_);
    buttons->addStretch(1);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(top, 1);
    layout->addWidget(verdict_);
    layout->addLayout(buttons);
    setCommitPage(true);
    setButtonText(QWizard::CommitButton, tr("Compute"));

    connect(session, &CalibrationSession::viewCaptured, this, [this](const ViewReview& view) { OnCaptured(view); });
    connect(session, &CalibrationSession::viewsChanged, this,
            [this](const QStringList& names, double coverage) { OnViews(names, coverage); });
    UpdateButtons();
  }

  void initializePage() override {
    Send([min = settings_.min_views](CalibrationSession* s) { s->StartCamera(min); });
  }
  bool isComplete() const override { return !busy_ && !pending_ && accepted_ >= settings_.min_views; }
  void OnFailed(const QString& message) {
    busy_ = false;
    verdict_->setText(message);
    verdict_->setStyleSheet(kBadStyle);
    UpdateButtons();
  }

 private:
  template <typename F>
  QPushButton* Button(const QString& text, const char* name, F&& clicked) {
    auto* button = new QPushButton(text, this);
    button->setObjectName(QString::fromLatin1(name));
    connect(button, &QPushButton::clicked, this, std::forward<F>(clicked));
    return button;
  }

  template <typename F>
  void Send(F&& call) {
    busy_ = true;
    UpdateButtons();
    PostToSession(session_, [s = session_, call = std::forward<F>(call)] { call(s); });
  }

  void Capture() {
    const QString name = tr("view %1").arg(next_number_);
    verdict_->setText(tr("Capturing %1...").arg(name));
    verdict_->setStyleSheet(QString());
    Send([name, bad = out_of_view_->isChecked()](CalibrationSession* s) { s->CaptureView(name, bad); });
  }

  void OnCaptured(const ViewReview& view) {
    busy_ = false;
    pending_ = true;
    pending_accepted_ = view.accepted;
    pending_pits_ = view.pits_px;
    coverage_->SetPictureSize(view.picture.size());
    detection_->Show(view.picture, view.pits_px, view.pit_on_plane_a, view.accepted, view.reason);
    if (view.accepted) {
      verdict_->setText(tr("%1: %2 pits found; coverage with it %3 %. Accept it, or retake it.")
                            .arg(view.name).arg(view.pits_px.size()).arg(qRound(100 * view.coverage_with_view)));
      verdict_->setStyleSheet(QString());
    } else {
      verdict_->setText(tr("%1 is refused: %2. Move the target and retake it.").arg(view.name, view.reason));
      verdict_->setStyleSheet(kBadStyle);
    }
    UpdateButtons();
  }

  void OnViews(const QStringList& names, double coverage) {
    busy_ = false;
    if (pending_ && names.size() > accepted_) {
      accepted_pits_ += pending_pits_;
      ++next_number_;
    }
    pending_ = false;
    if (names.isEmpty()) accepted_pits_.clear();
    accepted_ = int(names.size());
    views_->clear();
    views_->addItems(names);
    coverage_->SetPits(accepted_pits_);
    if (verdict_->styleSheet().isEmpty())
      verdict_->setText(tr("%1 view(s) accepted, %2 needed; coverage %3 %.")
                            .arg(accepted_).arg(settings_.min_views).arg(qRound(100 * coverage)));
    UpdateButtons();
    emit completeChanged();
  }

  void UpdateButtons() {
    capture_->setEnabled(!busy_ && !pending_);
    accept_->setEnabled(!busy_ && pending_ && pending_accepted_);
    retake_->setEnabled(!busy_ && pending_);
    emit completeChanged();
  }

  CalibrationSession* session_;
  CameraWizardSettings settings_;
  DetectionView* detection_;
  CoverageMap* coverage_;
  QListWidget* views_;
  QLabel* verdict_;
  QPushButton *capture_, *accept_, *retake_;
  QCheckBox* out_of_view_;
  bool busy_ = false, pending_ = false, pending_accepted_ = false;
  int accepted_ = 0, next_number_ = 1;
  QVector<QPointF> pending_pits_, accepted_pits_;  // (the map after a retake from page 2 keeps the dropped view's cells)
};

// Page 2: the figures, and retaking a bad view.
class ResultPage : public QWizardPage {
 public:
  explicit ResultPage(CalibrationSession* session) : session_(session) {
    setTitle(tr("Camera: result"));
    setSubTitle(tr("Reprojection error of each view. A view in red is a bad view: choose it and retake it."));
    chart_ = new ResidualChart(this);
    chart_->setObjectName(QStringLiteral("view_error_chart"));
    views_ = new QListWidget(this);
    views_->setObjectName(QStringLiteral("result_views"));
    flagged_ = new QLabel(this);
    flagged_->setObjectName(QStringLiteral("flagged_views"));
    flagged_->setWordWrap(true);
    report_ = new QPlainTextEdit(this);
    report_->setObjectName(QStringLiteral("camera_report"));
    report_->setReadOnly(true);
    report_->setLineWrapMode(QPlainTextEdit::NoWrap);
    retake_ = new QPushButton(tr("Retake selected view"), this);
    retake_->setObjectName(QStringLiteral("retake_selected"));
    connect(retake_, &QPushButton::clicked, this, [this] {
      const int row = views_->currentRow();
      if (row < 0) return;
      retaking_ = true;
      PostToSession(session_, [s = session_, row] { s->RetakeView(row); });
    });
    more_views_ = new QPushButton(tr("Take more views"), this);
    more_views_->setVisible(false);
    connect(more_views_, &QPushButton::clicked, this, [this] { wizard()->back(); });
    auto* middle = new QHBoxLayout;
    middle->addWidget(views_, 1);
    middle->addWidget(report_, 2);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(retake_);
    buttons->addWidget(more_views_);
    buttons->addStretch(1);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(chart_, 1);
    layout->addWidget(flagged_);
    layout->addLayout(middle, 1);
    layout->addLayout(buttons);
    connect(session, &CalibrationSession::cameraComputed, this,
            [this](const SharedCameraResult& result, const QString& report) { OnResult(*result, report); });
    connect(session, &CalibrationSession::viewsChanged, this, [this] {
      if (!retaking_) return;
      retaking_ = false;
      wizard()->back();  // to the views page, one view fewer
    });
  }

  void initializePage() override {
    computed_ = false;
    views_->clear();
    report_->clear();
    chart_->SetBars({}, QString());
    flagged_->setText(tr("Computing the calibration..."));
    flagged_->setStyleSheet(QString());
    more_views_->setVisible(false);
    retake_->setEnabled(false);
    PostToSession(session_, [s = session_] { s->ComputeCamera(); });
  }
  bool isComplete() const override { return computed_; }
  void OnFailed(const QString& message) {
    retaking_ = false;
    flagged_->setText(message);
    flagged_->setStyleSheet(kBadStyle);
    more_views_->setVisible(!computed_);
  }

 private:
  void OnResult(const core::CameraCalibrationResult& result, const QString& report) {
    computed_ = true;
    QVector<ChartBar> bars;
    QStringList bad;
    for (const core::ViewReport& view : result.views) {
      const QString name = QString::fromStdString(view.name);
      bars.append({name, view.rms_px, view.flagged});
      auto* item = new QListWidgetItem(tr("%1: RMS %2 px%3").arg(name).arg(view.rms_px, 0, 'f', 3)
                                           .arg(view.flagged ? tr("  BAD VIEW: retake it") : QString()), views_);
      if (view.flagged) {
        item->setForeground(QColor(0xc0, 0, 0));
        bad << name;
      }
    }
    chart_->SetBars(bars, QStringLiteral("px"));
    report_->setPlainText(report);
    flagged_->setText(bad.isEmpty() ? tr("RMS %1 px over all views; no bad view.").arg(result.rms_px, 0, 'f', 3)
                                    : tr("Bad view(s): %1. Choose one and retake it.").arg(bad.join(", ")));
    flagged_->setStyleSheet(bad.isEmpty() ? QString() : kBadStyle);
    retake_->setEnabled(true);
    emit completeChanged();
  }

  CalibrationSession* session_;
  ResidualChart* chart_;
  QListWidget* views_;
  QLabel* flagged_;
  QPlainTextEdit* report_;
  QPushButton *retake_, *more_views_;
  bool computed_ = false, retaking_ = false;
};

}  // namespace

CameraCalibrationWizard::CameraCalibrationWizard(CalibrationSession* session, const CameraWizardSettings& settings,
                                                 QWidget* parent)
    : QWizard(parent) {
  setWindowTitle(tr("Camera calibration"));
  setObjectName(QStringLiteral("camera_wizard"));
  auto* views = new ViewsPage(session, settings);
  auto* result = new ResultPage(session);
  save_page_ = new SaveCalibrationPage(QStringLiteral("camera"), settings.default_path, this);
  setPage(kViewsPage, views);
  setPage(kResultPage, result);
  setPage(kSavePage, save_page_);
  connect(save_page_, &SaveCalibrationPage::saveRequested, this, [session](const QString& path) {
    PostToSession(session, [session, path] { session->SaveCamera(path); });
  });
  connect(session, &CalibrationSession::saved, save_page_, &SaveCalibrationPage::OnSaved);
  connect(session, &CalibrationSession::failed, this, [this, views, result](const QString& what, const QString& why) {
    const QString message = tr("%1 failed: %2").arg(what, why);
    if (currentPage() == views) views->OnFailed(message);
    if (currentPage() == result) result->OnFailed(message);
    if (currentPage() == save_page_) save_page_->OnFailed(message);
  });
  connect(this, &QWizard::finished, this, [session] { PostToSession(session, [session] { session->Finish(); }); });
  resize(900, 640);
}

}  // namespace colorscan::ui
