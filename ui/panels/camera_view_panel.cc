#include "ui/panels/camera_view_panel.h"

#include <QLabel>
#include <QPainter>
#include <QVBoxLayout>

namespace colorscan::ui {
namespace {

const QColor kLineColor(0, 255, 80);

// Draws `picture` into `target` keeping its aspect ratio, the line over it.
void Draw(QPainter& painter, const QRect& target, const LivePicture& picture) {
  painter.fillRect(target, Qt::black);
  if (picture.image.isNull()) return;
  const QSize fitted = picture.image.size().scaled(target.size(), Qt::KeepAspectRatio);
  const QRect area(target.topLeft() + QPoint((target.width() - fitted.width()) / 2,
                                             (target.height() - fitted.height()) / 2),
                   fitted);
  painter.setRenderHint(QPainter::SmoothPixmapTransform);
  painter.drawImage(area, picture.image);
  if (picture.line_px.isEmpty()) return;
  const double scale = static_cast<double>(area.width()) / picture.image.width();
  painter.setPen(QPen(kLineColor, 1.5));
  // Pixel centres at integers (core/laserline): + 0.5 to reach the drawn pixel's centre.
  for (const QPointF& sample : picture.line_px) {
    const QPointF at = area.topLeft() + (sample + QPointF(0.5, 0.5)) * scale;
    painter.drawLine(at - QPointF(2, 0), at + QPointF(2, 0));
  }
}

}  // namespace

class PictureCanvas : public QWidget {
 public:
  PictureCanvas(const LivePicture* picture, QWidget* parent) : QWidget(parent), picture_(picture) {
    setMinimumSize(160, 128);
  }

 protected:
  void paintEvent(QPaintEvent*) override {
    QPainter painter(this);
    Draw(painter, rect(), *picture_);
  }

 private:
  const LivePicture* picture_;
};

CameraViewPanel::CameraViewPanel(QWidget* parent) : QWidget(parent) {
  auto* layout = new QVBoxLayout(this);
  canvas_ = new PictureCanvas(&picture_, this);
  caption_ = new QLabel(tr("No picture yet"), this);
  caption_->setObjectName(QStringLiteral("camera_caption"));
  layout->addWidget(canvas_, 1);
  layout->addWidget(caption_);
}

void CameraViewPanel::ShowPicture(const LivePicture& picture) {
  picture_ = picture;
  QString text = picture.laser
                     ? tr("Laser picture, step %1: line found on %2 rows").arg(picture.step).arg(picture.line_px.size())
                     : tr("Color picture");
  if (picture.saturated_px > 0) {
    text += tr(", %1 saturated pixels (magenta)").arg(picture.saturated_px);
  } else {
    text += tr(", nothing saturated");
  }
  caption_->setText(text);
  canvas_->update();
}

QString CameraViewPanel::caption() const { return caption_->text(); }

QImage CameraViewPanel::Render(QSize size) const {
  QImage image(size, QImage::Format_RGB32);
  QPainter painter(&image);
  Draw(painter, image.rect(), picture_);
  return image;
}

}  // namespace colorscan::ui
