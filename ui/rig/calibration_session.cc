#include "ui/rig/calibration_session.h"

#include <exception>

#include <QFile>

#include "app/calibration/calibration_report.h"
#include "app/calibration/camera_wizard.h"
#include "app/calibration/laser_wizard.h"
#include "app/calibration/sim_target_views.h"
#include "core/calibration/calibration.h"
#include "core/common/errors.h"
#include "hardware/rig.h"
#include "hardware/sim/sim_world.h"
#include "ui/rig/rig_controller.h"

namespace colorscan::ui {
namespace {

// The simulated rig's camera view placements (as `calibrate --rig sim` uses, up to 12).
constexpr int kSimPlacements = 12;
// ... and its laser sweep placements (as `calibrate laser --rig sim` uses by default).
constexpr int kSimLaserPlacements = 3;

std::string Local(const QString& path) { return QFile::encodeName(path).toStdString(); }

ViewReview ToReview(const app::CapturedView& view, int views_accepted) {
  ViewReview review;
  review.name = QString::fromStdString(view.name);
  review.picture = MakeLivePicture(view.picture, PictureContext{}).image;
  for (const core::PitObservation& pit : view.detection.pits) {
    review.pits_px.append(QPointF(pit.pixel.x(), pit.pixel.y()));
    review.pit_on_plane_a.append(pit.plane == core::TargetPlane::kA);
  }
  review.accepted = view.detection.accepted;
  review.reason = QString::fromStdString(view.detection.reason);
  review.coverage_with_view = view.coverage_with_view;
  review.views_accepted = views_accepted;
  return review;
}

// Takes the simulated target away whichever way the scope ends: between the wizards' steps
// the rig shows its object again, so a scan queued meanwhile scans the object, not the target.
class SimTargetAway {
 public:
  explicit SimTargetAway(RigController* controller) : controller_(controller) {}
  ~SimTargetAway() {
    hw::Rig* rig = controller_->rig_in_thread();
    if (rig != nullptr && rig->simulation) rig->simulation->ShowTarget(std::nullopt);
  }
  SimTargetAway(const SimTargetAway&) = delete;
  SimTargetAway& operator=(const SimTargetAway&) = delete;

 private:
  RigController* controller_;
};

}  // namespace

// The sweep's progress becomes a queued signal; cancellation comes from Cancel().
// Cancel() reaches it while it lives (registered under the session's lock).
class CalibrationSession::SweepProgress final : public core::Progress {
 public:
  explicit SweepProgress(CalibrationSession& owner) : owner_(owner) {
    const std::lock_guard lock(owner_.cancel_mutex_);
    owner_.sweep_progress_ = this;
  }
  ~SweepProgress() override {
    const std::lock_guard lock(owner_.cancel_mutex_);
    owner_.sweep_progress_ = nullptr;
  }
  SweepProgress(const SweepProgress&) = delete;
  SweepProgress& operator=(const SweepProgress&) = delete;

  void Report(const std::string&, std::size_t done, std::size_t total) override {
    emit owner_.laserProgress(done, total);
  }

