// GUI tests of the workstation on the simulated rig: a scan from the scan panel (the cloud
// grows live and is drawn; the project is written; the laser is off after), pause and cancel,
// a scan that is refused, the laser alignment mode, and the live camera view. Run under Xvfb.

#include <algorithm>

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QFile>
#include <QLabel>
#include <QListWidget>
#include <QMessageBox>
#include <QPushButton>
#include <QSpinBox>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>

#include <gtest/gtest.h>

#include "tests/ui/pixel_census.h"
#include "tests/ui/wait_for.h"
#include "ui/main_window.h"
#include "ui/panels/camera_view_panel.h"
#include "ui/panels/rig_panel.h"
#include "ui/panels/scan_panel.h"
#include "ui/rig/rig_controller.h"
#include "ui/viewport/measure_tool.h"
#include "ui/viewport/vtk_viewport.h"

namespace colorscan::ui {
namespace {

using namespace colorscan::ui::test;

// (QSignalSpy records a signal in the thread that emits it, so a spy on the controller fires
// before the window's queued slots have run: tests wait for the panels as well.)

class RigWindowTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(dir_.isValid());
    window_ = std::make_unique<MainWindow>(MainWindowOptions{.rig_spec = "sim"});
    window_->viewport()->SetBackgroundColor(kBackground);
    QObject::connect(window_->controller(), &RigController::stateChanged, window_.get(),
                     [this](const RigState& state) { state_ = state; });
    window_->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
    ASSERT_TRUE(WaitFor([this] { return state_.open; }, 60000)) << "the simulated rig did not open";
  }

  long CloudPixels() {
    WaitFor([this] { return window_->viewport()->progressive_complete(); }, 10000);
    const QImage image = window_->viewport()->grabFramebuffer();
    SaveForInspection(image);
    return image.width() * image.height() - Count(image, Pixel::kBackground, image.rect()).count;
  }

  QMessageBox* ErrorBox() { return window_->findChild<QMessageBox*>("error_box"); }

  QTemporaryDir dir_;
  std::unique_ptr<MainWindow> window_;
  RigState state_;
};

TEST_F(RigWindowTest, ScansAFrameWatchesTheCloudGrowAndDrawsIt) {
  QSignalSpy live(window_->controller(), &RigController::livePoints);
  QSignalSpy finished(window_->controller(), &RigController::scanFinished);
  const QString project = dir_.filePath("project");
  ScanPanel* scan = window_->scan_panel();
  scan->SetProjectDir(project);
  scan->SetFrames(1);
  scan->SetStepStride(3);  // about 130 laser pictures: laser lines about 1.4 mm apart
  QTest::mouseClick(scan->findChild<QPushButton*>("scan_start"), Qt::LeftButton);
  ASSERT_TRUE(WaitFor([&] { return !finished.isEmpty(); }, 120000)) << "the scan did not end";
  ASSERT_TRUE(WaitFor([&] { return !scan->scanning(); }, 5000));  // the panel has seen it too
  EXPECT_EQ(finished.front().at(1).toInt(), 1);      // frames done
  EXPECT_FALSE(finished.front().at(2).toBool());    // not cancelled
  EXPECT_GE(live.size(), 2);  // the cloud was shown while the sweep went on, not only at the end

  EXPECT_TRUE(QFile::exists(project + "/project.json"));
  EXPECT_TRUE(QFile::exists(project + "/frames/frame_000.ply"));
  ASSERT_EQ(scan->frame_list()->count(), 1);
  EXPECT_EQ(scan->frame_list()->item(0)->checkState(), Qt::Checked);
  EXPECT_FALSE(scan->frame_list()->item(0)->icon().isNull());  // the color picture's thumbnail
  EXPECT_TRUE(scan->status_text().startsWith("Done")) << scan->status_text().toStdString();

  // The frame read back from the project is what the viewport shows, and it is drawn.
  ASSERT_TRUE(WaitFor([this] { return !window_->busy(); }, 30000));
  EXPECT_GT(window_->cloud_view().point_count(), 5000u);
  EXPECT_GT(CloudPixels(), 2000);
  EXPECT_FALSE(window_->camera_view()->picture().image.isNull());
  EXPECT_TRUE(WaitFor([this] { return !state_.scanning; }, 5000));
  EXPECT_FALSE(state_.laser_on);  // laser safety: off once the scan is over
  SaveWindowShot(*window_, "gui_scan");

  // Measure on the scanned frame: a click near the middle of the view, then one 30 px or more
  // to the right, pick two points of the object a few mm apart. At this step stride the laser
  // lines lie a few pixels apart on screen and a click between two lines picks nothing, so each
  // click moves on to the right until it lands on a line.
  window_->findChild<QAction*>("measure_action")->setChecked(true);
  const QPointF centre(window_->viewport()->width() / 2.0, window_->viewport()->height() / 2.0);
  double dx = 0;  // where the last click was, right of the centre
  const auto click_until_picks = [&](std::size_t picks) {
    for (const double end = dx + 30; dx <= end; dx += 3) {
      QTest::mouseClick(window_->viewport(), Qt::LeftButton, Qt::NoModifier, (centre + QPointF(dx, 0)).toPoint());
      if (window_->measure_tool()->picks_mm().size() == picks) return;
    }
  };
  click_until_picks(1);
  ASSERT_EQ(window_->measure_tool()->picks_mm().size(), 1u);
  dx += 30;
  click_until_picks(2);
  ASSERT_EQ(window_->measure_tool()->picks_mm().size(), 2u);
  ASSERT_TRUE(window_->measure_tool()->distance_mm().has_value());
  // The picks are points of the scanned cloud (the first may be on the support, the second on
  // the object: the view looks down on both), and the distance shown is theirs.
  const auto& picks = window_->measure_tool()->picks_mm();
  for (const Eigen::Vector3f& pick : picks) {
    const auto& points = window_->cloud_view().cloud().positions_mm;
    EXPECT_TRUE(std::any_of(points.begin(), points.end(), [&](const Eigen::Vector3f& p) { return p == pick; }))
        << pick.transpose();
  }
  EXPECT_GT(*window_->measure_tool()->distance_mm(), 0.5);
  EXPECT_NEAR(*window_->measure_tool()->distance_mm(), (picks[1] - picks[0]).cast<double>().norm(), 1e-4);
  EXPECT_TRUE(window_->statusBar()->currentMessage().startsWith("Distance"));
  WaitFor([this] { return window_->viewport()->progressive_complete(); }, 10000);
  SaveWindowShot(*window_, "gui_measure");

  // And export what is shown.
  QSignalSpy exported(window_.get(), &MainWindow::exportFinished);
  window_->ExportInBackground(dir_.filePath("model.ply"));
  ASSERT_TRUE(exported.wait(30000));
  EXPECT_TRUE(exported.front().at(0).toBool());
  EXPECT_TRUE(QFile::exists(dir_.filePath("model.ply")));
}

