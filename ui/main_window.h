#pragma once
// The workstation's main window: the 3D viewport in the centre; dockable panels for the rig
// (manual controls, laser alignment), the live camera view, the scan (frames, progress) and
// the view (shading, clipping); menus, a toolbar, shortcuts, the status bar, recent files and
// settings (QSettings). It only wires panels together; the work is done by the panels, by the
// RigController's thread (devices, scans) and by background jobs (reading, writing files).

#include <memory>
#include <vector>

#include <QMainWindow>
#include <QPointer>
#include <QString>
#include <QStringList>
#include <QPointF>
#include <QVector>

#include "core/geometry/point_cloud.h"
#include "ui/viewport/cloud_view.h"

class QLabel;
class QDockWidget;
class QMenu;
class QThread;
class QToolBar;

namespace colorscan::ui {

class CalibrationSession;
class CameraCalibrationWizard;
class CheckCalibrationWizard;
class CheckSession;
class ColorCalibrationWizard;
class ColorSession;
class CameraViewPanel;
class LaserCalibrationWizard;
class LassoTool;
class ManualAlignPanel;
class MergeAnimation;
class MergePanel;
class MeasureTool;
class RigController;
class RigPanel;
class ScanPanel;
class SceneOverlay;
class ViewPanel;
class VtkViewport;
struct LoadedModel;

struct MainWindowOptions {
  // The rig to open at start ("sim", "sim:ideal", a rig JSON file); empty: none.
  QString rig_spec;
  CloudViewOptions cloud;
};

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  explicit MainWindow(const MainWindowOptions& options, QWidget* parent = nullptr);
  ~MainWindow() override;

  // Reads the file (PLY, OBJ, STL) or project folder at `path` and shows it, waiting for it
  // (scripts and tests). On a bad file the shown cloud stays as it was, the error is shown in
  // a (non-blocking) message box and in the status bar, and false is returned.
  bool OpenFile(const QString& path);
  // The same off the GUI thread (the File menu, recent files, drag and drop); the window
  // keeps running while it reads. loadFinished(ok) tells when it is done.
  void OpenFileInBackground(const QString& path);

  // Shows a cloud read elsewhere (e.g. by main() before the window existed); `source_name`
  // is what the status bar and title call it.
  void ShowCloud(const core::PointCloud& cloud, const QString& source_name);
  // Shows what LoadModel read (a project's frames keep their frame numbers).
  void ShowModel(const LoadedModel& model, bool fit_camera = true);

  // Writes the shown cloud (after any crop) as binary PLY, off the GUI thread;
  // exportFinished(ok) tells when it is done. Nothing is overwritten on failure.
  void ExportInBackground(const QString& path);
  // Keeps only the points inside the clipping box.
  void CropToClipBox();
  // Deletes the points the outline (viewport widget coordinates) encloses on screen.
  void DeleteInsideOutline(const std::vector<QPointF>& outline);
  void SaveScreenshot(const QString& path);

  // The calibration wizards (non-modal; one of each at a time: an open one is raised). They
  // run on the rig thread through calibration_session() (main_window_calibration.cc).
  CameraCalibrationWizard* OpenCameraWizard(int min_views = 6);
  LaserCalibrationWizard* OpenLaserWizard(int step_stride = 1);
  CalibrationSession* calibration_session() const { return calibration_session_; }
  // The calibration check on a known artifact (Calibrate > Check calibration), likewise.
  CheckCalibrationWizard* OpenCheckWizard();
  // The color chart (Calibrate > Color), on any rig: a capture or a photograph of the chart.
  ColorCalibrationWizard* OpenColorWizard();

