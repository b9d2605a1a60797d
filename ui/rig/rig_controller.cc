#include "ui/rig/rig_controller.h"

#include <exception>
#include <filesystem>

#include <QFile>
#include <QTimer>

#include "app/project/project.h"
#include "app/scan/scan_session.h"
#include "core/common/errors.h"
#include "hardware/laser_off_guard.h"
#include "hardware/rig.h"
#include "hardware/sim/sim_world.h"
#include "ui/rig/device_tap.h"

namespace colorscan::ui {
namespace {

using Clock = std::chrono::steady_clock;

constexpr std::chrono::milliseconds kGrabTimeout{2000};
// The live views need a few updates a second, not one per picture (a sweep takes ~100 a second).
constexpr std::chrono::milliseconds kLivePointsInterval{250};
constexpr std::chrono::milliseconds kLivePictureInterval{150};
constexpr int kMaxAlignmentSeconds = 600;

std::string Local(const QString& path) { return QFile::encodeName(path).toStdString(); }

}  // namespace

// core::Progress of a scan: the stages become queued signals; the end of each frame also
// announces the frame file and the final live cloud.
class RigController::ScanProgress final : public core::Progress {
 public:
  ScanProgress(RigController& owner, QString project_dir)
      : owner_(owner), project_dir_(std::move(project_dir)) {}

  void Report(const std::string& stage, std::size_t done, std::size_t total) override {
    if (stage == "frames") {
      owner_.EmitLivePoints(/*force=*/true);
      const int index = static_cast<int>(done) - 1;
      const std::size_t points = owner_.live_pipeline_ ? owner_.live_pipeline_->frame().ValidCount() : 0;
      emit owner_.frameScanned(index, project_dir_, QString::fromStdString(app::FrameFileName(index)),
                               points);
      owner_.scan_frame_ = static_cast<int>(done);
    }
    emit owner_.scanProgress(QString::fromStdString(stage), done, total);
  }

