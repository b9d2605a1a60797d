#include "ui/calibration/calibration_charts.h"

#include <algorithm>

#include <QPainter>

namespace colorscan::ui {
namespace {

const QColor kGoodBar(70, 130, 200);
const QColor kBadBar(220, 40, 40);
const QColor kPlaneA(40, 220, 60);
const QColor kPlaneB(60, 160, 255);

}  // namespace

QRectF FittedRect(QSizeF picture, const QRectF& area) {
  const QSizeF scaled = picture.scaled(area.size(), Qt::KeepAspectRatio);
  return {area.center() - QPointF(scaled.width() / 2, scaled.height() / 2), scaled};
}

ResidualChart::ResidualChart(QWidget* parent) : QWidget(parent) { setMinimumHeight(120); }

void ResidualChart::SetBars(const QVector<ChartBar>& bars, const QString& unit) {
  bars_ = bars;
  unit_ = unit;
  update();
}

void ResidualChart::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.fillRect(rect(), palette().base());
  if (bars_.isEmpty()) return;
  double top = 0;
  for (const ChartBar& bar : bars_) top = std::max(top, bar.value);
  if (!(top > 0)) top = 1;
  const QFontMetrics metrics(font());
  const int label_height = metrics.height() + 4;
  const QString top_label = QString("%1 %2").arg(top, 0, 'f', 3).arg(unit_);
  const QRectF plot = QRectF(rect()).adjusted(metrics.horizontalAdvance(top_label) + 8, label_height, -4, -label_height);
  painter.setPen(palette().text().color());
  painter.drawText(QRectF(0, plot.top() - label_height, plot.left() - 4, label_height), Qt::AlignRight | Qt::AlignVCenter,
                   top_label);
  painter.drawText(QRectF(0, plot.bottom() - label_height / 2.0, plot.left() - 4, label_height),
                   Qt::AlignRight | Qt::AlignVCenter, QString("0 %1").arg(unit_));
  painter.drawLine(plot.bottomLeft(), plot.bottomRight());
  const double slot = plot.width() / bars_.size();
  // Names are written under the bars when there is room, always under flagged ones.
  const bool room_for_names = slot > metrics.horizontalAdvance("view 10") + 4;
  for (int i = 0; i < bars_.size(); ++i) {
    const ChartBar& bar = bars_[i];
    const double height = plot.height() * bar.value / top;
    const QRectF r(plot.left() + i * slot + slot * 0.15, plot.bottom() - height, slot * 0.7, height);
    painter.fillRect(r, bar.flagged ? kBadBar : kGoodBar);
    if (room_for_names || bar.flagged) {
      painter.setPen(bar.flagged ? kBadBar : palette().text().color());
      painter.drawText(QRectF(plot.left() + i * slot - slot, plot.bottom() + 2, 3 * slot, label_height),
                       Qt::AlignHCenter | Qt::AlignTop, bar.name);
    }
  }
}

DetectionView::DetectionView(QWidget* parent) : QWidget(parent) { setMinimumSize(240, 190); }

void DetectionView::Show(const QImage& picture, const QVector<QPointF>& pits_px, const QVector<bool>& on_plane_a,
                         bool accepted, const QString& reason) {
  picture_ = picture;
  pits_ = pits_px;
  on_plane_a_ = on_plane_a;
  accepted_ = accepted;
  reason_ = reason;
  update();
}

QImage DetectionView::Render(QSize size) const {
  QImage image(size, QImage::Format_RGB32);
  image.fill(Qt::black);
  QPainter painter(&image);
  if (picture_.isNull()) return image;
  const QRectF target = FittedRect(picture_.size(), QRectF(QPointF(0, 0), QSizeF(size)));
  painter.drawImage(target, picture_);
  const double scale = target.width() / picture_.width();
  const double radius = std::max(3.0, 8 * scale);  // about a pit's size at the rig's distance
  painter.setRenderHint(QPainter::Antialiasing);
  for (int i = 0; i < pits_.size(); ++i) {
    painter.setPen(QPen(on_plane_a_.value(i) ? kPlaneA : kPlaneB, 2));
    painter.drawEllipse(target.topLeft() + pits_[i] * scale, radius, radius);
  }
  if (!accepted_) {
    painter.setPen(QPen(kBadBar, 6));
    painter.drawRect(target.adjusted(3, 3, -3, -3));
    painter.drawText(target.adjusted(10, 10, -10, -10), Qt::AlignTop | Qt::AlignLeft | Qt::TextWordWrap, reason_);
  }
  return image;
}

void DetectionView::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  painter.drawImage(0, 0, Render(size()));
}

CoverageMap::CoverageMap(QWidget* parent) : QWidget(parent) { setMinimumSize(120, 96); }

void CoverageMap::SetPits(const QVector<QPointF>& pits_px) {
  covered_.fill(false);
  for (const QPointF& p : pits_px) {
    const int x = std::clamp(int(p.x() * kCells / picture_size_.width()), 0, kCells - 1);
    const int y = std::clamp(int(p.y() * kCells / picture_size_.height()), 0, kCells - 1);
    covered_[y * kCells + x] = true;
  }
  update();
}

int CoverageMap::covered_cells() const { return int(std::count(covered_.begin(), covered_.end(), true)); }

void CoverageMap::paintEvent(QPaintEvent*) {
  QPainter painter(this);
  const QRectF area = FittedRect(QSizeF(picture_size_), QRectF(rect()).adjusted(1, 1, -1, -1));
  const double w = area.width() / kCells, h = area.height() / kCells;
  for (int y = 0; y < kCells; ++y)
    for (int x = 0; x < kCells; ++x) {
      const QRectF cell(area.left() + x * w, area.top() + y * h, w, h);
      painter.fillRect(cell, covered_[y * kCells + x] ? kPlaneA.darker(130) : palette().base().color());
      painter.setPen(palette().mid().color());
      painter.drawRect(cell);
    }
}

}  // namespace colorscan::ui