 private:
  CalibrationSession& owner_;
};

CalibrationSession::CalibrationSession(RigController* controller, QObject* parent)
    : QObject(parent), controller_(controller) {
  qRegisterMetaType<ViewReview>();
  qRegisterMetaType<SharedCameraResult>();
  qRegisterMetaType<SharedLaserResult>();
}

CalibrationSession::~CalibrationSession() = default;

void CalibrationSession::Cancel() {
  const std::lock_guard lock(cancel_mutex_);
  if (sweep_progress_ != nullptr) sweep_progress_->RequestCancel();
}

// Runs one step of a wizard; a failure becomes failed(what, reason) and the wizard stays
// where it was (the engines change state only when a step succeeds).
template <typename F>
void CalibrationSession::Try(const QString& what, F&& work) {
  try {
    work();
  } catch (const std::exception& error) {
    emit failed(what, QString::fromStdString(error.what()));
  }
}

hw::Rig& CalibrationSession::StartedRig() {
  hw::Rig* rig = controller_->rig_in_thread();
  if (rig == nullptr) throw core::InputError("no rig is open");
  if (rig != started_rig_) throw core::InputError("the rig was changed since the wizard started: start it again");
  return *rig;
}

app::CameraWizard& CalibrationSession::Camera() {
  if (!camera_) throw core::InputError("the camera wizard has not been started");
  StartedRig();
  return *camera_;
}

app::LaserWizard& CalibrationSession::Laser() {
  if (!laser_) throw core::InputError("the laser wizard has not been started");
  StartedRig();
  return *laser_;
}

void CalibrationSession::EmitViews() {
  QStringList names;
  for (const app::CapturedView& view : camera_->accepted_views()) names << QString::fromStdString(view.name);
  emit viewsChanged(names, camera_->coverage());
}

void CalibrationSession::PlaceSimTarget(bool out_of_view) {
  hw::Rig& rig = StartedRig();
  if (!rig.simulation) return;  // a real rig: the engineer has placed the target
  const core::TwoPlaneTarget target;
  if (out_of_view) {
    rig.simulation->ShowTarget(app::SimPartlyOutOfView(target));
    return;
  }
  // The next placement the engineer's hands would choose; view 1 at the home place.
  const auto placements = app::SimCameraViewPlacements(
      target, rig.simulation->true_calibration().camera_from_world, kSimPlacements);
  const std::size_t next = camera_ ? camera_->accepted_views().size() % placements.size() : 0;
  rig.simulation->ShowTarget(placements[next]);
}

void CalibrationSession::StartCamera(int min_views) {
  Try(tr("Start camera calibration"), [&] {
    camera_.reset();
    app::CameraWizardOptions options;
    options.min_views = min_views;
    started_rig_ = controller_->rig_in_thread();
    camera_ = std::make_unique<app::CameraWizard>(StartedRig(), options);
    EmitViews();
  });
}

void CalibrationSession::CaptureView(const QString& name, bool sim_out_of_view) {
  Try(tr("Capture %1").arg(name), [&] {
    const SimTargetAway away(controller_);
    PlaceSimTarget(sim_out_of_view);
    const app::CapturedView& view = Camera().Capture(Local(name));
    emit viewCaptured(ToReview(view, static_cast<int>(Camera().accepted_views().size())));
  });
}

void CalibrationSession::AcceptView() {
  Try(tr("Accept view"), [&] {
    Camera().Accept();
    EmitViews();
  });
}

void CalibrationSession::RetakePendingView() {
  Try(tr("Retake view"), [&] {
    Camera().Retake();
    EmitViews();
  });
}

void CalibrationSession::ComputeCamera() {
  Try(tr("Compute camera calibration"), [&] {
    const core::CameraCalibrationResult& result = Camera().Compute();
    emit cameraComputed(std::make_shared<const core::CameraCalibrationResult>(result),
                        QString::fromStdString(app::CameraCalibrationReport(result)));
  });
}

void CalibrationSession::RetakeView(int index) {
  Try(tr("Retake view"), [&] {
    if (index < 0) throw core::InputError("no view was chosen to retake");
    Camera().RetakeView(static_cast<std::size_t>(index));
    EmitViews();
  });
}

void CalibrationSession::SaveCamera(const QString& path) {
  Try(tr("Save camera calibration"), [&] {
    // Not the rig's yet: scans need the laser part, which the laser wizard adds to it.
    camera_calibration_ = std::make_unique<core::Calibration>(Camera().Save(Local(path)));
    emit saved(QStringLiteral("camera"), path);
  });
}

void CalibrationSession::StartLaser(int step_stride) {
  Try(tr("Start laser calibration"), [&] {
    laser_.reset();
    app::LaserWizardOptions options;
    options.sweep.step_stride = step_stride;
    started_rig_ = controller_->rig_in_thread();
    laser_ = std::make_unique<app::LaserWizard>(
        StartedRig(), camera_calibration_ ? *camera_calibration_ : controller_->calibration(), options);
  });
}

void CalibrationSession::SweepLaser() {
  Try(tr("Laser sweep"), [&] {
    hw::Rig& rig = StartedRig();
    const SimTargetAway away(controller_);
    SweepProgress progress(*this);
    // On a simulated rig the target is swept at the placements `calibrate laser --rig sim`
    // uses, so that every step's line lies on the plates far apart (docs/calibration.md); on
    // a real rig the engineer has placed it: one placement per sweep.
    std::vector<hw::sim::TargetPlacement> placements(1);
    if (rig.simulation) {
      placements = app::SimLaserPlacements(core::TwoPlaneTarget{}, rig.simulation->true_calibration().camera_from_world,
                                           kSimLaserPlacements);
    }
    for (const hw::sim::TargetPlacement& placement : placements) {
      if (rig.simulation) rig.simulation->ShowTarget(placement);
      if (!Laser().Sweep(progress)) {
        emit sweepCancelled();
        return;
      }
    }
    const core::LaserPlaneCalibrationResult& result = Laser().Fit();
    emit laserFitted(std::make_shared<const core::LaserPlaneCalibrationResult>(result),
                     QString::fromStdString(app::LaserCalibrationReport(result)));
  });
}

void CalibrationSession::SaveLaser(const QString& path) {
  Try(tr("Save laser calibration"), [&] {
    // The colors come from the chart's own wizard (Calibrate > Color chart), on any rig.
    const core::Calibration calibration = Laser().Save(Local(path));
    controller_->UseCalibration(calibration, Local(path));
    emit saved(QStringLiteral("laser"), path);
  });
}

void CalibrationSession::Finish() {
  camera_.reset();
  laser_.reset();
}

}  // namespace colorscan::ui
