#include "ui/calibration/color_calibration_wizard.h"

#include <QCheckBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include "ui/calibration/calibration_charts.h"
#include "ui/calibration/color_chart_view.h"
#include "ui/calibration/save_calibration_page.h"
#include "ui/rig/color_session.h"

namespace colorscan::ui {
namespace {

const QString kBadStyle = QString::fromLatin1(kBadTextStyle);

QTableWidgetItem* ColorCell(const QColor& color) {
  auto* item = new QTableWidgetItem(QStringLiteral("%1 %2 %3").arg(color.red()).arg(color.green()).arg(color.blue()));
  item->setBackground(color);
  item->setForeground(color.lightness() > 128 ? Qt::black : Qt::white);
  return item;
}

QTableWidgetItem* NumberCell(double value) {
  auto* item = new QTableWidgetItem(QString::number(value, 'f', 2));
  item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  return item;
}

// Page 1: the chart's picture, what was found, each patch's error; Retake or Accept.
class ChartPage : public QWizardPage {
 public:
  ChartPage(ColorSession* session, const ColorWizardSettings& settings) : session_(session) {
    setTitle(tr("Color: the 24-patch chart"));
    setSubTitle(tr("Hold the chart flat where the object lies, facing the camera, whole in the picture and lit by "
                   "the scanner's light (laser off). Capture it, or load a photograph of it taken on this rig."));
    setCommitPage(true);
    setButtonText(QWizard::CommitButton, tr("Accept"));
    BuildControls(settings);
    BuildLayout();
    connect(session, &ColorSession::captured, this, [this](const ColorReview& review) { OnCaptured(review); });
    connect(session, &ColorSession::retaken, this, [this] { OnRetaken(); });
  }

  bool isComplete() const override { return accepted_ && !busy_; }
  void OnFailed(const QString& message) {
    busy_ = false;
    ShowVerdict(message, true);
    SetButtons();
  }

 private:
  void BuildControls(const ColorWizardSettings& settings) {
    capture_ = Button(tr("Capture from camera"), "capture_chart", [this] { Capture(); });
    photo_path_ = new QLineEdit(this);
    photo_path_->setObjectName(QStringLiteral("chart_photo_path"));
    photo_path_->setPlaceholderText(tr("a photograph of the chart (PNG or JPEG)"));
    browse_ = Button(tr("Browse..."), "chart_photo_browse", [this] { Browse(); });
    load_ = Button(tr("Load photograph"), "load_chart", [this] { Load(); });
    retake_ = Button(tr("Retake"), "retake_chart", [this] { Retake(); });
    out_of_view_ = new QCheckBox(tr("Simulator: hold the chart partly out of view"), this);
    out_of_view_->setObjectName(QStringLiteral("sim_chart_out_of_view"));
    out_of_view_->setVisible(settings.simulated);
    view_ = new ColorChartView(this);
    view_->setObjectName(QStringLiteral("chart_view"));
    verdict_ = new QLabel(tr("Hold the chart in view and press Capture, or load a photograph."), this);
    verdict_->setObjectName(QStringLiteral("chart_verdict"));
    verdict_->setWordWrap(true);
    table_ = new QTableWidget(0, 5, this);
    table_->setObjectName(QStringLiteral("patch_errors"));
    table_->setHorizontalHeaderLabels({tr("Patch"), tr("Reference"), tr("Corrected"), tr("Before"), tr("After")});
    table_->setToolTip(tr("Each patch's error (8-bit sRGB RMS) with the calibration's colors as they were, and "
                          "with the chart's correction"));
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->verticalHeader()->setVisible(false);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    SetButtons();
  }

  void BuildLayout() {
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(capture_);
    buttons->addWidget(retake_);
    buttons->addWidget(out_of_view_);
    buttons->addStretch(1);
    auto* photo = new QHBoxLayout;
    photo->addWidget(photo_path_, 1);
    photo->addWidget(browse_);
    photo->addWidget(load_);
    auto* body = new QHBoxLayout;
    body->addWidget(view_, 3);
    body->addWidget(table_, 2);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(buttons);
    layout->addLayout(photo);
    layout->addLayout(body, 1);
    layout->addWidget(verdict_);
  }

  template <typename F>
  QPushButton* Button(const QString& text, const char* name, F&& clicked) {
    auto* button = new QPushButton(text, this);
    button->setObjectName(QString::fromLatin1(name));
    connect(button, &QPushButton::clicked, this, std::forward<F>(clicked));
    return button;
  }

  void SetButtons() {
    const bool placing = !busy_ && !captured_;
    capture_->setEnabled(placing);
    load_->setEnabled(placing);
    browse_->setEnabled(placing);
    retake_->setEnabled(!busy_ && captured_);
    emit completeChanged();
  }

