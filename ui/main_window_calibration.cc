// The main window's calibration wizards: the Calibrate menu and toolbar entries, and the
// calibration session that runs the wizards' engines in the rig thread.

#include <QAction>
#include <QDir>
#include <QMenu>
#include <QMenuBar>
#include <QStatusBar>
#include <QThread>
#include <QToolBar>

#include "ui/calibration/camera_calibration_wizard.h"
#include "ui/calibration/check_calibration_wizard.h"
#include "ui/calibration/color_calibration_wizard.h"
#include "ui/calibration/laser_calibration_wizard.h"
#include "ui/main_window.h"
#include "ui/rig/calibration_session.h"
#include "ui/rig/check_session.h"
#include "ui/rig/color_session.h"
#include "ui/rig/rig_controller.h"

namespace colorscan::ui {
namespace {

QString DefaultCalibrationPath(const QString& name) { return QDir::home().filePath(name); }

}  // namespace

void MainWindow::CreateCalibrationSession() {
  calibration_session_ = new CalibrationSession(controller_);
  calibration_session_->moveToThread(rig_thread_);
  check_session_ = new CheckSession(controller_);
  check_session_->moveToThread(rig_thread_);
  color_session_ = new ColorSession(controller_);
  color_session_->moveToThread(rig_thread_);
  connect(color_session_, &ColorSession::saved, this, [this](const QString&, const QString& path) {
    statusBar()->showMessage(tr("Color calibration saved to %1; scans on this rig use its colors from now on").arg(path));
  });
  connect(controller_, &RigController::stateChanged, this,
          [this](const RigState& state) { rig_simulated_ = state.simulated; });
  connect(calibration_session_, &CalibrationSession::saved, this, [this](const QString& which, const QString& path) {
    statusBar()->showMessage(which == QLatin1String("camera")
                                 ? tr("Camera calibration saved to %1; now calibrate the laser (Calibrate > Laser)").arg(path)
                                 : tr("Calibration saved to %1; scans on this rig use it from now on").arg(path));
  });
}

void MainWindow::CreateCalibrationMenu(QToolBar* toolbar) {
  QMenu* menu = menuBar()->addMenu(tr("&Calibrate"));
  QAction* camera = menu->addAction(tr("&Camera..."), this, [this] { OpenCameraWizard(); });
  camera->setObjectName(QStringLiteral("calibrate_camera_action"));
  camera->setToolTip(tr("Calibrate the camera with the two-plane target"));
  QAction* laser = menu->addAction(tr("&Laser..."), this, [this] { OpenLaserWizard(); });
  laser->setObjectName(QStringLiteral("calibrate_laser_action"));
  laser->setToolTip(tr("Calibrate the laser planes (after the camera)"));
  QAction* check = menu->addAction(tr("C&heck calibration..."), this, [this] { OpenCheckWizard(); });
  check->setObjectName(QStringLiteral("calibrate_check_action"));
  check->setToolTip(tr("Scan a sphere bar or a flat plate and report the VDI/VDE 2634-2 figures"));
  QAction* color = menu->addAction(tr("C&olor chart..."), this, [this] { OpenColorWizard(); });
  color->setObjectName(QStringLiteral("calibrate_color_action"));
  color->setToolTip(tr("White balance and color matrix from the 24-patch chart (camera picture or photograph)"));
  toolbar->addSeparator();
  toolbar->addAction(camera);
  toolbar->addAction(laser);
}

CheckCalibrationWizard* MainWindow::OpenCheckWizard() {
  if (check_wizard_ == nullptr) {
    check_wizard_ = new CheckCalibrationWizard(check_session_, this);
    check_wizard_->setAttribute(Qt::WA_DeleteOnClose);
  }
  check_wizard_->show();
  check_wizard_->raise();
  return check_wizard_;
}

ColorCalibrationWizard* MainWindow::OpenColorWizard() {
  if (color_wizard_ == nullptr) {
    const ColorWizardSettings settings{.simulated = rig_simulated_,
                                       .default_path = DefaultCalibrationPath(QStringLiteral("colorscan-calibration.json"))};
    color_wizard_ = new ColorCalibrationWizard(color_session_, settings, this);
    color_wizard_->setAttribute(Qt::WA_DeleteOnClose);
  }
  color_wizard_->show();
  color_wizard_->raise();
  return color_wizard_;
}

CameraCalibrationWizard* MainWindow::OpenCameraWizard(int min_views) {
  if (camera_wizard_ == nullptr) {
    const CameraWizardSettings settings{.min_views = min_views, .simulated = rig_simulated_,
                                        .default_path = DefaultCalibrationPath(QStringLiteral("colorscan-camera.json"))};
    camera_wizard_ = new CameraCalibrationWizard(calibration_session_, settings, this);
    camera_wizard_->setAttribute(Qt::WA_DeleteOnClose);
  }
  camera_wizard_->show();
  camera_wizard_->raise();
  return camera_wizard_;
}

LaserCalibrationWizard* MainWindow::OpenLaserWizard(int step_stride) {
  if (laser_wizard_ == nullptr) {
    const LaserWizardSettings settings{.step_stride = step_stride,
                                       .default_path = DefaultCalibrationPath(QStringLiteral("colorscan-calibration.json"))};
    laser_wizard_ = new LaserCalibrationWizard(calibration_session_, settings, this);
    laser_wizard_->setAttribute(Qt::WA_DeleteOnClose);
  }
  laser_wizard_->show();
  laser_wizard_->raise();
  return laser_wizard_;
}

}  // namespace colorscan::ui
