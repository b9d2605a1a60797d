// The main window's menus, toolbar, shortcuts, recent files and settings.

#include <QAction>
#include <QActionGroup>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QKeySequence>
#include <QMenu>
#include <QMenuBar>
#include <QSettings>
#include <QToolBar>

#include "ui/main_window.h"
#include "ui/panels/scan_panel.h"
#include "ui/viewport/lasso_tool.h"
#include "ui/viewport/measure_tool.h"
#include "ui/viewport/vtk_viewport.h"

namespace colorscan::ui {
namespace {

constexpr int kMaxRecentFiles = 8;
const QString kRecentKey = QStringLiteral("recent_files");

}  // namespace

void MainWindow::CreateMenus() {
  QToolBar* toolbar = addToolBar(tr("Main"));
  toolbar->setObjectName(QStringLiteral("main_toolbar"));

  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* open = file->addAction(tr("&Open..."), this, &MainWindow::ChooseAndOpenFile);
  open->setShortcut(QKeySequence::Open);
  QAction* open_project = file->addAction(tr("Open &project..."), this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Open project folder"));
    if (!dir.isEmpty()) OpenFileInBackground(dir);
  });
  open_project->setShortcut(QKeySequence(tr("Ctrl+Shift+O")));
  recent_menu_ = file->addMenu(tr("Open &recent"));
  RebuildRecentMenu();
  file->addSeparator();
  QAction* export_ply = file->addAction(tr("&Export PLY..."), this, &MainWindow::ChooseAndExport);
  export_ply->setShortcut(QKeySequence(tr("Ctrl+E")));
  QAction* screenshot = file->addAction(tr("Save &screenshot..."), this, &MainWindow::ChooseAndSaveScreenshot);
  screenshot->setShortcut(QKeySequence(tr("F12")));
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);
  toolbar->addAction(open);
  toolbar->addAction(export_ply);

  QMenu* scan = menuBar()->addMenu(tr("&Scan"));
  QAction* start = scan->addAction(tr("&Start scan"), scan_panel_, &ScanPanel::Start);
  start->setShortcut(QKeySequence(tr("F5")));
  QAction* pause = scan->addAction(tr("&Pause / resume"), scan_panel_, &ScanPanel::TogglePause);
  pause->setShortcut(QKeySequence(tr("F6")));
  QAction* cancel = scan->addAction(tr("&Cancel scan"), scan_panel_, &ScanPanel::Cancel);
  cancel->setShortcut(QKeySequence(tr("Shift+F5")));
  toolbar->addSeparator();
  toolbar->addAction(start);
  toolbar->addAction(pause);
  toolbar->addAction(cancel);

  CreateCalibrationMenu(toolbar);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  CreateViewMenu(view);
  QAction* measure = view->addAction(tr("&Measure"));
  measure->setObjectName(QStringLiteral("measure_action"));
  measure->setCheckable(true);
  measure->setShortcut(QKeySequence(tr("M")));
  connect(measure, &QAction::toggled, measure_tool_, &MeasureTool::SetEnabled);
  QAction* lasso = view->addAction(tr("&Lasso delete"));
  lasso->setObjectName(QStringLiteral("lasso_action"));
  lasso->setCheckable(true);
  lasso->setShortcut(QKeySequence(tr("L")));
  lasso->setToolTip(tr("Drag an outline around points to delete them"));
  connect(lasso, &QAction::toggled, lasso_tool_, &LassoTool::SetEnabled);
  // One tool at a time (both take the left click), or none.
  auto* tools = new QActionGroup(this);
  tools->setExclusionPolicy(QActionGroup::ExclusionPolicy::ExclusiveOptional);
  tools->addAction(measure);
  tools->addAction(lasso);
  toolbar->addSeparator();
  toolbar->addAction(measure);
  toolbar->addAction(lasso);
  toolbar->addAction(screenshot);

  QMenu* panels = menuBar()->addMenu(tr("&Panels"));
  for (QDockWidget* dock : findChildren<QDockWidget*>()) panels->addAction(dock->toggleViewAction());
}

void MainWindow::CreateViewMenu(QMenu* menu) {
  QAction* reset = menu->addAction(tr("&Reset view"), viewport_, &VtkViewport::ResetCamera);
  reset->setShortcut(QKeySequence(tr("Ctrl+R")));
  QMenu* standard = menu->addMenu(tr("&Standard views"));
  const std::pair<QString, StandardView> views[] = {
      {tr("Front"), StandardView::kFront}, {tr("Back"), StandardView::kBack},
      {tr("Left"), StandardView::kLeft},   {tr("Right"), StandardView::kRight},
      {tr("Top"), StandardView::kTop},     {tr("Bottom"), StandardView::kBottom},
      {tr("Isometric"), StandardView::kIsometric}};
  int key = 1;
  for (const auto& [name, which] : views) {
    QAction* action = standard->addAction(name, viewport_, [v = viewport_, w = which] { v->SetStandardView(w); });
    action->setShortcut(QKeySequence(tr("Ctrl+%1").arg(key++)));
  }
  menu->addSeparator();
}

void MainWindow::ChooseAndOpenFile() {
  const QString path = QFileDialog::getOpenFileName(
      this, tr("Open point cloud or mesh"), QString(),
      tr("Models (*.ply *.obj *.stl);;PLY (*.ply);;OBJ (*.obj);;STL (*.stl);;All files (*)"));
  if (!path.isEmpty()) OpenFileInBackground(path);
}

void MainWindow::ChooseAndExport() {
  QString path = QFileDialog::getSaveFileName(this, tr("Export"), QString(), tr("PLY (*.ply)"));
  if (path.isEmpty()) return;
  if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".ply");
  ExportInBackground(path);
}

void MainWindow::ChooseAndSaveScreenshot() {
  QString path = QFileDialog::getSaveFileName(this, tr("Save screenshot"), QString(), tr("PNG (*.png)"));
  if (path.isEmpty()) return;
  if (QFileInfo(path).suffix().isEmpty()) path += QStringLiteral(".png");
  SaveScreenshot(path);
}

QStringList MainWindow::recent_files() const {
  return QSettings().value(kRecentKey).toStringList();
}

void MainWindow::AddRecentFile(const QString& path) {
  QStringList files = recent_files();
  const QString absolute = QFileInfo(path).absoluteFilePath();
  files.removeAll(absolute);
  files.prepend(absolute);
  while (files.size() > kMaxRecentFiles) files.removeLast();
  QSettings().setValue(kRecentKey, files);
  RebuildRecentMenu();
}

void MainWindow::RebuildRecentMenu() {
  recent_menu_->clear();
  const QStringList files = recent_files();
  for (const QString& file : files) {
    recent_menu_->addAction(QFileInfo(file).fileName(), this, [this, file] { OpenFileInBackground(file); })
        ->setToolTip(file);
  }
  recent_menu_->setEnabled(!files.isEmpty());
}

void MainWindow::RestoreSettings() {
  const QSettings settings;
  restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
  restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
}

void MainWindow::SaveSettings() const {
  QSettings settings;
  settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
  settings.setValue(QStringLiteral("window/state"), saveState());
}

}  // namespace colorscan::ui
