// The main window's merge: the Merge dock, the frames moving into place in the viewport while
// the model is fused, and the merged model shown at the end.

#include <QDockWidget>
#include <QStatusBar>

#include "ui/main_window.h"
#include "ui/viewport/measure_tool.h"
#include "ui/merge/merge_animation.h"
#include "ui/panels/merge_panel.h"
#include "ui/panels/view_panel.h"
#include "ui/rig/rig_controller.h"
#include "ui/viewport/cloud_view.h"

namespace colorscan::ui {

void MainWindow::CreateMergeDock(QDockWidget* tab_with) {
  merge_panel_ = new MergePanel(this);
  merge_animation_ = new MergeAnimation(cloud_view_.get(), this);
  auto* dock = new QDockWidget(tr("Merge"), this);
  dock->setObjectName(QStringLiteral("merge_dock"));
  dock->setWidget(merge_panel_);
  addDockWidget(Qt::RightDockWidgetArea, dock);
  tabifyDockWidget(tab_with, dock);

  // The frames follow the registration's estimates as they come, then its final poses.
  auto begin_watching = [this] {
    measure_tool_->Clear();
    view_panel_->CloudChanged();                 // the frames' shadings and bounds, once
    view_panel_->SetShading(Shading::kFrame);    // each frame in its own color while they move
  };
  connect(merge_panel_, &MergePanel::livePoses, this, [this, begin_watching](const SharedLivePoses& live, const QVector<int>& frames) {
    const bool first = !merge_animation_->watching();
    merge_animation_->Follow(live, frames);
    if (first) begin_watching();
    statusBar()->showMessage(tr("Registering: frames moving to the current estimate (%1)...").arg(live->stage));
  });
  connect(merge_panel_, &MergePanel::posesFound, this, [this, begin_watching](const SharedMergeResult& result, const QVector<int>& frames) {
    const bool first = !merge_animation_->watching();
    merge_animation_->Start(result, frames);
    if (first) begin_watching();
    statusBar()->showMessage(tr("Frames placed: moving them into place while the model is fused..."));
  });
  // The merged model comes once the frames have been seen moving all the way into place.
  connect(merge_panel_, &MergePanel::merged, this, [this](const QString& model_path) {
    auto show_model = [this, model_path] {
      view_panel_->SetShading(Shading::kColor);  // the merged model in its measured colors
      OpenFileInBackground(model_path);
    };
    if (!merge_animation_->running()) return show_model();
    connect(merge_animation_, &MergeAnimation::finished, this, show_model, Qt::SingleShotConnection);
  });
  connect(merge_panel_, &MergePanel::mergeFinished, this, [this](bool ok, bool cancelled) {
    if (!ok) merge_animation_->Stop();
    if (cancelled) statusBar()->showMessage(tr("Merge cancelled"), 5000);
  });
  connect(controller_, &RigController::scanFinished, this,
          [this](const QString& project_dir, int frames_done, bool) {
            // Listed again even when it was listed while the scan went on (frames were missing).
            if (frames_done > 0) merge_panel_->SetProject(project_dir);
          });
}

void MainWindow::ShowProjectToMerge(const QString& project_dir) {
  if (project_dir != merge_panel_->project_dir()) merge_panel_->SetProject(project_dir);
}

}  // namespace colorscan::ui
