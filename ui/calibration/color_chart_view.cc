#include "ui/calibration/color_chart_view.h"

#include <QPainter>

#include "ui/calibration/calibration_charts.h"

namespace colorscan::ui {
namespace {

const QColor kMeasured(40, 220, 60);
const QColor kLeftOut(220, 40, 40);
const QColor kUnderline(0, 0, 0);

}  // namespace

ColorChartView::ColorChartView(QWidget* parent) : QWidget(parent) { setMinimumSize(240, 190); }

void ColorChartView::Show(const ColorReview& review) {
  review_ = review;
  update();
}

void ColorChartView::Clear() { Show(ColorReview{}); }

QImage ColorChartView::Render(QSize size) const {
  QImage image(size, QImage::Format_RGB32);
  image.fill(Qt::black);
  if (review_.picture.isNull()) return image;
  QPainter painter(&image);
  const QRectF target = FittedRect(review_.picture.size(), QRectF(QPointF(0, 0), QSizeF(size)));
  painter.drawImage(target, review_.picture);
  const double scale = target.width() / review_.picture.width();
  painter.setRenderHint(QPainter::Antialiasing);
  for (int i = 0; i < review_.patch_outlines_px.size(); ++i) {
    QPolygonF outline;
    for (const QPointF& p : review_.patch_outlines_px[i]) outline << target.topLeft() + p * scale;
    painter.setPen(QPen(kUnderline, 4));
    painter.drawPolygon(outline);
    painter.setPen(QPen(review_.patch_measured.value(i) ? kMeasured : kLeftOut, 2));
    painter.drawPolygon(outline);
  }
  if (!review_.accepted) {
    painter.setPen(QPen(kLeftOut, 6));
    painter.drawRect(target.adjusted(3, 3, -3, -3));
    painter.drawText(target.adjusted(10, 10, -10, -10), Qt::AlignTop | Qt::AlignLeft | Qt::TextWordWrap,
                     review_.reason);
  }
  return image;
}

void ColorChartView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.drawImage(0, 0, Render(size()));
}

}  // namespace colorscan::ui