TEST_F(RigWindowTest, PauseHoldsTheScanWithTheLaserOffAndCancelKeepsFinishedFrames) {
  QSignalSpy progress(window_->controller(), &RigController::scanProgress);
  QSignalSpy finished(window_->controller(), &RigController::scanFinished);
  ScanPanel* scan = window_->scan_panel();
  scan->SetProjectDir(dir_.filePath("paused"));
  scan->SetFrames(5);
  scan->SetStepStride(8);
  scan->Start();
  ASSERT_TRUE(WaitFor([&] { return !progress.isEmpty(); }, 60000));
  scan->TogglePause();
  // A picture in flight may still finish, however slowly a loaded machine takes it: wait for
  // a second without reports, then nothing more may come while paused.
  qsizetype reports = progress.size();
  QElapsedTimer quiet;
  quiet.start();
  ASSERT_TRUE(WaitFor([&] {
    if (progress.size() != reports) reports = progress.size(), quiet.restart();
    return quiet.elapsed() > 1000;
  }, 60000));
  QTest::qWait(1000);
  EXPECT_EQ(progress.size(), reports);  // nothing moves while paused
  EXPECT_TRUE(finished.isEmpty());      // paused, not over
  EXPECT_FALSE(state_.laser_on);
  EXPECT_TRUE(scan->status_text().contains("Paused"));
  scan->TogglePause();  // resume
  EXPECT_TRUE(WaitFor([&] { return progress.size() > reports; }, 30000));
  scan->Cancel();
  ASSERT_TRUE(WaitFor([&] { return !finished.isEmpty(); }, 60000));
  ASSERT_TRUE(WaitFor([&] { return !scan->scanning(); }, 5000));
  EXPECT_TRUE(finished.front().at(2).toBool());  // cancelled
  const int kept = finished.front().at(1).toInt();
  EXPECT_LT(kept, 5);
  EXPECT_EQ(scan->frame_list()->count(), kept);
  EXPECT_TRUE(WaitFor([this] { return !state_.scanning; }, 5000));
  EXPECT_FALSE(state_.laser_on);
}

