#pragma once
// The rig, driven from its own thread. Every device call (manual controls, pictures, the
// scan) runs in the controller's thread, one after another, so the GUI never waits for a
// device; results and failures come back as queued signals. The GUI calls the slots through
// queued connections (QMetaObject::invokeMethod), and only the thread-safe members
// (RequestCancel, SetPaused) directly.
//
// Laser safety (ARCHITECTURE.md): the laser is on only while a laser picture is taken, or in
// the service alignment mode, which turns it off by itself after its timeout (a timer in this
// thread, so a busy GUI cannot keep it on). The destructor turns it off too.

#include <chrono>
#include <memory>
#include <mutex>
#include <string>

#include <QMetaType>
#include <QObject>
#include <QString>

#include "core/calibration/calibration.h"
#include "core/common/progress.h"
#include "core/geometry/point_cloud.h"
#include "core/pipeline/frame_pipeline.h"
#include "ui/rig/live_picture.h"

class QTimer;

namespace colorscan::hw {
struct Rig;
}

namespace colorscan::ui {

class PausableLaser;

struct RigState {
  bool open = false;
  QString name;                 // the --rig spec it was opened with
  bool simulated = false;
  bool laser_on = false;
  bool filter_closed = false;
  int step = 0;
  int first_step = 0, step_count = 0;
  double exposure_us = 0;
  int alignment_seconds_left = 0;  // > 0 while the alignment mode holds the laser on
  bool scanning = false;
};

struct ScanRequest {
  QString project_dir;  // must not exist or be empty
  int frames = 1;       // 1..1000
  int step_stride = 1;  // 1: every step of the sweep
};

using SharedCloud = std::shared_ptr<const core::PointCloud>;

class RigController : public QObject {
  Q_OBJECT

 public:
  explicit RigController(QObject* parent = nullptr);
  ~RigController() override;

  // Thread-safe. Stops a running scan at its next step (laser off, finished frames kept).
  void RequestCancel();
  // Thread-safe. A paused scan waits before its next laser picture, with the laser off.
  void SetPaused(bool paused);

  // For the calibration session, which runs in this controller's thread (never call these
  // from another thread): the open rig (nullptr when none), the calibration scans use, and
  // replacing it with one the wizards made.
  hw::Rig* rig_in_thread() const { return rig_.get(); }
  const core::Calibration& calibration() const { return calibration_; }
  // `source` is what the project records as the calibration's origin (a file path).
  void UseCalibration(const core::Calibration& calibration, const std::string& source) {
    calibration_ = calibration;
    calibration_source_ = source;
  }

 public slots:
  // Opens "sim", "sim:ideal" or a rig JSON file (hw::OpenRig); closes the previous rig.
  void OpenRig(const QString& spec);
  void SetFilterClosed(bool closed);
  void MoveStepper(int step);
  void SetExposureUs(double exposure_us);
  // One picture: a color picture (filter open, laser off) or a laser picture at the current
  // step (filter closed, laser on only for the grab).
  void TakePicture(bool laser);
  // The service alignment mode: laser on for at most timeout_s seconds (1..600).
  void StartAlignment(int timeout_s);
  void StopAlignment();
  void Scan(const colorscan::ui::ScanRequest& request);
  // Laser off, rig closed; called in this thread before it ends.
  void Shutdown();

 signals:
  void stateChanged(const colorscan::ui::RigState& state);
  void pictureTaken(const colorscan::ui::LivePicture& picture);
  // The frame being scanned, as far as it got (throttled to a few per second).
  void livePoints(const colorscan::ui::SharedCloud& frame_so_far, int frame_index);
  void scanProgress(const QString& stage, qulonglong done, qulonglong total);
  void frameScanned(int frame_index, const QString& project_dir, const QString& file,
                    qulonglong points);
  void scanFinished(const QString& project_dir, int frames_done, bool cancelled);
  // `what` is the action that failed ("Open rig", "Scan", ...), `message` core's reason.
  void failed(const QString& what, const QString& message);

 private:
  class ScanProgress;
  friend class ScanProgress;

  bool RequireRig(const QString& what);
  void EmitState();
  void OnPicture(const hw::Picture& picture, const PictureContext& context);
  void EmitLivePoints(bool force);
  void TickAlignment();
  void LaserOff();

  std::unique_ptr<hw::Rig> rig_;
  PausableLaser* laser_ = nullptr;  // owned by rig_
  core::Calibration calibration_;
  std::string calibration_source_;
  RigState state_;
  QTimer* alignment_timer_ = nullptr;  // created in this thread, on first use
  std::chrono::steady_clock::time_point alignment_end_;

  // The scan in progress (this thread only), and its live copy of the frame pipeline.
  bool scanning_ = false;
  int scan_frame_ = 0;
  std::unique_ptr<core::FramePipeline> live_pipeline_;
  std::chrono::steady_clock::time_point last_live_points_, last_live_picture_;

  mutable std::mutex cancel_mutex_;
  core::Progress* scan_progress_ = nullptr;  // guarded by cancel_mutex_
};

}  // namespace colorscan::ui

Q_DECLARE_METATYPE(colorscan::ui::RigState)
Q_DECLARE_METATYPE(colorscan::ui::ScanRequest)
Q_DECLARE_METATYPE(colorscan::ui::SharedCloud)
