#pragma once
// Measuring on the model: with the tool on, a click (a press and release without a drag)
// picks the point under the mouse; the first pick shows its coordinates, the second the
// distance to the first, the third starts a new measurement. Drags still turn the camera.

#include <optional>
#include <vector>

#include <Eigen/Core>
#include <QObject>
#include <QPointF>
#include <QString>

#include "ui/viewport/click_detector.h"

namespace colorscan::ui {

class CloudView;
class SceneOverlay;
class VtkViewport;

class MeasureTool : public QObject {
  Q_OBJECT

 public:
  // All three must outlive the tool.
  MeasureTool(VtkViewport* viewport, const CloudView* cloud, SceneOverlay* overlay,
              QObject* parent = nullptr);

  void SetEnabled(bool enabled);
  bool enabled() const { return enabled_; }

  // Picks at `position` (viewport widget coordinates); false when no point is there.
  bool PickAt(QPointF position);
  void Clear();

  const std::vector<Eigen::Vector3f>& picks_mm() const { return picks_mm_; }
  std::optional<double> distance_mm() const;
  // "x 1.23  y 4.56  z 7.89 mm" or "distance 12.34 mm (dx .., dy .., dz ..)".
  QString text() const;

 signals:
  void measured(const QString& text);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  VtkViewport* viewport_;
  const CloudView* cloud_;
  SceneOverlay* overlay_;
  bool enabled_ = false;
  ClickDetector clicks_;
  std::vector<Eigen::Vector3f> picks_mm_;
};

}  // namespace colorscan::ui
