// GUI tests of the merge view on a small simulated scan (3 upright frames, every 2nd step):
// the checked frames are merged on a worker thread while the window watches (each frame's
// state, the frames drawn moving from where they were scanned to where they were placed, the
// progress and the current error), the merged model is written and shown; leaving a frame
// out, not overwriting a model without asking, and cancelling. Run under Xvfb.

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <QAction>
#include <QCheckBox>
#include <QDockWidget>
#include <QFile>
#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "app/merge/merge_job.h"
#include "app/project/project.h"
#include "app/scan/scan_session.h"
#include "core/io/ply.h"
#include "hardware/rig.h"
#include "hardware/sim/sim_world.h"
#include "tests/ui/pixel_census.h"
#include "tests/ui/wait_for.h"
#include "ui/main_window.h"
#include "ui/merge/merge_animation.h"
#include "ui/panels/merge_panel.h"
#include "ui/viewport/measure_tool.h"
#include "ui/viewport/vtk_viewport.h"

namespace colorscan::ui {
namespace {

namespace fs = std::filesystem;
using namespace colorscan::ui::test;

constexpr int kFrames = 3;  // upright, about 47 degrees apart (hardware/sim/sim_world.cc)

class MergeViewTest : public ::testing::Test {
 protected:
  // One small scan for the suite, made without the window (the scan's GUI has its own tests).
  static void SetUpTestSuite() {
    root_ = new std::string((fs::temp_directory_path() / ("colorscan_ui_merge_" + std::to_string(::getpid()))).string());
    fs::remove_all(*root_);
    fs::create_directories(*root_);
    hw::Rig rig = hw::OpenRig("sim");
    app::ScanOptions scan;
    scan.frames = kFrames;
    scan.project_dir = *root_ + "/template";
    scan.frame.step_stride = 2;  // at 4 the lines are too far apart for frames 47 degrees apart to register
    app::PrepareOutputDirectory(scan.project_dir, false);
    core::SilentProgress progress;
    app::ScanProject(rig, rig.simulation->true_calibration(), "sim", "simulator truth", scan, progress);
  }
  static void TearDownTestSuite() {
    fs::remove_all(*root_);
    delete root_;
  }

  void SetUp() override {
    // Each test merges its own copy (a merge writes into the project).
    project_ = *root_ + "/" + ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::copy(*root_ + "/template", project_, fs::copy_options::recursive);
    window_ = std::make_unique<MainWindow>(MainWindowOptions{});  // no rig: merging needs none
    window_->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
    ASSERT_TRUE(window_->OpenFile(QString::fromStdString(project_)));
    panel_ = window_->merge_panel();
    ASSERT_EQ(panel_->frame_list()->count(), kFrames);
  }

  QPushButton* MergeButton() { return panel_->findChild<QPushButton*>("merge_start"); }
  bool WaitForMerge(QSignalSpy& finished) { return WaitFor([&] { return !finished.isEmpty(); }, 240000); }

