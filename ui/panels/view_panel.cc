#include "ui/panels/view_panel.h"

#include <cmath>
#include <optional>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QStandardItemModel>
#include <QVBoxLayout>

#include "ui/viewport/cloud_view.h"
#include "ui/viewport/scene_overlay.h"
#include "ui/viewport/vtk_viewport.h"

namespace colorscan::ui {

ViewPanel::ViewPanel(VtkViewport* viewport, CloudView* cloud, SceneOverlay* overlay,
                     QWidget* parent)
    : QWidget(parent), viewport_(viewport), cloud_(cloud), overlay_(overlay) {
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(BuildStyleBox());
  layout->addWidget(BuildClipBox());
  measure_ = new QLabel(tr("Measure (M): click two points"), this);
  measure_->setObjectName(QStringLiteral("measure_text"));
  measure_->setWordWrap(true);
  measure_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  layout->addWidget(measure_);
  layout->addStretch(1);
  CloudChanged();
}

QWidget* ViewPanel::BuildStyleBox() {
  auto* box = new QGroupBox(tr("Display"), this);
  auto* form = new QFormLayout(box);
  shading_ = new QComboBox(box);
  shading_->setObjectName(QStringLiteral("shading"));
  shading_->addItem(tr("Color"), static_cast<int>(Shading::kColor));
  shading_->addItem(tr("Normal"), static_cast<int>(Shading::kNormal));
  shading_->addItem(tr("Curvature"), static_cast<int>(Shading::kCurvature));
  shading_->addItem(tr("Frame"), static_cast<int>(Shading::kFrame));
  connect(shading_, &QComboBox::currentIndexChanged, this, &ViewPanel::ApplyStyle);
  form->addRow(tr("Shading"), shading_);
  point_size_ = new QDoubleSpinBox(box);
  point_size_->setObjectName(QStringLiteral("point_size"));
  point_size_->setRange(1, 64);
  point_size_->setDecimals(0);
  point_size_->setValue(cloud_->style().point_size_px);
  point_size_->setSuffix(tr(" px"));
  connect(point_size_, &QDoubleSpinBox::valueChanged, this, &ViewPanel::ApplyStyle);
  form->addRow(tr("Point size"), point_size_);
  show_points_ = new QCheckBox(tr("Points"), box);
  show_points_->setChecked(true);
  show_mesh_ = new QCheckBox(tr("Mesh"), box);
  show_mesh_->setChecked(true);
  connect(show_points_, &QCheckBox::toggled, this, &ViewPanel::ApplyStyle);
  connect(show_mesh_, &QCheckBox::toggled, this, &ViewPanel::ApplyStyle);
  auto* draw_row = new QHBoxLayout;
  draw_row->addWidget(show_points_);
  draw_row->addWidget(show_mesh_);
  form->addRow(tr("Draw"), draw_row);
  return box;
}

QWidget* ViewPanel::BuildClipBox() {
  auto* box = new QGroupBox(tr("Clipping box"), this);
  auto* grid = new QGridLayout(box);
  clip_enabled_ = new QCheckBox(tr("Clip to the box"), box);
  clip_enabled_->setObjectName(QStringLiteral("clip_enabled"));
  connect(clip_enabled_, &QCheckBox::toggled, this, &ViewPanel::ApplyClip);
  grid->addWidget(clip_enabled_, 0, 0, 1, 3);
  grid->addWidget(new QLabel(tr("min (mm)"), box), 1, 1);
  grid->addWidget(new QLabel(tr("max (mm)"), box), 1, 2);
  const char* axes[3] = {"x", "y", "z"};
  for (int axis = 0; axis < 3; ++axis) {
    grid->addWidget(new QLabel(QString::fromLatin1(axes[axis]), box), axis + 2, 0);
    for (int side = 0; side < 2; ++side) {
      auto* spin = new QDoubleSpinBox(box);
      spin->setRange(-1e5, 1e5);
      spin->setDecimals(1);
      connect(spin, &QDoubleSpinBox::valueChanged, this, &ViewPanel::ApplyClip);
      clip_[static_cast<std::size_t>(2 * axis + side)] = spin;
      grid->addWidget(spin, axis + 2, side + 1);
    }
  }
  auto* reset = new QPushButton(tr("Fit to model"), box);
  connect(reset, &QPushButton::clicked, this, &ViewPanel::CloudChanged);
  auto* crop = new QPushButton(tr("Crop to box"), box);
  crop->setToolTip(tr("Delete every point outside the box"));
  connect(crop, &QPushButton::clicked, this, &ViewPanel::cropRequested);
  grid->addWidget(reset, 5, 1);
  grid->addWidget(crop, 5, 2);
  return box;
}

void ViewPanel::CloudChanged() {
  updating_ = true;
  for (int i = 0; i < shading_->count(); ++i) {
    const auto shading = static_cast<Shading>(shading_->itemData(i).toInt());
    // Disabled, not hidden: the user sees what a richer file would offer.
    if (auto* model = qobject_cast<QStandardItemModel*>(shading_->model())) {
      model->item(i)->setEnabled(cloud_->HasShading(shading));
    }
  }
  if (!cloud_->HasShading(static_cast<Shading>(shading_->currentData().toInt()))) {
    shading_->setCurrentIndex(0);
  }
  const Eigen::AlignedBox3f bounds = cloud_->bounds_mm();
  for (int axis = 0; axis < 3; ++axis) {
    const double lo = bounds.isEmpty() ? 0.0 : std::floor(bounds.min()[axis] - 1);
    const double hi = bounds.isEmpty() ? 1.0 : std::ceil(bounds.max()[axis] + 1);
    clip_[static_cast<std::size_t>(2 * axis)]->setValue(lo);
    clip_[static_cast<std::size_t>(2 * axis + 1)]->setValue(hi);
  }
  updating_ = false;
  ApplyStyle();
  ApplyClip();
}

void ViewPanel::SetShading(Shading shading) {
  if (!cloud_->HasShading(shading)) return;
  shading_->setCurrentIndex(shading_->findData(static_cast<int>(shading)));
}

void ViewPanel::SetClipEnabled(bool enabled) { clip_enabled_->setChecked(enabled); }

void ViewPanel::SetClipRange(int axis, double min_mm, double max_mm) {
  clip_[static_cast<std::size_t>(2 * axis)]->setValue(min_mm);
  clip_[static_cast<std::size_t>(2 * axis + 1)]->setValue(max_mm);
}

void ViewPanel::SetMeasureText(const QString& text) { measure_->setText(text); }

void ViewPanel::ApplyStyle() {
  if (updating_) return;
  CloudStyle style = cloud_->style();
  style.shading = static_cast<Shading>(shading_->currentData().toInt());
  style.point_size_px = static_cast<float>(point_size_->value());
  style.show_points = show_points_->isChecked();
  style.show_faces = show_mesh_->isChecked();
  cloud_->SetStyle(style);
  emit styleChanged();
}

void ViewPanel::ApplyClip() {
  if (updating_) return;
  ClipBox clip;
  clip.enabled = clip_enabled_->isChecked();
  Eigen::Vector3f lo, hi;
  for (int axis = 0; axis < 3; ++axis) {
    lo[axis] = static_cast<float>(clip_[static_cast<std::size_t>(2 * axis)]->value());
    hi[axis] = static_cast<float>(clip_[static_cast<std::size_t>(2 * axis + 1)]->value());
  }
  clip.box_mm = Eigen::AlignedBox3f(lo, hi);
  if (clip.enabled && (clip.box_mm.isEmpty() || clip.box_mm.volume() <= 0)) {
    // Refused by name in the panel, the view keeps its last box.
    measure_->setText(tr("Clipping box: every minimum must be below its maximum"));
    return;
  }
  cloud_->SetClipBox(clip);
  overlay_->SetBoxOutline(clip.enabled ? std::optional<Eigen::AlignedBox3f>(clip.box_mm) : std::nullopt);
}

}  // namespace colorscan::ui