  VtkViewport* viewport() const { return viewport_; }
  const CloudView& cloud_view() const { return *cloud_view_; }
  CloudView& cloud_view() { return *cloud_view_; }
  RigController* controller() const { return controller_; }
  RigPanel* rig_panel() const { return rig_panel_; }
  ScanPanel* scan_panel() const { return scan_panel_; }
  CameraViewPanel* camera_view() const { return camera_view_; }
  ViewPanel* view_panel() const { return view_panel_; }
  MergePanel* merge_panel() const { return merge_panel_; }
  MergeAnimation* merge_animation() const { return merge_animation_; }
  ManualAlignPanel* align_panel() const { return align_panel_; }
  MeasureTool* measure_tool() const { return measure_tool_; }
  LassoTool* lasso_tool() const { return lasso_tool_; }
  QStringList recent_files() const;

  // The permanent status text, e.g. "12,345 points — bunny.ply".
  QString cloud_status_text() const;
  bool busy() const { return background_jobs_ > 0; }

 signals:
  void loadFinished(bool ok);
  void exportFinished(bool ok);

 protected:
  void closeEvent(QCloseEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  void CreateDocks();
  void CreateMenus();
  void CreateViewMenu(QMenu* menu);
  void CreateCalibrationMenu(QToolBar* toolbar);
  void CreateCalibrationSession();
  void CreateMergeDock(QDockWidget* tab_with);
  void CreateAlignDock(QDockWidget* tab_with);  // main_window_align.cc
  void ShowProjectToMerge(const QString& project_dir);
  void ConnectController();
  void ChooseAndOpenFile();
  void ChooseAndExport();
  void ChooseAndSaveScreenshot();
  void ShowProjectFrames(const QString& project_dir, const QVector<int>& frames);
  void LoadInBackground(const QString& path, const std::vector<int>& frames, const QString& message,
                        bool remember);
  void ShowModelStatus(const LoadedModel& model);
  void ReportOpenError(const QString& path, const QString& message);
  void ShowError(const QString& what, const QString& message);
  void AddRecentFile(const QString& path);
  void RebuildRecentMenu();
  void RestoreSettings();
  void SaveSettings() const;
  void JobStarted(const QString& text);
  void JobEnded();

  VtkViewport* viewport_ = nullptr;           // owned by Qt (the central widget)
  std::unique_ptr<CloudView> cloud_view_;     // lives inside viewport_'s scene
  std::unique_ptr<SceneOverlay> overlay_;     // likewise
  QLabel* cloud_status_ = nullptr;            // owned by the status bar
  QThread* rig_thread_ = nullptr;
  RigController* controller_ = nullptr;       // lives in rig_thread_, deleted after it ends
  CalibrationSession* calibration_session_ = nullptr;  // likewise
  QPointer<CameraCalibrationWizard> camera_wizard_;   // while open (deletes itself on close)
  QPointer<LaserCalibrationWizard> laser_wizard_;     // likewise
  CheckSession* check_session_ = nullptr;             // lives in rig_thread_, deleted after it ends
  QPointer<CheckCalibrationWizard> check_wizard_;     // while open (deletes itself on close)
  ColorSession* color_session_ = nullptr;             // lives in rig_thread_, deleted after it ends
  QPointer<ColorCalibrationWizard> color_wizard_;     // while open (deletes itself on close)
  bool rig_simulated_ = false;
  RigPanel* rig_panel_ = nullptr;
  ScanPanel* scan_panel_ = nullptr;
  CameraViewPanel* camera_view_ = nullptr;
  ViewPanel* view_panel_ = nullptr;
  MergePanel* merge_panel_ = nullptr;
  MergeAnimation* merge_animation_ = nullptr;
  ManualAlignPanel* align_panel_ = nullptr;
  MeasureTool* measure_tool_ = nullptr;
  LassoTool* lasso_tool_ = nullptr;
  QMenu* recent_menu_ = nullptr;
  int background_jobs_ = 0;
  int live_frame_shown_ = -1;
  std::size_t live_points_fitted_ = 0;  // size of the live cloud the camera was last fitted to
  QString rig_announced_;
};

}  // namespace colorscan::ui