  static std::string* root_;
  std::string project_;
  std::unique_ptr<MainWindow> window_;
  MergePanel* panel_ = nullptr;
};

std::string* MergeViewTest::root_ = nullptr;

TEST_F(MergeViewTest, MergesTheCheckedFramesWatchingThemMoveIntoPlaceThenShowsTheModel) {
  QSignalSpy poses(panel_, &MergePanel::posesFound);
  QSignalSpy finished(panel_, &MergePanel::mergeFinished);
  QSignalSpy loaded(window_.get(), &MainWindow::loadFinished);
  // Where the first point of frame 1 is drawn at each step of the move.
  std::vector<Eigen::Vector3f> frame_1_point;
  QObject::connect(window_->merge_animation(), &MergeAnimation::stepShown, window_.get(), [&](int step) {
    const auto& frames = window_->cloud_view().frame_of_point();
    const auto it = std::find(frames.begin(), frames.end(), 1);
    if (it != frames.end()) frame_1_point.push_back(window_->cloud_view().cloud().positions_mm[std::size_t(it - frames.begin())]);
    if (step == 1) {
      EXPECT_EQ(window_->cloud_view().style().shading, Shading::kFrame);  // frames told apart
    }
    if (step == MergeAnimation::kSteps / 2) SaveWindowShot(*window_, "gui_merge_moving");
  });
  window_->findChild<QDockWidget*>("merge_dock")->raise();  // (for the screenshots)
  QTest::mouseClick(MergeButton(), Qt::LeftButton);
  EXPECT_TRUE(panel_->merging());
  EXPECT_FALSE(MergeButton()->isEnabled());
  ASSERT_TRUE(WaitForMerge(finished)) << panel_->status_text().toStdString();
  EXPECT_TRUE(finished.front().at(0).toBool()) << panel_->status_text().toStdString();
  ASSERT_EQ(poses.size(), 1);  // the poses came before the end
  for (int row = 0; row < kFrames; ++row)
    EXPECT_TRUE(panel_->frame_list()->item(row)->text().contains("placed, RMS")) << panel_->frame_list()->item(row)->text().toStdString();
  EXPECT_TRUE(panel_->error_text().contains("RMS")) << panel_->error_text().toStdString();
  auto* progress = panel_->findChild<QProgressBar*>("merge_progress");
  EXPECT_EQ(progress->value(), progress->maximum());

  // Frame 1 was drawn at every step, starting where it was scanned and moving to its pose.
  ASSERT_TRUE(WaitFor([&] { return !loaded.isEmpty(); }, 60000)) << "the merged model was not shown";
  ASSERT_EQ(int(frame_1_point.size()), MergeAnimation::kSteps + 1);
  EXPECT_GT((frame_1_point.front() - frame_1_point.back()).norm(), 5.0f);  // it moved
  const float halfway = (frame_1_point[MergeAnimation::kSteps / 2] - frame_1_point.front()).norm();
  EXPECT_GT(halfway, 0.1f * (frame_1_point.back() - frame_1_point.front()).norm());  // in steps, not a jump
  const auto& result = *poses.front().at(0).value<SharedMergeResult>();
  const Eigen::Vector3f scanned = result.registration.objects[1].positions_mm[0];
  EXPECT_LT((frame_1_point.front() - scanned).norm(), 1e-3f);
  EXPECT_LT((frame_1_point.back() - (result.registration.model_from_frame[1].cast<float>() * scanned)).norm(), 1e-3f);

  // The merged model: written, read back, and it is what the view shows.
  const std::string model = project_ + "/model.ply";
  ASSERT_TRUE(fs::exists(model));
  EXPECT_TRUE(loaded.front().at(0).toBool());
  EXPECT_EQ(window_->cloud_view().point_count(), core::ReadPly(model).size());
  EXPECT_TRUE(window_->cloud_view().frame_of_point().empty());  // one model, no frames
  EXPECT_EQ(window_->cloud_view().style().shading, Shading::kColor);
  WaitFor([this] { return window_->viewport()->progressive_complete(); }, 10000);
  SaveWindowShot(*window_, "gui_merge_done");

  // Measure on the model (two clicks near the middle of the view pick two of its points) and
  // export it: the file read back holds the model shown.
  window_->findChild<QAction*>("measure_action")->setChecked(true);
  const QPoint centre(window_->viewport()->width() / 2, window_->viewport()->height() / 2);
  QTest::mouseClick(window_->viewport(), Qt::LeftButton, Qt::NoModifier, centre);
  QTest::mouseClick(window_->viewport(), Qt::LeftButton, Qt::NoModifier, centre + QPoint(30, 0));
  ASSERT_TRUE(window_->measure_tool()->distance_mm().has_value());
  EXPECT_GT(*window_->measure_tool()->distance_mm(), 0.5);
  EXPECT_LT(*window_->measure_tool()->distance_mm(), 60.0);
  WaitFor([this] { return window_->viewport()->progressive_complete(); }, 10000);
  SaveWindowShot(*window_, "gui_merge_measure");
  QSignalSpy exported(window_.get(), &MainWindow::exportFinished);
  const std::string exported_path = project_ + "/exported.ply";
  window_->ExportInBackground(QString::fromStdString(exported_path));
  ASSERT_TRUE(exported.wait(60000));
  EXPECT_TRUE(exported.front().at(0).toBool());
  EXPECT_EQ(core::ReadPly(exported_path).size(), window_->cloud_view().point_count());
}

TEST_F(MergeViewTest, LeavesOutUncheckedFramesAndReplacesAModelOnlyWhenAsked) {
  const std::string model = project_ + "/model.ply";
  { std::ofstream(model) << "mine"; }
  panel_->frame_list()->item(2)->setCheckState(Qt::Unchecked);
  EXPECT_EQ(panel_->checked_frames(), (QVector<int>{0, 1}));
  QSignalSpy finished(panel_, &MergePanel::mergeFinished);
  QTest::mouseClick(MergeButton(), Qt::LeftButton);
  EXPECT_FALSE(panel_->merging());  // refused at once, the model as it was
  EXPECT_TRUE(panel_->status_text().contains("exists")) << panel_->status_text().toStdString();
  std::ifstream in(model);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "mine");

  panel_->SetReplace(true);
  QTest::mouseClick(MergeButton(), Qt::LeftButton);
  ASSERT_TRUE(WaitForMerge(finished));
  EXPECT_TRUE(finished.front().at(0).toBool()) << panel_->status_text().toStdString();
  EXPECT_TRUE(panel_->frame_list()->item(2)->text().contains("left out"));
  EXPECT_GT(core::ReadPly(model).size(), 1000u);
  std::ifstream registration(project_ + "/registration.json");
  const nlohmann::json json = nlohmann::json::parse(registration);
  ASSERT_EQ(json["frames"].size(), 2u);
  EXPECT_EQ(json["frames"][0]["file"], app::FrameFileName(0));
  EXPECT_EQ(json["frames"][1]["file"], app::FrameFileName(1));
}

TEST_F(MergeViewTest, CancelStopsTheMergeAndWritesNothing) {
  QSignalSpy finished(panel_, &MergePanel::mergeFinished);
  QTest::mouseClick(MergeButton(), Qt::LeftButton);
  QTest::mouseClick(panel_->findChild<QPushButton*>("merge_cancel"), Qt::LeftButton);
  ASSERT_TRUE(WaitForMerge(finished));
  EXPECT_FALSE(finished.front().at(0).toBool());
  EXPECT_TRUE(finished.front().at(1).toBool());  // cancelled
  EXPECT_TRUE(panel_->status_text().contains("cancelled")) << panel_->status_text().toStdString();
  EXPECT_FALSE(fs::exists(project_ + "/model.ply"));
  EXPECT_FALSE(fs::exists(project_ + "/registration.json"));
  EXPECT_TRUE(MergeButton()->isEnabled());
}

}  // namespace
}  // namespace colorscan::ui
