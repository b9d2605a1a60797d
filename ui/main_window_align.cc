// The main window's alignment by hand: the "Align by hand" dock, started from the Merge panel
// on a frame the merge did not place; when the frame has joined, the model fused again is shown.

#include <QAction>
#include <QDockWidget>
#include <QStatusBar>

#include "ui/main_window.h"
#include "ui/merge/manual_align_panel.h"
#include "ui/panels/merge_panel.h"
#include "ui/panels/view_panel.h"
#include "ui/viewport/measure_tool.h"

namespace colorscan::ui {

void MainWindow::CreateAlignDock(QDockWidget* tab_with) {
  align_panel_ = new ManualAlignPanel(viewport_, cloud_view_.get(), overlay_.get(), this);
  auto* dock = new QDockWidget(tr("Align by hand"), this);
  dock->setObjectName(QStringLiteral("align_dock"));
  dock->setWidget(align_panel_);
  addDockWidget(Qt::RightDockWidgetArea, dock);
  tabifyDockWidget(tab_with, dock);

  connect(merge_panel_, &MergePanel::alignRequested, this, [this, dock](int merge_index) {
    // A model still being read would replace the alignment's scene when it is shown.
    if (busy()) return statusBar()->showMessage(tr("Align by hand: wait until the model is shown, then press again"), 10000);
    // One picking tool at a time: clicks now make pairs, not measurements.
    if (auto* measure = findChild<QAction*>(QStringLiteral("measure_action"))) measure->setChecked(false);
    measure_tool_->Clear();
    align_panel_->Begin(merge_panel_->last_result(), merge_index, merge_panel_->merged_frames());
    view_panel_->CloudChanged();
    view_panel_->SetShading(Shading::kFrame);
    dock->raise();
    statusBar()->showMessage(tr("Align by hand: click a point on the frame, then the same point on the model"));
  });
  connect(align_panel_, &ManualAlignPanel::joined, this, [this](const SharedMergeResult& result, int merge_index) {
    merge_panel_->FramePlacedByHand(result, merge_index);
    view_panel_->SetShading(Shading::kColor);
    OpenFileInBackground(QString::fromStdString(result->model_path));
  });
  connect(align_panel_, &ManualAlignPanel::failed, this,
          [this](const QString& message) { statusBar()->showMessage(tr("Align by hand: %1").arg(message), 10000); });
}

}  // namespace colorscan::ui
