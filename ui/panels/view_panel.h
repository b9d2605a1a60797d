#pragma once
// The view panel, for inspecting a model: shading (color, normal, curvature, per frame),
// points and/or mesh, point size, the standard views, and the clipping box (only what is
// inside is drawn and can be picked; "Crop" keeps only that).

#include <array>

#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;

namespace colorscan::ui {

class CloudView;
enum class Shading;  // ui/viewport/cloud_view.h
class SceneOverlay;
class VtkViewport;

class ViewPanel : public QWidget {
  Q_OBJECT

 public:
  ViewPanel(VtkViewport* viewport, CloudView* cloud, SceneOverlay* overlay,
            QWidget* parent = nullptr);

  // After a new cloud: which shadings it can show, the clipping box reset to its bounds.
  void CloudChanged();
  void SetClipEnabled(bool enabled);
  void SetClipRange(int axis, double min_mm, double max_mm);
  void SetMeasureText(const QString& text);
  // Chooses the shading (as the user would in the list); one the cloud cannot show is ignored.
  void SetShading(Shading shading);

 signals:
  // The user asked to keep only the points inside the box.
  void cropRequested();
  void styleChanged();

 private:
  QWidget* BuildStyleBox();
  QWidget* BuildClipBox();
  void ApplyStyle();
  void ApplyClip();

  VtkViewport* viewport_;
  CloudView* cloud_;
  SceneOverlay* overlay_;
  QComboBox* shading_ = nullptr;
  QDoubleSpinBox* point_size_ = nullptr;
  QCheckBox* show_points_ = nullptr;
  QCheckBox* show_mesh_ = nullptr;
  QCheckBox* clip_enabled_ = nullptr;
  std::array<QDoubleSpinBox*, 6> clip_ = {};  // x min, x max, y min, ...
  QLabel* measure_ = nullptr;
  bool updating_ = false;
};

}  // namespace colorscan::ui
