#include "ui/viewport/measure_tool.h"

#include <QEvent>

#include "ui/viewport/cloud_view.h"
#include "ui/viewport/scene_overlay.h"
#include "ui/viewport/vtk_viewport.h"

namespace colorscan::ui {
namespace {

QString Coordinates(const Eigen::Vector3f& p) {
  return QStringLiteral("x %1  y %2  z %3 mm")
      .arg(p.x(), 0, 'f', 2).arg(p.y(), 0, 'f', 2).arg(p.z(), 0, 'f', 2);
}

}  // namespace

MeasureTool::MeasureTool(VtkViewport* viewport, const CloudView* cloud, SceneOverlay* overlay,
                         QObject* parent)
    : QObject(parent), viewport_(viewport), cloud_(cloud), overlay_(overlay) {
  viewport_->installEventFilter(this);
}

void MeasureTool::SetEnabled(bool enabled) {
  enabled_ = enabled;
  viewport_->setCursor(enabled ? Qt::CrossCursor : Qt::ArrowCursor);
}

bool MeasureTool::PickAt(QPointF position) {
  const std::optional<std::size_t> index = cloud_->PickPoint(position);
  if (!index) return false;
  if (picks_mm_.size() >= 2) picks_mm_.clear();
  picks_mm_.push_back(cloud_->cloud().positions_mm[*index]);
  overlay_->SetMarkers(picks_mm_);
  emit measured(text());
  return true;
}

void MeasureTool::Clear() {
  picks_mm_.clear();
  overlay_->SetMarkers(picks_mm_);
  emit measured(text());
}

std::optional<double> MeasureTool::distance_mm() const {
  if (picks_mm_.size() != 2) return std::nullopt;
  return (picks_mm_[1] - picks_mm_[0]).cast<double>().norm();
}

QString MeasureTool::text() const {
  if (picks_mm_.empty()) return tr("Click a point to measure");
  if (picks_mm_.size() == 1) return tr("Point: %1").arg(Coordinates(picks_mm_[0]));
  const Eigen::Vector3f d = picks_mm_[1] - picks_mm_[0];
  return tr("Distance %1 mm (dx %2, dy %3, dz %4)")
      .arg(*distance_mm(), 0, 'f', 2).arg(d.x(), 0, 'f', 2).arg(d.y(), 0, 'f', 2).arg(d.z(), 0, 'f', 2);
}

bool MeasureTool::eventFilter(QObject* watched, QEvent* event) {
  if (watched != viewport_ || !enabled_) return false;
  if (const std::optional<QPointF> click = clicks_.Feed(event)) PickAt(*click);
  return false;  // the viewport (VTK's camera style) still sees every event
}

}  // namespace colorscan::ui