TEST_F(RigWindowTest, AScanIntoAFolderInUseIsRefusedWithAMessageAndNothingOverwritten) {
  const QString project = dir_.filePath("taken");
  QDir().mkpath(project);
  QFile keep(project + "/notes.txt");
  ASSERT_TRUE(keep.open(QIODevice::WriteOnly));
  keep.write("mine");
  keep.close();
  QSignalSpy finished(window_->controller(), &RigController::scanFinished);
  window_->scan_panel()->SetProjectDir(project);
  window_->scan_panel()->Start();
  ASSERT_TRUE(WaitFor([&] { return !finished.isEmpty(); }, 30000));
  ASSERT_TRUE(WaitFor([this] { return !window_->scan_panel()->scanning(); }, 5000));
  ASSERT_TRUE(WaitFor([this] { return ErrorBox() != nullptr; }, 5000));
  EXPECT_TRUE(ErrorBox()->informativeText().contains("not empty")) << ErrorBox()->informativeText().toStdString();
  EXPECT_TRUE(window_->statusBar()->currentMessage().contains("Scan failed"));
  EXPECT_EQ(QDir(project).entryList(QDir::NoDotAndDotDot | QDir::AllEntries), QStringList{"notes.txt"});
  ErrorBox()->close();
  // The window goes on working: the start button is back.
  EXPECT_TRUE(WaitFor([this] { return window_->scan_panel()->findChild<QPushButton*>("scan_start")->isEnabled(); }, 5000));
}

TEST_F(RigWindowTest, AlignmentModeAsksFirstWarnsAndTurnsTheLaserOffByItself) {
  RigPanel* panel = window_->rig_panel();
  panel->findChild<QSpinBox*>("alignment_timeout")->setValue(1);
  panel->RequestAlignment();
  auto* confirm = panel->findChild<QMessageBox*>("alignment_confirm_box");
  ASSERT_NE(confirm, nullptr);
  QApplication::processEvents();
  EXPECT_FALSE(state_.laser_on);  // nothing happens before the confirmation
  QTest::mouseClick(confirm->button(QMessageBox::Yes), Qt::LeftButton);
  ASSERT_TRUE(WaitFor([this] { return state_.laser_on; }, 5000));
  EXPECT_GT(state_.alignment_seconds_left, 0);
  EXPECT_TRUE(panel->laser_warning()->isVisible());
  EXPECT_TRUE(panel->laser_warning()->text().contains("LASER ON"));
  SaveWindowShot(*window_, "gui_alignment");
  // Off by itself after the 1 s timeout, the warning gone.
  ASSERT_TRUE(WaitFor([this] { return !state_.laser_on; }, 4000));
  EXPECT_FALSE(panel->laser_warning()->isVisible());
}

TEST_F(RigWindowTest, AlignmentModeCancelledLeavesTheLaserOff) {
  RigPanel* panel = window_->rig_panel();
  panel->RequestAlignment();
  auto* confirm = panel->findChild<QMessageBox*>("alignment_confirm_box");
  ASSERT_NE(confirm, nullptr);
  QTest::mouseClick(confirm->button(QMessageBox::Cancel), Qt::LeftButton);
  QTest::qWait(300);
  EXPECT_FALSE(state_.laser_on);
  EXPECT_FALSE(panel->laser_warning()->isVisible());
}

TEST_F(RigWindowTest, LaserPictureShowsTheExtractedLine) {
  QSignalSpy pictures(window_->controller(), &RigController::pictureTaken);
  const int middle = state_.first_step + state_.step_count / 2;
  QMetaObject::invokeMethod(window_->controller(), [c = window_->controller(), middle] {
    c->MoveStepper(middle);
    c->TakePicture(true);
  }, Qt::QueuedConnection);
  ASSERT_TRUE(WaitFor([&] { return !pictures.isEmpty(); }, 60000));
  QApplication::processEvents();
  const LivePicture& picture = window_->camera_view()->picture();
  EXPECT_TRUE(picture.laser);
  EXPECT_EQ(picture.step, middle);
  // The line crosses the object: hundreds of the 1024 rows (820 on the built-in object).
  EXPECT_GT(picture.line_px.size(), 200);
  EXPECT_TRUE(window_->camera_view()->caption().contains("line found"));
  EXPECT_TRUE(WaitFor([this] { return !state_.laser_on; }, 2000));  // only for the grab
  // The drawn view has the line's color where the line is.
  const QImage drawn = window_->camera_view()->Render(QSize(640, 512));
  long green = 0;
  for (int y = 0; y < drawn.height(); ++y)
    for (int x = 0; x < drawn.width(); ++x) {
      const QRgb p = drawn.pixel(x, y);
      if (qGreen(p) > 200 && qRed(p) < 60 && qBlue(p) < 140) ++green;
    }
  EXPECT_GT(green, 200);
  SaveWindowShot(*window_, "gui_laser_picture");
}

}  // namespace
}  // namespace colorscan::ui