 private:
  RigController& owner_;
  QString project_dir_;
};

RigController::RigController(QObject* parent) : QObject(parent) {
  qRegisterMetaType<RigState>();
  qRegisterMetaType<ScanRequest>();
  qRegisterMetaType<SharedCloud>();
  qRegisterMetaType<LivePicture>();
}

RigController::~RigController() { Shutdown(); }

void RigController::RequestCancel() {
  const std::lock_guard lock(cancel_mutex_);
  if (scan_progress_ != nullptr) scan_progress_->RequestCancel();
  if (laser_ != nullptr) laser_->ReleaseWaiters();
}

void RigController::SetPaused(bool paused) {
  const std::lock_guard lock(cancel_mutex_);
  if (laser_ != nullptr) laser_->SetPaused(paused);
}

void RigController::Shutdown() {
  if (alignment_timer_ != nullptr) alignment_timer_->stop();
  LaserOff();
  {
    const std::lock_guard lock(cancel_mutex_);
    laser_ = nullptr;
  }
  rig_.reset();
  state_ = RigState{};
}

void RigController::LaserOff() {
  if (!rig_) return;
  try {
    rig_->laser->SetOn(false);
  } catch (const std::exception& error) {
    emit failed(tr("Laser off"), QString::fromStdString(error.what()));
  }
  state_.alignment_seconds_left = 0;
}

void RigController::OpenRig(const QString& spec) {
  try {
    auto rig = std::make_unique<hw::Rig>(hw::OpenRig(Local(spec)));
    auto laser = std::make_unique<PausableLaser>(std::move(rig->laser));
    PausableLaser* laser_ptr = laser.get();
    rig->laser = std::move(laser);
    auto camera = std::make_unique<TapCamera>(std::move(rig->camera), *rig->laser, *rig->filter,
                                              *rig->laser_stepper);
    camera->SetObserver([this](const hw::Picture& picture, const PictureContext& context) {
      OnPicture(picture, context);
    });
    rig->camera = std::move(camera);
    rig->laser->SetOn(false);
    Shutdown();
    {
      const std::lock_guard lock(cancel_mutex_);
      laser_ = laser_ptr;
    }
    // A simulated rig knows its true calibration; a real one needs the calibration wizard.
    calibration_ = rig->simulation ? rig->simulation->true_calibration() : core::Calibration{};
    calibration_source_ = "simulator truth";
    rig_ = std::move(rig);
    state_.open = true;
    state_.name = spec;
    state_.simulated = rig_->simulation != nullptr;
    state_.first_step = rig_->sweep.first_step;
    state_.step_count = rig_->sweep.step_count;
  } catch (const std::exception& error) {
    emit failed(tr("Open rig %1").arg(spec), QString::fromStdString(error.what()));
  }
  EmitState();
}

bool RigController::RequireRig(const QString& what) {
  if (rig_) return true;
  emit failed(what, tr("no rig is open"));
  return false;
}

void RigController::EmitState() {
  if (rig_) {
    state_.laser_on = rig_->laser->IsOn();
    state_.filter_closed = rig_->filter->CurrentPosition() == hw::Filter::Position::kClosed;
    state_.step = rig_->laser_stepper->CurrentStep();
    state_.exposure_us = rig_->camera->ExposureUs();
  }
  state_.scanning = scanning_;
  emit stateChanged(state_);
}

void RigController::SetFilterClosed(bool closed) {
  if (!RequireRig(tr("Filter"))) return;
  try {
    rig_->filter->MoveTo(closed ? hw::Filter::Position::kClosed : hw::Filter::Position::kOpen);
  } catch (const std::exception& error) {
    emit failed(tr("Filter"), QString::fromStdString(error.what()));
  }
  EmitState();
}

void RigController::MoveStepper(int step) {
  if (!RequireRig(tr("Laser stepper"))) return;
  try {
    rig_->laser_stepper->MoveTo(step);
  } catch (const std::exception& error) {
    emit failed(tr("Laser stepper"), QString::fromStdString(error.what()));
  }
  EmitState();
}

void RigController::SetExposureUs(double exposure_us) {
  if (!RequireRig(tr("Camera exposure"))) return;
  try {
    if (!(exposure_us > 0)) {
      throw core::InputError("exposure must be above 0 us, got " + std::to_string(exposure_us));
    }
    rig_->camera->SetExposureUs(exposure_us);
  } catch (const std::exception& error) {
    emit failed(tr("Camera exposure"), QString::fromStdString(error.what()));
  }
  EmitState();
}

void RigController::TakePicture(bool laser) {
  if (!RequireRig(tr("Take picture"))) return;
  try {
    if (alignment_timer_ != nullptr && alignment_timer_->isActive()) StopAlignment();
    rig_->filter->MoveTo(laser ? hw::Filter::Position::kClosed : hw::Filter::Position::kOpen);
    hw::LaserOffGuard off(*rig_->laser);
    if (laser) rig_->laser->SetOn(true);
    const hw::Picture picture = rig_->camera->Grab(kGrabTimeout);
    (void)picture;  // shown through the camera tap, unthrottled below
  } catch (const std::exception& error) {
    emit failed(tr("Take picture"), QString::fromStdString(error.what()));
  }
  EmitState();
}

void RigController::StartAlignment(int timeout_s) {
  if (!RequireRig(tr("Laser alignment"))) return;
  if (timeout_s < 1 || timeout_s > kMaxAlignmentSeconds) {
    emit failed(tr("Laser alignment"), tr("the timeout must be 1 to 600 s, got %1").arg(timeout_s));
    return;
  }
  if (alignment_timer_ == nullptr) {
    alignment_timer_ = new QTimer(this);
    alignment_timer_->setInterval(250);
    connect(alignment_timer_, &QTimer::timeout, this, &RigController::TickAlignment);
  }
  try {
    rig_->laser->SetOn(true);
    alignment_end_ = Clock::now() + std::chrono::seconds(timeout_s);
    state_.alignment_seconds_left = timeout_s;
    alignment_timer_->start();
  } catch (const std::exception& error) {
    LaserOff();
    emit failed(tr("Laser alignment"), QString::fromStdString(error.what()));
  }
  EmitState();
}

void RigController::TickAlignment() {
  const auto left = std::chrono::ceil<std::chrono::seconds>(alignment_end_ - Clock::now()).count();
  if (left <= 0) {
    StopAlignment();
    return;
  }
  if (left != state_.alignment_seconds_left) {
    state_.alignment_seconds_left = static_cast<int>(left);
    EmitState();
  }
}

void RigController::StopAlignment() {
  if (alignment_timer_ != nullptr) alignment_timer_->stop();
  LaserOff();
  EmitState();
}

void RigController::OnPicture(const hw::Picture& picture, const PictureContext& context) {
  const Clock::time_point now = Clock::now();
  if (scanning_) {
    try {
      if (!context.filter_closed) {
        // The color picture starts a frame: the live copy of the pipeline starts over.
        live_pipeline_ = std::make_unique<core::FramePipeline>(
            calibration_, rig_->sweep.first_step, rig_->sweep.step_count);
        live_pipeline_->SetColorPicture(picture.image, picture.format);
      } else if (live_pipeline_ && context.laser_on) {
        live_pipeline_->AddLaserPicture(context.step, picture.image, picture.format);
        EmitLivePoints(false);
      }
    } catch (const std::exception&) {
      live_pipeline_.reset();  // the scan's own pipeline reports the same failure
    }
    if (now - last_live_picture_ < kLivePictureInterval) return;
  }
  last_live_picture_ = now;
  try {
    emit pictureTaken(MakeLivePicture(picture, context));
  } catch (const std::exception& error) {
    emit failed(tr("Live view"), QString::fromStdString(error.what()));
  }
}

void RigController::EmitLivePoints(bool force) {
  const Clock::time_point now = Clock::now();
  if (!live_pipeline_ || (!force && now - last_live_points_ < kLivePointsInterval)) return;
  last_live_points_ = now;
  emit livePoints(std::make_shared<const core::PointCloud>(live_pipeline_->frame().ToPointCloud()),
                  scan_frame_);
}

void RigController::Scan(const ScanRequest& request) {
  if (!RequireRig(tr("Scan"))) return;
  if (alignment_timer_ != nullptr && alignment_timer_->isActive()) StopAlignment();
  ScanProgress progress(*this, request.project_dir);
  {
    const std::lock_guard lock(cancel_mutex_);
    scan_progress_ = &progress;
  }
  scanning_ = true;
  scan_frame_ = 0;
  EmitState();
  bool cancelled = false;
  try {
    if (!rig_->simulation) {
      throw core::InputError("this rig has no calibration yet (calibrate it first; only a "
                             "simulated rig has a true calibration)");
    }
    if (request.frames < 1 || request.frames > 1000) {
      throw core::InputError("frames must be 1 to 1000, got " + std::to_string(request.frames));
    }
    if (request.step_stride < 1) {
      throw core::InputError("step stride must be at least 1, got " + std::to_string(request.step_stride));
    }
    // Said in the window's words (app's message names the CLI's --out and --force).
    std::error_code error;
    const std::filesystem::path dir(Local(request.project_dir));
    if (std::filesystem::exists(dir, error) && !std::filesystem::is_empty(dir, error)) {
      throw core::InputError("the project folder " + dir.string() +
                             " exists and is not empty: choose another folder (nothing was changed)");
    }
    app::PrepareOutputDirectory(dir.string(), /*force=*/false);
    app::ScanOptions options;
    options.frames = request.frames;
    options.project_dir = Local(request.project_dir);
    options.frame.step_stride = request.step_stride;
    cancelled = app::ScanProject(*rig_, calibration_, hw::PersistentRigSpec(Local(state_.name)), calibration_source_,
                                 options, progress).cancelled;
  } catch (const std::exception& error) {
    emit failed(tr("Scan"), QString::fromStdString(error.what()));
  }
  {
    const std::lock_guard lock(cancel_mutex_);
    scan_progress_ = nullptr;
    if (laser_ != nullptr) laser_->SetPaused(false);
  }
  scanning_ = false;
  live_pipeline_.reset();
  LaserOff();
  emit scanFinished(request.project_dir, scan_frame_, cancelled);
  EmitState();
}

}  // namespace colorscan::ui
