#include "ui/panels/rig_panel.h"

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

namespace colorscan::ui {

RigPanel::RigPanel(RigController* controller, QWidget* parent)
    : QWidget(parent), controller_(controller) {
  auto* layout = new QVBoxLayout(this);
  laser_warning_ = new QLabel(this);
  laser_warning_->setObjectName(QStringLiteral("laser_warning"));
  laser_warning_->setStyleSheet(QStringLiteral(
      "QLabel { background: #c00000; color: white; font-weight: bold; padding: 6px; }"));
  laser_warning_->setWordWrap(true);
  laser_warning_->hide();
  layout->addWidget(laser_warning_);
  layout->addWidget(BuildStateBox());
  layout->addWidget(BuildControlsBox());
  layout->addWidget(BuildAlignmentBox());
  layout->addStretch(1);
  ShowState(RigState{});
}

template <typename F>
void RigPanel::Queue(F call) {
  QMetaObject::invokeMethod(controller_, call, Qt::QueuedConnection);
}

QWidget* RigPanel::BuildStateBox() {
  auto* box = new QGroupBox(tr("State"), this);
  auto* form = new QFormLayout(box);
  rig_name_ = new QLabel(box);
  laser_state_ = new QLabel(box);
  laser_state_->setObjectName(QStringLiteral("laser_state"));
  filter_state_ = new QLabel(box);
  step_state_ = new QLabel(box);
  exposure_state_ = new QLabel(box);
  form->addRow(tr("Rig"), rig_name_);
  form->addRow(tr("Laser"), laser_state_);
  form->addRow(tr("Filter"), filter_state_);
  form->addRow(tr("Laser stepper"), step_state_);
  form->addRow(tr("Exposure"), exposure_state_);
  return box;
}

QWidget* RigPanel::BuildControlsBox() {
  auto* box = new QGroupBox(tr("Manual control"), this);
  controls_ = box;
  auto* form = new QFormLayout(box);

  exposure_ = new QDoubleSpinBox(box);
  exposure_->setRange(10, 1e6);
  exposure_->setDecimals(0);
  exposure_->setSuffix(QStringLiteral(" \u00b5s"));
  connect(exposure_, &QDoubleSpinBox::editingFinished, this, [this] {
    const double us = exposure_->value();
    Queue([c = controller_, us] { c->SetExposureUs(us); });
  });
  form->addRow(tr("Exposure"), exposure_);

  auto* filter_row = new QHBoxLayout;
  auto* open = new QPushButton(tr("Open"), box);
  auto* close = new QPushButton(tr("Close"), box);
  connect(open, &QPushButton::clicked, this, [this] { Queue([c = controller_] { c->SetFilterClosed(false); }); });
  connect(close, &QPushButton::clicked, this, [this] { Queue([c = controller_] { c->SetFilterClosed(true); }); });
  filter_row->addWidget(open);
  filter_row->addWidget(close);
  form->addRow(tr("Filter"), filter_row);

  auto* step_row = new QHBoxLayout;
  step_ = new QSpinBox(box);
  step_->setRange(-100000, 100000);
  auto* move = new QPushButton(tr("Move"), box);
  connect(move, &QPushButton::clicked, this, [this] {
    const int step = step_->value();
    Queue([c = controller_, step] { c->MoveStepper(step); });
  });
  step_row->addWidget(step_, 1);
  step_row->addWidget(move);
  form->addRow(tr("Laser step"), step_row);

  auto* picture_row = new QHBoxLayout;
  auto* color = new QPushButton(tr("Color picture"), box);
  color->setObjectName(QStringLiteral("take_color_picture"));
  auto* laser = new QPushButton(tr("Laser picture"), box);
  laser->setObjectName(QStringLiteral("take_laser_picture"));
  laser->setToolTip(tr("The laser is on only while the picture is taken"));
  connect(color, &QPushButton::clicked, this, [this] { Queue([c = controller_] { c->TakePicture(false); }); });
  connect(laser, &QPushButton::clicked, this, [this] { Queue([c = controller_] { c->TakePicture(true); }); });
  picture_row->addWidget(color);
  picture_row->addWidget(laser);
  form->addRow(tr("Take"), picture_row);
  return box;
}

QWidget* RigPanel::BuildAlignmentBox() {
  auto* box = new QGroupBox(tr("Laser alignment (service)"), this);
  alignment_ = box;
  auto* form = new QFormLayout(box);
  alignment_timeout_s_ = new QSpinBox(box);
  alignment_timeout_s_->setObjectName(QStringLiteral("alignment_timeout"));
  alignment_timeout_s_->setRange(1, 600);
  alignment_timeout_s_->setValue(60);
  alignment_timeout_s_->setSuffix(tr(" s"));
  form->addRow(tr("Off after"), alignment_timeout_s_);
  auto* row = new QHBoxLayout;
  auto* start = new QPushButton(tr("Laser on..."), box);
  start->setObjectName(QStringLiteral("alignment_start"));
  alignment_stop_ = new QPushButton(tr("Laser off"), box);
  alignment_stop_->setObjectName(QStringLiteral("alignment_stop"));
  connect(start, &QPushButton::clicked, this, &RigPanel::RequestAlignment);
  connect(alignment_stop_, &QPushButton::clicked, this,
          [this] { Queue([c = controller_] { c->StopAlignment(); }); });
  row->addWidget(start);
  row->addWidget(alignment_stop_);
  form->addRow(row);
  return box;
}

void RigPanel::RequestAlignment() {
  auto* box = new QMessageBox(QMessageBox::Warning, tr("Laser alignment"),
                              tr("Turn the laser on for alignment?"),
                              QMessageBox::Yes | QMessageBox::Cancel, this);
  box->setObjectName(QStringLiteral("alignment_confirm_box"));
  box->setInformativeText(tr("The laser stays on until you turn it off, or for at most %1 s. "
                             "Do not look into the beam.").arg(alignment_timeout_s_->value()));
  box->setDefaultButton(QMessageBox::Cancel);
  box->setAttribute(Qt::WA_DeleteOnClose);
  connect(box, &QMessageBox::finished, this, [this](int result) {
    if (result != QMessageBox::Yes) return;
    const int timeout_s = alignment_timeout_s_->value();
    Queue([c = controller_, timeout_s] { c->StartAlignment(timeout_s); });
  });
  box->open();  // not exec(): the window keeps running under the box
}

void RigPanel::ShowState(const RigState& state) {
  rig_name_->setText(state.open ? state.name + (state.simulated ? tr(" (simulated)") : QString())
                                : tr("none"));
  laser_state_->setText(state.laser_on ? tr("ON") : tr("off"));
  filter_state_->setText(state.filter_closed ? tr("closed (laser only)") : tr("open"));
  step_state_->setText(tr("%1 (sweep %2 to %3)")
                           .arg(state.step)
                           .arg(state.first_step)
                           .arg(state.first_step + state.step_count - 1));
  exposure_state_->setText(tr("%1 \u00b5s").arg(state.exposure_us, 0, 'f', 0));
  if (!exposure_->hasFocus()) exposure_->setValue(state.exposure_us);
  const bool idle = state.open && !state.scanning;
  controls_->setEnabled(idle && state.alignment_seconds_left == 0);
  alignment_->setEnabled(idle);
  alignment_stop_->setEnabled(state.laser_on);
  if (state.alignment_seconds_left > 0) {
    laser_warning_->setText(tr("LASER ON (alignment) \u2014 off by itself in %1 s")
                                .arg(state.alignment_seconds_left));
    laser_warning_->show();
  } else if (state.laser_on) {
    laser_warning_->setText(tr("LASER ON"));
    laser_warning_->show();
  } else {
    laser_warning_->hide();
  }
}

}  // namespace colorscan::ui
