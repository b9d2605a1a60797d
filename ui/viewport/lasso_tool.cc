#include "ui/viewport/lasso_tool.h"

#include <QEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPolygonF>
#include <QWidget>

#include "ui/viewport/vtk_viewport.h"

namespace colorscan::ui {
namespace {

// A transparent widget over the viewport that draws the outline being drawn.
class LassoOverlay : public QWidget {
 public:
  LassoOverlay(const std::vector<QPointF>* outline, QWidget* parent) : QWidget(parent), outline_(outline) {
    setAttribute(Qt::WA_TransparentForMouseEvents);
    setAttribute(Qt::WA_NoSystemBackground);
  }

 protected:
  void paintEvent(QPaintEvent*) override {
    if (outline_->size() < 2) return;
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setPen(QPen(QColor(255, 220, 0), 1.5, Qt::DashLine));
    painter.setBrush(QColor(255, 220, 0, 40));
    painter.drawPolygon(QPolygonF(QList<QPointF>(outline_->begin(), outline_->end())));
  }

 private:
  const std::vector<QPointF>* outline_;
};

}  // namespace

LassoTool::LassoTool(VtkViewport* viewport, QObject* parent)
    : QObject(parent), viewport_(viewport), overlay_(new LassoOverlay(&outline_, viewport)) {
  overlay_->hide();
  viewport_->installEventFilter(this);
}

void LassoTool::SetEnabled(bool enabled) {
  enabled_ = enabled;
  drawing_ = false;
  outline_.clear();
  overlay_->setVisible(enabled);
  overlay_->setGeometry(viewport_->rect());
  overlay_->update();
  viewport_->setCursor(enabled ? Qt::CrossCursor : Qt::ArrowCursor);
}

bool LassoTool::eventFilter(QObject* watched, QEvent* event) {
  if (watched != viewport_) return false;
  if (event->type() == QEvent::Resize) overlay_->setGeometry(viewport_->rect());
  if (!enabled_) return false;
  switch (event->type()) {
    case QEvent::MouseButtonPress: {
      const auto* mouse = static_cast<QMouseEvent*>(event);
      if (mouse->button() != Qt::LeftButton) return false;
      drawing_ = true;
      outline_ = {mouse->position()};
      return true;  // the camera stays where it is
    }
    case QEvent::MouseMove:
      if (!drawing_) return false;
      outline_.push_back(static_cast<QMouseEvent*>(event)->position());
      overlay_->update();
      return true;
    case QEvent::MouseButtonRelease: {
      if (!drawing_) return false;
      drawing_ = false;
      const std::vector<QPointF> closed = outline_;
      outline_.clear();
      overlay_->update();
      if (closed.size() >= 3) emit lassoClosed(closed);
      return true;
    }
    default:
      return false;
  }
}

}  // namespace colorscan::ui
