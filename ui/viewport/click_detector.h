#pragma once
// Telling a click from a drag in the viewport: a left press and release within a few pixels
// is a click (a pick); anything farther is a drag, which turns the camera. Tools that pick
// points feed it the viewport's mouse events.

#include <optional>

#include <QEvent>
#include <QMouseEvent>
#include <QPointF>

namespace colorscan::ui {

class ClickDetector {
 public:
  static constexpr double kSlopPx = 4.0;  // a press and release further apart is a drag

  // Where the click was (widget coordinates) when `event` ends one, else nullopt.
  std::optional<QPointF> Feed(const QEvent* event) {
    if (event->type() == QEvent::MouseButtonPress) {
      const auto* mouse = static_cast<const QMouseEvent*>(event);
      if (mouse->button() == Qt::LeftButton) press_at_ = mouse->position();
    } else if (event->type() == QEvent::MouseButtonRelease && press_at_) {
      const auto* mouse = static_cast<const QMouseEvent*>(event);
      const QPointF moved = mouse->position() - *press_at_;
      press_at_.reset();
      if (mouse->button() == Qt::LeftButton && moved.manhattanLength() <= kSlopPx) return mouse->position();
    }
    return std::nullopt;
  }

 private:
  std::optional<QPointF> press_at_;
};

}  // namespace colorscan::ui