  void Begin(const QString& text) {
    busy_ = true;
    ShowVerdict(text, false);
    SetButtons();
  }

  void Capture() {
    Begin(tr("Taking a picture..."));
    PostToSession([s = session_, out = out_of_view_->isChecked()] { s->Capture(out); });
  }

  void Browse() {
    const QString chosen = QFileDialog::getOpenFileName(this, tr("Photograph of the chart"), photo_path_->text(),
                                                        tr("Pictures (*.png *.jpg *.jpeg)"));
    if (!chosen.isEmpty()) photo_path_->setText(chosen);
  }

  void Load() {
    const QString path = photo_path_->text().trimmed();
    if (path.isEmpty()) return ShowVerdict(tr("Choose a photograph of the chart first."), true);
    Begin(tr("Reading %1...").arg(path));
    PostToSession([s = session_, path] { s->Load(path); });
  }

  void Retake() {
    Begin(tr("Retaking..."));
    PostToSession([s = session_] { s->Retake(); });
  }

  template <typename F>
  void PostToSession(F&& call) {
    QMetaObject::invokeMethod(session_, std::forward<F>(call), Qt::QueuedConnection);
  }

  void OnCaptured(const ColorReview& review) {
    busy_ = false;
    captured_ = true;
    accepted_ = review.accepted;
    view_->Show(review);
    FillTable(review);
    if (review.accepted)
      ShowVerdict(tr("%1: the chart was found, %2 patches measured. Error over them (8-bit sRGB RMS): %3 before, "
                     "%4 after the correction. Accept keeps it; Retake drops it.")
                      .arg(review.source).arg(review.patches.size())
                      .arg(review.rms_before, 0, 'f', 2).arg(review.rms_after, 0, 'f', 2),
                  false);
    else
      ShowVerdict(tr("Refused: %1. Move the chart (whole in view, nothing covering it) and retake.").arg(review.reason),
                  true);
    SetButtons();
  }

  void OnRetaken() {
    busy_ = false;
    captured_ = false;
    accepted_ = false;
    view_->Clear();
    table_->setRowCount(0);
    ShowVerdict(tr("Hold the chart in view and press Capture, or load a photograph."), false);
    SetButtons();
  }

  void FillTable(const ColorReview& review) {
    table_->setRowCount(int(review.patches.size()));
    for (int i = 0; i < review.patches.size(); ++i) {
      const ColorPatchRow& row = review.patches[i];
      table_->setItem(i, 0, new QTableWidgetItem(row.name));
      table_->setItem(i, 1, ColorCell(row.reference));
      table_->setItem(i, 2, ColorCell(row.corrected));
      table_->setItem(i, 3, NumberCell(row.before_rms));
      table_->setItem(i, 4, NumberCell(row.after_rms));
    }
  }

  void ShowVerdict(const QString& text, bool bad) {
    verdict_->setText(text);
    verdict_->setStyleSheet(bad ? kBadStyle : QString());
  }

  ColorSession* session_;
  QPushButton *capture_, *browse_, *load_, *retake_;
  QLineEdit* photo_path_;
  QCheckBox* out_of_view_;
  ColorChartView* view_;
  QLabel* verdict_;
  QTableWidget* table_;
  bool busy_ = false, captured_ = false, accepted_ = false;
};

}  // namespace

ColorCalibrationWizard::ColorCalibrationWizard(ColorSession* session, const ColorWizardSettings& settings,
                                               QWidget* parent)
    : QWizard(parent) {
  setWindowTitle(tr("Color calibration"));
  setObjectName(QStringLiteral("color_wizard"));
  auto* chart = new ChartPage(session, settings);
  save_page_ = new SaveCalibrationPage(QStringLiteral("color"), settings.default_path, this);
  setPage(kChartPage, chart);
  setPage(kSavePage, save_page_);
  connect(save_page_, &SaveCalibrationPage::saveRequested, this, [session](const QString& path) {
    QMetaObject::invokeMethod(session, [session, path] { session->AcceptAndSave(path); }, Qt::QueuedConnection);
  });
  connect(session, &ColorSession::saved, save_page_, &SaveCalibrationPage::OnSaved);
  connect(session, &ColorSession::failed, this, [this, chart](const QString& what, const QString& why) {
    const QString message = tr("%1 failed: %2").arg(what, why);
    if (currentPage() == chart) chart->OnFailed(message);
    if (currentPage() == save_page_) save_page_->OnFailed(message);
  });
  QMetaObject::invokeMethod(session, [session] { session->Start(); }, Qt::QueuedConnection);
  connect(this, &QWizard::finished, this,
          [session] { QMetaObject::invokeMethod(session, [session] { session->Finish(); }, Qt::QueuedConnection); });
  resize(980, 640);
}

}  // namespace colorscan::ui
