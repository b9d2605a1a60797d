#pragma once
// The rig panel: the state of every device (laser, filter, laser stepper, camera) and manual
// controls for them, plus the service engineers' laser alignment mode (a confirmation, a red
// warning while the laser is on, off by itself after the timeout). Every action is queued to
// the RigController's thread; the panel only shows what the controller reports.

#include <QWidget>

#include "ui/rig/rig_controller.h"

class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSpinBox;

namespace colorscan::ui {

class RigPanel : public QWidget {
  Q_OBJECT

 public:
  RigPanel(RigController* controller, QWidget* parent = nullptr);

  void ShowState(const RigState& state);
  // Asks for confirmation (a non-modal box named "alignment_confirm_box"), then starts the
  // alignment mode with the panel's timeout.
  void RequestAlignment();

  QLabel* laser_warning() const { return laser_warning_; }

 private:
  QWidget* BuildStateBox();
  QWidget* BuildControlsBox();
  QWidget* BuildAlignmentBox();
  template <typename F>
  void Queue(F call);

  RigController* controller_;
  QLabel* rig_name_ = nullptr;
  QLabel* laser_state_ = nullptr;
  QLabel* filter_state_ = nullptr;
  QLabel* step_state_ = nullptr;
  QLabel* exposure_state_ = nullptr;
  QLabel* laser_warning_ = nullptr;
  QDoubleSpinBox* exposure_ = nullptr;
  QSpinBox* step_ = nullptr;
  QSpinBox* alignment_timeout_s_ = nullptr;
  QPushButton* alignment_stop_ = nullptr;
  QWidget* controls_ = nullptr;
  QWidget* alignment_ = nullptr;
};

}  // namespace colorscan::ui
