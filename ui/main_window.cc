#include "ui/main_window.h"

#include <exception>

#include <QCloseEvent>
#include <QDockWidget>
#include <QFile>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QGuiApplication>
#include <QLabel>
#include <QLocale>
#include <QMessageBox>
#include <QMimeData>
#include <QStatusBar>
#include <QThread>
#include <QtConcurrent/QtConcurrentRun>

#include "core/io/ply.h"
#include "ui/io/cloud_edit.h"
#include "ui/io/model_loader.h"
#include "ui/panels/camera_view_panel.h"
#include "ui/panels/rig_panel.h"
#include "ui/panels/scan_panel.h"
#include "ui/panels/view_panel.h"
#include "ui/rig/calibration_session.h"
#include "ui/rig/check_session.h"
#include "ui/rig/color_session.h"
#include "ui/rig/rig_controller.h"
#include "ui/viewport/lasso_tool.h"
#include "ui/viewport/measure_tool.h"
#include "ui/viewport/scene_overlay.h"
#include "ui/viewport/vtk_viewport.h"

namespace colorscan::ui {
namespace {

// A wait cursor for the lifetime of the object, restored on every exit path.
class WaitCursor {
 public:
  WaitCursor() { QGuiApplication::setOverrideCursor(Qt::WaitCursor); }
  ~WaitCursor() { QGuiApplication::restoreOverrideCursor(); }
  WaitCursor(const WaitCursor&) = delete;
  WaitCursor& operator=(const WaitCursor&) = delete;
};

std::string Local(const QString& path) { return QFile::encodeName(path).toStdString(); }

// A live frame with fewer points than this may not show the object yet.
constexpr std::size_t kLiveFitPoints = 2000;

// What a background job hands back: the result or the error's message.
template <typename T>
struct Outcome {
  T value{};
  QString error;
};

// A model read and made ready for the view off the GUI thread; `model.cloud` has been moved
// into `prepared` (model keeps the name and frame list).
struct ReadyModel {
  LoadedModel model;
  std::shared_ptr<PreparedCloud> prepared;
};

// Runs on a worker thread: reading, then the view's slow preparation (order, passes, arrays).
Outcome<ReadyModel> LoadAndPrepare(const std::string& path, const std::vector<int>& frames,
                                   CloudViewOptions view_options, Shading shading, bool fit_camera) {
  Outcome<ReadyModel> outcome;
  try {
    outcome.value.model = LoadModel(path, frames);
    LoadedModel& model = outcome.value.model;
    outcome.value.prepared = PrepareCloud(std::move(model.cloud),
                                          ShowOptions{.fit_camera = fit_camera, .frame_of_point = model.frame_of_point},
                                          view_options, shading);
  } catch (const std::exception& error) {
    outcome.error = QString::fromStdString(error.what());
  }
  return outcome;
}

}  // namespace

MainWindow::MainWindow(QWidget* parent) : MainWindow(MainWindowOptions{}, parent) {}

MainWindow::MainWindow(const MainWindowOptions& options, QWidget* parent)
    : QMainWindow(parent),
      viewport_(new VtkViewport(this)),
      cloud_view_(std::make_unique<CloudView>(viewport_, options.cloud)),
      overlay_(std::make_unique<SceneOverlay>(viewport_)) {
  setWindowTitle(QStringLiteral("colorscan"));
  setCentralWidget(viewport_);
  setAcceptDrops(true);
  cloud_status_ = new QLabel(tr("No cloud"), this);
  statusBar()->addPermanentWidget(cloud_status_);

  // The rig's own thread: every device call runs there (rig_controller.h).
  rig_thread_ = new QThread(this);
  rig_thread_->setObjectName(QStringLiteral("rig"));
  controller_ = new RigController;
  controller_->moveToThread(rig_thread_);
  // Runs in the rig thread just before it ends: laser off, rig closed, in the thread that
  // owns the devices and the alignment timer.
  connect(rig_thread_, &QThread::finished, controller_, [c = controller_] { c->Shutdown(); },
          Qt::DirectConnection);
  CreateCalibrationSession();
  rig_thread_->start();

  measure_tool_ = new MeasureTool(viewport_, cloud_view_.get(), overlay_.get(), this);
  lasso_tool_ = new LassoTool(viewport_, this);
  connect(lasso_tool_, &LassoTool::lassoClosed, this, &MainWindow::DeleteInsideOutline);
  CreateDocks();
  CreateMenus();
  ConnectController();
  resize(1280, 860);
  RestoreSettings();
  if (!options.rig_spec.isEmpty()) {
    QMetaObject::invokeMethod(controller_, [c = controller_, spec = options.rig_spec] { c->OpenRig(spec); },
                              Qt::QueuedConnection);
  }
}

// The rig thread stops first (a running scan is cancelled at its next step, the laser goes
// off), then the views go while the viewport they draw into still exists.
MainWindow::~MainWindow() {
  controller_->RequestCancel();
  check_session_->Cancel();  // a running check stops at its next step too
  rig_thread_->quit();
  rig_thread_->wait();
  delete calibration_session_;
  delete check_session_;
  delete color_session_;
  delete controller_;
  measure_tool_->SetEnabled(false);
  lasso_tool_->SetEnabled(false);
  overlay_.reset();
  cloud_view_.reset();
}

void MainWindow::CreateDocks() {
  auto add_dock = [this](QWidget* panel, const QString& title, const QString& name,
                         Qt::DockWidgetArea area) {
    auto* dock = new QDockWidget(title, this);
    dock->setObjectName(name);  // QSettings keeps the layout by these names
    dock->setWidget(panel);
    addDockWidget(area, dock);
    return dock;
  };
  rig_panel_ = new RigPanel(controller_, this);
  camera_view_ = new CameraViewPanel(this);
  scan_panel_ = new ScanPanel(controller_, this);
  view_panel_ = new ViewPanel(viewport_, cloud_view_.get(), overlay_.get(), this);
  add_dock(rig_panel_, tr("Rig"), QStringLiteral("rig_dock"), Qt::LeftDockWidgetArea);
  add_dock(camera_view_, tr("Camera"), QStringLiteral("camera_dock"), Qt::LeftDockWidgetArea);
  QDockWidget* scan = add_dock(scan_panel_, tr("Scan"), QStringLiteral("scan_dock"), Qt::RightDockWidgetArea);
  QDockWidget* view = add_dock(view_panel_, tr("View"), QStringLiteral("view_dock"), Qt::RightDockWidgetArea);
  tabifyDockWidget(scan, view);
  CreateMergeDock(scan);
  CreateAlignDock(scan);
  scan->raise();
  connect(measure_tool_, &MeasureTool::measured, view_panel_, &ViewPanel::SetMeasureText);
  connect(measure_tool_, &MeasureTool::measured, this, [this](const QString& text) {
    statusBar()->showMessage(text);
  });
  connect(view_panel_, &ViewPanel::cropRequested, this, &MainWindow::CropToClipBox);
}

void MainWindow::ConnectController() {
  connect(controller_, &RigController::stateChanged, rig_panel_, &RigPanel::ShowState);
  connect(controller_, &RigController::stateChanged, scan_panel_, &ScanPanel::OnState);
  connect(controller_, &RigController::pictureTaken, camera_view_, &CameraViewPanel::ShowPicture);
  connect(controller_, &RigController::pictureTaken, scan_panel_, &ScanPanel::OnPicture);
  connect(controller_, &RigController::scanProgress, scan_panel_, &ScanPanel::OnProgress);
  connect(controller_, &RigController::frameScanned, scan_panel_, &ScanPanel::OnFrameScanned);
  connect(controller_, &RigController::scanFinished, scan_panel_, &ScanPanel::OnFinished);
  connect(controller_, &RigController::failed, scan_panel_, &ScanPanel::OnFailed);
  connect(controller_, &RigController::failed, this, &MainWindow::ShowError);
  connect(controller_, &RigController::livePoints, this,
          [this](const SharedCloud& cloud, int frame_index) {
            // The camera follows a new frame until it has enough points to frame the
            // object (the first laser pictures may miss it); then it is the user's.
            const bool fit = frame_index != live_frame_shown_ || live_points_fitted_ < kLiveFitPoints;
            if (frame_index != live_frame_shown_) live_points_fitted_ = 0;
            live_frame_shown_ = frame_index;
            if (fit) live_points_fitted_ = cloud->size();
            cloud_view_->Show(*cloud, ShowOptions{.fit_camera = fit});
            view_panel_->CloudChanged();
            cloud_status_->setText(tr("%1 points \u2014 scanning frame %2")
                                       .arg(QLocale().toString(static_cast<qulonglong>(cloud->size())))
                                       .arg(frame_index));
          });
  connect(scan_panel_, &ScanPanel::scanStarted, this, [this] { live_frame_shown_ = -1; });
  connect(scan_panel_, &ScanPanel::framesToShowChanged, this, &MainWindow::ShowProjectFrames);
  connect(controller_, &RigController::stateChanged, this, [this](const RigState& state) {
    // Said once, when a rig is opened, not over every later message.
    if (state.open && state.name != rig_announced_) {
      rig_announced_ = state.name;
      statusBar()->showMessage(tr("Rig %1 ready").arg(state.name), 5000);
    }
  });
}

bool MainWindow::OpenFile(const QString& path) {
  try {
    const WaitCursor wait_cursor;
    ShowModel(LoadModel(Local(path)), /*fit_camera=*/true);
    AddRecentFile(path);
    return true;
  } catch (const std::exception& error) {
    // core::InputError (a missing or malformed file) is the expected case; anything else
    // (out of memory on a huge file) must not take the session down either.
    ReportOpenError(path, QString::fromStdString(error.what()));
    return false;
  }
}

void MainWindow::OpenFileInBackground(const QString& path) {
  LoadInBackground(path, {}, tr("Reading %1...").arg(QFileInfo(path).fileName()), /*remember=*/true);
}

void MainWindow::ShowProjectFrames(const QString& project_dir, const QVector<int>& frames) {
  if (frames.isEmpty()) {
    cloud_view_->Clear();
    view_panel_->CloudChanged();
    cloud_status_->setText(tr("No frame shown"));
    return;
  }
  LoadInBackground(project_dir, std::vector<int>(frames.begin(), frames.end()),
                   tr("Reading %1 frames...").arg(frames.size()), /*remember=*/false);
}

void MainWindow::LoadInBackground(const QString& path, const std::vector<int>& frames,
                                  const QString& message, bool remember) {
  JobStarted(message);
  auto* watcher = new QFutureWatcher<Outcome<ReadyModel>>(this);
  connect(watcher, &QFutureWatcher<Outcome<ReadyModel>>::finished, this, [this, watcher, path, remember] {
    const Outcome<ReadyModel> outcome = watcher->result();
    watcher->deleteLater();
    JobEnded();
    const bool ok = outcome.error.isEmpty();
    if (ok) {
      cloud_view_->Show(outcome.value.prepared);
      ShowModelStatus(outcome.value.model);
      if (remember) AddRecentFile(path);
    } else {
      ReportOpenError(path, outcome.error);
    }
    emit loadFinished(ok);
  });
  watcher->setFuture(QtConcurrent::run(LoadAndPrepare, Local(path), frames, cloud_view_->options(),
                                       cloud_view_->style().shading, /*fit_camera=*/true));
}

void MainWindow::ShowModel(const LoadedModel& model, bool fit_camera) {
  cloud_view_->Show(model.cloud, ShowOptions{.fit_camera = fit_camera,
                                             .frame_of_point = model.frame_of_point});
  ShowModelStatus(model);
}

// The title, the status bar and the panels after a new model is shown (cloud_view_ has it).
void MainWindow::ShowModelStatus(const LoadedModel& model) {
  if (!model.project_dir.empty()) ShowProjectToMerge(QString::fromStdString(model.project_dir));
  measure_tool_->Clear();
  view_panel_->CloudChanged();
  const QLocale locale;
  const QString name = QString::fromStdString(model.name);
  const core::PointCloud& cloud = cloud_view_->cloud();
  QString text = tr("%1 points").arg(locale.toString(static_cast<qulonglong>(cloud.size())));
  if (cloud.has_faces()) {
    text += tr(", %1 triangles").arg(locale.toString(static_cast<qulonglong>(cloud.faces.size())));
  }
  if (!model.frame_files.empty()) text += tr(", %1 frames").arg(model.frame_files.size());
  cloud_status_->setText(text + QStringLiteral(" \u2014 ") + name);
  setWindowTitle(name + QStringLiteral(" \u2014 colorscan"));
  statusBar()->clearMessage();
}

void MainWindow::ShowCloud(const core::PointCloud& cloud, const QString& source_name) {
  LoadedModel model;
  model.cloud = cloud;
  model.name = source_name.toStdString();
  ShowModel(model, true);
}

void MainWindow::ExportInBackground(const QString& path) {
  JobStarted(tr("Writing %1...").arg(QFileInfo(path).fileName()));
  auto* watcher = new QFutureWatcher<QString>(this);
  connect(watcher, &QFutureWatcher<QString>::finished, this, [this, watcher, path] {
    const QString error = watcher->result();
    watcher->deleteLater();
    JobEnded();
    if (error.isEmpty()) {
      statusBar()->showMessage(tr("Exported %1").arg(path));
    } else {
      ShowError(tr("Export"), error);
    }
    emit exportFinished(error.isEmpty());
  });
  // A copy: the user may crop or open another model while it is written.
  watcher->setFuture(QtConcurrent::run([file = Local(path), cloud = cloud_view_->cloud()] {
    try {
      core::WritePly(file, cloud);
      return QString();
    } catch (const std::exception& error) {
      return QString::fromStdString(error.what());
    }
  }));
}

void MainWindow::CropToClipBox() {
  const ClipBox clip = cloud_view_->clip_box();
  if (!clip.enabled) {
    ShowError(tr("Crop"), tr("turn the clipping box on first; the crop keeps what is inside it"));
    return;
  }
  const EditedCloud kept = CropToBox(cloud_view_->cloud(), cloud_view_->frame_of_point(), clip.box_mm);
  cloud_view_->Show(kept.cloud, ShowOptions{.fit_camera = false, .frame_of_point = kept.frame_of_point});
  measure_tool_->Clear();
  statusBar()->showMessage(tr("Cropped to %1 points").arg(QLocale().toString(static_cast<qulonglong>(kept.cloud.size()))));
  cloud_status_->setText(tr("%1 points (cropped)").arg(QLocale().toString(static_cast<qulonglong>(kept.cloud.size()))));
}

void MainWindow::DeleteInsideOutline(const std::vector<QPointF>& outline) {
  std::vector<bool> keep = cloud_view_->PointsInside(outline);
  std::size_t deleted = 0;
  for (std::size_t i = 0; i < keep.size(); ++i) {
    keep[i] = !keep[i];
    if (!keep[i]) ++deleted;
  }
  if (deleted == 0) return;
  const EditedCloud kept = KeepPoints(cloud_view_->cloud(), cloud_view_->frame_of_point(), keep);
  cloud_view_->Show(kept.cloud, ShowOptions{.fit_camera = false, .frame_of_point = kept.frame_of_point});
  measure_tool_->Clear();
  const QLocale locale;
  statusBar()->showMessage(tr("Deleted %1 points").arg(locale.toString(static_cast<qulonglong>(deleted))));
  cloud_status_->setText(tr("%1 points (edited)").arg(locale.toString(static_cast<qulonglong>(kept.cloud.size()))));
}

void MainWindow::SaveScreenshot(const QString& path) {
  try {
    viewport_->SaveScreenshot(path);
    statusBar()->showMessage(tr("Saved %1").arg(path));
  } catch (const std::exception& error) {
    ShowError(tr("Screenshot"), QString::fromStdString(error.what()));
  }
}

QString MainWindow::cloud_status_text() const { return cloud_status_->text(); }

void MainWindow::ReportOpenError(const QString& path, const QString& message) {
  const QString name = QFileInfo(path).fileName();
  statusBar()->showMessage(tr("Could not open %1: %2").arg(name, message));
  // open(), not exec(): the window (and a test driving it) keeps running under the box.
  auto* box = new QMessageBox(QMessageBox::Warning, tr("Could not open file"),
                              tr("Could not open %1.").arg(name), QMessageBox::Ok, this);
  box->setObjectName(QStringLiteral("open_error_box"));
  box->setInformativeText(message);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

void MainWindow::ShowError(const QString& what, const QString& message) {
  statusBar()->showMessage(tr("%1 failed: %2").arg(what, message));
  auto* box = new QMessageBox(QMessageBox::Warning, tr("%1 failed").arg(what),
                              tr("%1 failed.").arg(what), QMessageBox::Ok, this);
  box->setObjectName(QStringLiteral("error_box"));
  box->setInformativeText(message);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
}

void MainWindow::JobStarted(const QString& text) {
  ++background_jobs_;
  statusBar()->showMessage(text);
}

void MainWindow::JobEnded() { --background_jobs_; }

void MainWindow::closeEvent(QCloseEvent* event) {
  SaveSettings();
  QMainWindow::closeEvent(event);
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasUrls()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  const QList<QUrl> urls = event->mimeData()->urls();
  if (urls.isEmpty() || !urls.front().isLocalFile()) return;
  OpenFileInBackground(urls.front().toLocalFile());
  event->acceptProposedAction();
}

}  // namespace colorscan::ui
