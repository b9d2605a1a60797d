#pragma once
// The workstation's main window: the 3D viewport in the centre, the File menu, and a status
// bar with the shown cloud's point count and file name. It only wires panels together; the
// work is done by the panels (ui/viewport/...) and by core.

#include <memory>

#include <QMainWindow>
#include <QString>

#include "core/geometry/point_cloud.h"

class QLabel;

namespace colorscan::ui {

class CloudView;
class VtkViewport;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // Reads the PLY file at `path` and shows it. On a bad file the shown cloud stays as it was,
  // the error is shown in a (non-blocking) message box and in the status bar, and false is
  // returned.
  bool OpenFile(const QString& path);

  // Shows a cloud read elsewhere (e.g. by main() before the window existed); `source_name`
  // is what the status bar and title call it.
  void ShowCloud(const core::PointCloud& cloud, const QString& source_name);

  VtkViewport* viewport() const { return viewport_; }
  const CloudView& cloud_view() const { return *cloud_view_; }

  // The permanent status text, e.g. "12,345 points — bunny.ply".
  QString cloud_status_text() const;

 private:
  void CreateMenus();
  void ChooseAndOpenFile();
  void ReportOpenError(const QString& path, const QString& message);

  VtkViewport* viewport_ = nullptr;           // owned by Qt (the central widget)
  std::unique_ptr<CloudView> cloud_view_;     // lives inside viewport_'s scene
  QLabel* cloud_status_ = nullptr;            // owned by the status bar
};

}  // namespace colorscan::ui
