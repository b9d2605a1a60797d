#pragma once
// Lasso deletion: with the tool on, a left drag draws a closed outline over the view (the
// camera does not move); on release the outline is handed on (lassoClosed) and whoever owns
// the cloud deletes the points inside it.

#include <vector>

#include <QObject>
#include <QPointF>

class QWidget;

namespace colorscan::ui {

class VtkViewport;

class LassoTool : public QObject {
  Q_OBJECT

 public:
  explicit LassoTool(VtkViewport* viewport, QObject* parent = nullptr);  // viewport outlives it

  void SetEnabled(bool enabled);
  bool enabled() const { return enabled_; }
  const std::vector<QPointF>& outline() const { return outline_; }

 signals:
  // The outline in viewport widget coordinates (device-independent pixels), >= 3 points.
  void lassoClosed(const std::vector<QPointF>& outline);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  VtkViewport* viewport_;
  QWidget* overlay_;  // draws the outline; a child of the viewport
  bool enabled_ = false;
  bool drawing_ = false;
  std::vector<QPointF> outline_;
};

}  // namespace colorscan::ui
