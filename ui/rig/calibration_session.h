#pragma once
// The calibration wizards' engines (app/calibration) driven from the rig thread, for the
// GUI's wizard pages: the pages only show and ask; every capture, sweep and fit runs here, in
// the RigController's thread (the one that owns the devices), so the GUI thread never waits.
// Results come back as queued signals; Cancel() is the only direct (thread-safe) call.
//
// On a simulated rig the session stands in for the engineer's hands, as the CLI's
// `calibrate --rig sim` does: it places the target for each camera view (view 1 at the home
// place, which becomes the world frame), or, when asked, partly out of view (to see a refused
// view and retake it); the laser sweep runs with the target back at the home place.

#include <memory>
#include <mutex>
#include <utility>

#include <QImage>
#include <QMetaType>
#include <QObject>
#include <QPointF>
#include <QString>
#include <QVector>

#include "core/calibration/camera_calibration.h"
#include "core/calibration/laser_plane_calibration.h"
#include "core/common/progress.h"

namespace colorscan::core {
struct Calibration;
}
namespace colorscan::hw {
struct Rig;
}
namespace colorscan::app {
class CameraWizard;
class LaserWizard;
}  // namespace colorscan::app

namespace colorscan::ui {

class RigController;

// One captured camera view, as the review shows it.
struct ViewReview {
  QString name;
  QImage picture;                // RGB888
  QVector<QPointF> pits_px;      // detected pit centres
  QVector<bool> pit_on_plane_a;  // per pit: plane A (else B)
  bool accepted = false;         // the detection's verdict
  QString reason;                // when refused: why
  double coverage_with_view = 0; // 0..1, the accepted views plus this one
  int views_accepted = 0;        // before this one
};

using SharedCameraResult = std::shared_ptr<const core::CameraCalibrationResult>;
using SharedLaserResult = std::shared_ptr<const core::LaserPlaneCalibrationResult>;

class CalibrationSession : public QObject {
  Q_OBJECT

 public:
  // `controller` must live in the thread this session is moved to.
  explicit CalibrationSession(RigController* controller, QObject* parent = nullptr);
  ~CalibrationSession() override;

  // Thread-safe: stops a running laser sweep at its next step (laser off).
  void Cancel();

 public slots:
  // The camera wizard, from no views. `min_views` (>= 1) are needed before Compute().
  void StartCamera(int min_views);
  // Places the target (simulated rig) and takes one view; `sim_out_of_view` puts it partly
  // out of the picture instead of the next placement.
  void CaptureView(const QString& name, bool sim_out_of_view);
  void AcceptView();
  void RetakePendingView();
  void ComputeCamera();
  // Drops accepted view `index` (e.g. a flagged one) and goes back to capturing.
  void RetakeView(int index);
  // Writes the camera calibration atomically to `path`; the laser wizard starts from it.
  void SaveCamera(const QString& path);

  // The laser wizard on the camera wizard's saved calibration, else the rig's current one.
  // Its saved calibration (camera and laser) becomes the rig's: the next scans use it.
  void StartLaser(int step_stride);
  // Sweeps and fits; laserFitted() or failed() ends it (sweepCancelled() when cancelled).
  // Sweeping again starts the laser wizard over (StartLaser first).
  void SweepLaser();
  void SaveLaser(const QString& path);
  // Ends both wizards. (The simulated target is shown only during a capture or a sweep.)
  void Finish();

 signals:
  void viewCaptured(const colorscan::ui::ViewReview& view);
  // The accepted views' names and the coverage they reach (0..1).
  void viewsChanged(const QStringList& accepted_views, double coverage);
  void cameraComputed(const colorscan::ui::SharedCameraResult& result, const QString& report);
  void laserProgress(qulonglong done, qulonglong total);
  void laserFitted(const colorscan::ui::SharedLaserResult& result, const QString& report);
  void sweepCancelled();
  // `which` is "camera" or "laser".
  void saved(const QString& which, const QString& path);
  // `what` is the step that failed ("Capture", "Compute", ...), `message` the reason.
  void failed(const QString& what, const QString& message);

 private:
  class SweepProgress;
  template <typename F>
  void Try(const QString& what, F&& work);
  void EmitViews();
  void PlaceSimTarget(bool out_of_view);

  hw::Rig& StartedRig();
  // The started wizards; throw InputError when not started or the rig changed.
  app::CameraWizard& Camera();
  app::LaserWizard& Laser();  // the rig the wizards were started on, if it is still the open one

  RigController* controller_;
  hw::Rig* started_rig_ = nullptr;
  std::unique_ptr<app::CameraWizard> camera_;
  std::unique_ptr<app::LaserWizard> laser_;
  std::unique_ptr<core::Calibration> camera_calibration_;  // the camera wizard's, once saved
  std::mutex cancel_mutex_;
  core::Progress* sweep_progress_ = nullptr;  // guarded by cancel_mutex_
};

// Queues `call` (a callable taking no arguments) to run in the session's thread.
template <typename F>
void PostToSession(CalibrationSession* session, F&& call) {
  QMetaObject::invokeMethod(session, std::forward<F>(call), Qt::QueuedConnection);
}

}  // namespace colorscan::ui

Q_DECLARE_METATYPE(colorscan::ui::ViewReview)
Q_DECLARE_METATYPE(colorscan::ui::SharedCameraResult)
Q_DECLARE_METATYPE(colorscan::ui::SharedLaserResult)
