#include "ui/rig/color_session.h"

#include <algorithm>
#include <exception>

#include <QFile>

#include "app/calibration/color_calibration.h"
#include "app/calibration/color_wizard.h"
#include "core/calibration/color_correction.h"
#include "core/calibration/picture_files.h"
#include "core/common/errors.h"
#include "hardware/rig.h"
#include "ui/rig/rig_controller.h"

namespace colorscan::ui {
namespace {

std::string Local(const QString& path) { return QFile::encodeName(path).toStdString(); }

QImage ToQImage(const core::Image8& rgb) {
  const QImage view(rgb.pixels.data(), rgb.width, rgb.height, rgb.width * 3, QImage::Format_RGB888);
  return view.copy();  // owns its pixels: the capture may go before the page draws it
}

QColor Srgb(const Eigen::Vector3d& v) {
  auto c = [](double x) { return int(std::clamp(x + 0.5, 0.0, 255.0)); };
  return QColor(c(v[0]), c(v[1]), c(v[2]));
}

// The patch's corners in the picture, through the detection's chart-to-image homography.
QPolygonF PatchOutline(const core::ColorChart& chart, const Eigen::Matrix3d& image_from_chart, int row, int column) {
  const Eigen::Vector2d corner = chart.PatchCornerMm(row, column);
  QPolygonF outline;
  for (const auto& [dx, dy] : {std::pair{0, 0}, std::pair{1, 0}, std::pair{1, 1}, std::pair{0, 1}}) {
    const Eigen::Vector3d h = image_from_chart * Eigen::Vector3d(corner.x() + dx * chart.patch_mm,
                                                                 corner.y() + dy * chart.patch_mm, 1);
    outline << QPointF(h.x() / h.z(), h.y() / h.z());
  }
  return outline;
}

}  // namespace

ColorReview ToColorReview(const app::ColorCapture& capture, const app::ColorWizard& wizard) {
  ColorReview review;
  review.source = QString::fromStdString(capture.source);
  review.picture = ToQImage(capture.rgb);
  review.accepted = capture.accepted;
  review.reason = QString::fromStdString(capture.reason);
  const core::ColorChartDetection& detection = capture.result.detection;
  const core::ColorChart& chart = wizard.chart();
  if (detection.found) {
    for (int r = 0; r < chart.rows; ++r)
      for (int c = 0; c < chart.columns; ++c) {
        review.patch_outlines_px.append(PatchOutline(chart, detection.image_from_chart, r, c));
        review.patch_measured.append(detection.patch_dn[std::size_t(r * chart.columns + c)].allFinite());
      }
  }
  if (!capture.accepted) return review;
  const std::vector<core::PatchError>& after = capture.result.fit.patches;
  for (std::size_t i = 0; i < after.size() && i < capture.before.size(); ++i)
    review.patches.append({QString::fromStdString(after[i].name), Srgb(after[i].reference_srgb),
                           Srgb(after[i].corrected_srgb), capture.before[i].rms, after[i].rms});
  review.rms_before = core::RmsOf(capture.before);
  review.rms_after = capture.result.fit.rms;
  review.report = QString::fromStdString(app::ColorCalibrationReport(capture.result));
  return review;
}

ColorSession::ColorSession(RigController* controller, QObject* parent) : QObject(parent), controller_(controller) {
  qRegisterMetaType<ColorReview>();
}

ColorSession::~ColorSession() = default;

// A failure becomes failed(what, reason); the engine stays where it was.
template <typename F>
void ColorSession::Try(const QString& what, F&& work) {
  try {
    work();
  } catch (const std::exception& error) {
    emit failed(what, QString::fromStdString(error.what()));
  }
}

app::ColorWizard& ColorSession::Wizard() {
  if (!wizard_) throw core::InputError("the color wizard has not been started");
  return *wizard_;
}

void ColorSession::Start() {
  Try(tr("Start color calibration"), [&] {
    wizard_ = std::make_unique<app::ColorWizard>(controller_->calibration(), core::ColorChartByName("colorchecker24"));
  });
}

void ColorSession::Capture(bool sim_partly_out_of_view) {
  Try(tr("Capture"), [&] {
    hw::Rig* rig = controller_->rig_in_thread();
    if (rig == nullptr) throw core::InputError("no rig is open: load a photograph of the chart instead");
    app::ColorWizard& wizard = Wizard();
    const app::SimChartInView held(
        *rig, wizard.chart(), sim_partly_out_of_view ? app::SimChartHold::kPartlyOutOfView : app::SimChartHold::kInView);
    emit captured(ToColorReview(wizard.Capture(*rig), wizard));
  });
}

void ColorSession::Load(const QString& path) {
  Try(tr("Load %1").arg(path), [&] {
    app::ColorWizard& wizard = Wizard();
    const core::Image8 picture = core::ReadPictureRgb(Local(path));
    emit captured(ToColorReview(wizard.Load(picture, core::PixelFormat::kRgb8, Local(path)), wizard));
  });
}

void ColorSession::Retake() {
  Try(tr("Retake"), [&] {
    Wizard().Retake();
    emit retaken();
  });
}

void ColorSession::AcceptAndSave(const QString& path) {
  Try(tr("Save color calibration"), [&] {
    app::ColorWizard& wizard = Wizard();
    if (wizard.state() == app::ColorWizardState::kReviewCapture) wizard.Accept();
    const core::Calibration calibration = wizard.Save(Local(path));
    controller_->UseCalibration(calibration, Local(path));
    emit saved(QStringLiteral("color"), path);
  });
}

void ColorSession::Finish() { wizard_.reset(); }

}  // namespace colorscan::ui
