// GUI tests of the merge view on a small simulated scan (3 upright frames, every 2nd step):
// the checked frames are merged on a worker thread while the window watches (each frame's
// state, the frames drawn moving from where they were scanned to where they were placed, the
// progress and the current error), the merged model is written and shown; leaving a frame
// out, not overwriting a model without asking, and cancelling. Run under Xvfb.

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>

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

#include "app/evaluation/ground_truth.h"
#include "app/merge/merge_accuracy.h"
#include "app/merge/merge_job.h"
#include "app/project/project.h"
#include "app/scan/scan_session.h"
#include "core/io/ply.h"
#include "hardware/rig.h"
#include "hardware/sim/sim_world.h"
#include "tests/ui/pixel_census.h"
#include "tests/ui/wait_for.h"
#include "ui/main_window.h"
#include "ui/merge/manual_align_panel.h"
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
    // sim:ideal: with speckle (sim) these three sparse frames 47 degrees apart no longer find
    // their first alignment (docs/merging.md, "Speckle"); the merge view, not that, is tested here.
    hw::Rig rig = hw::OpenRig("sim:ideal");
    app::ScanOptions scan;
    scan.frames = kFrames;
    scan.project_dir = *root_ + "/template";
    scan.frame.step_stride = 2;  // at 4 the lines are too far apart for frames 47 degrees apart to register
    app::PrepareOutputDirectory(scan.project_dir, false);
    core::SilentProgress progress;
    app::ScanProject(rig, rig.simulation->true_calibration(), "sim:ideal", "simulator truth", scan, progress);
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

nlohmann::json ReadJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

Eigen::Matrix4d MatrixOf(const nlohmann::json& rows) {
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = rows[std::size_t(r)][std::size_t(c)].get<double>();
  return m;
}

// Points of `frame` (its own coordinates) whose true place in the model lies on the placed
// frames' points (within 0.3 mm of one), spread out: each the farthest from those before.
std::vector<Eigen::Vector3f> MatchablePoints(const core::PointCloud& frame, const Eigen::Isometry3d& true_pose,
                                             const std::vector<Eigen::Vector3f>& model, std::size_t count) {
  std::vector<Eigen::Vector3f> candidates;
  for (std::size_t i = 0; i < frame.size(); i += 97) {
    const Eigen::Vector3f there = true_pose.cast<float>() * frame.positions_mm[i];
    const bool on_model = std::any_of(model.begin(), model.end(), [&](const Eigen::Vector3f& m) { return (m - there).squaredNorm() < 0.09f; });
    if (on_model) candidates.push_back(frame.positions_mm[i]);
  }
  std::vector<Eigen::Vector3f> chosen;
  if (candidates.empty()) return chosen;
  chosen.push_back(candidates.front());
  while (chosen.size() < count && chosen.size() < candidates.size()) {
    auto distance_to_chosen = [&](const Eigen::Vector3f& p) {
      float nearest = std::numeric_limits<float>::max();
      for (const auto& c : chosen) nearest = std::min(nearest, (p - c).norm());
      return nearest;
    };
    chosen.push_back(*std::max_element(candidates.begin(), candidates.end(), [&](const auto& a, const auto& b) {
      return distance_to_chosen(a) < distance_to_chosen(b);
    }));
  }
  return chosen;
}

TEST_F(MergeViewTest, FramesFollowTheLiveEstimatesThenEndOnTheRegistrationJsonPoses) {
  QSignalSpy live(panel_, &MergePanel::livePoses);
  QSignalSpy finished(panel_, &MergePanel::mergeFinished);
  QSignalSpy animated(window_->merge_animation(), &MergeAnimation::finished);
  int live_before_result = -1, drawn_before_result = 0, estimates_before_result = 0;
  bool result_came = false;
  QObject::connect(panel_, &MergePanel::posesFound, window_.get(), [&] {
    result_came = true;
    live_before_result = int(live.size());
    estimates_before_result = window_->merge_animation()->estimates_followed();
  });
  QObject::connect(window_->merge_animation(), &MergeAnimation::stepShown, window_.get(), [&] {
    if (!result_came) ++drawn_before_result;
  });
  QTest::mouseClick(MergeButton(), Qt::LeftButton);
  ASSERT_TRUE(WaitForMerge(finished)) << panel_->status_text().toStdString();
  ASSERT_TRUE(finished.front().at(0).toBool()) << panel_->status_text().toStdString();
  ASSERT_TRUE(WaitFor([&] { return !animated.isEmpty(); }, 60000));

  // Estimates reached the viewport, and were drawn, while the registration still ran.
  EXPECT_GT(live_before_result, 0);
  EXPECT_GT(estimates_before_result, 0);
  EXPECT_GT(drawn_before_result, 0);
  const QString stage = live.front().at(0).value<SharedLivePoses>()->stage;
  EXPECT_TRUE(stage == "initial alignment" || stage == "pose graph") << stage.toStdString();
  // What the live view cost the merge (docs/BENCHMARKS.md; a figure, not a test).
  ASSERT_NE(panel_->pose_relay(), nullptr);
  std::cout << "live poses: " << panel_->pose_relay()->offered() << " estimates offered, " << live.size()
            << " delivered, " << 1000 * panel_->pose_relay()->seconds_offering() << " ms on the registering thread, registration "
            << panel_->last_result()->seconds_register << " s\n";

  // The poses drawn last are registration.json's.
  const nlohmann::json json = ReadJson(project_ + "/registration.json");
  const auto& shown = window_->merge_animation()->shown_poses();
  ASSERT_EQ(shown.size(), std::size_t(kFrames));
  for (std::size_t f = 0; f < shown.size(); ++f) {
    ASSERT_TRUE(json["frames"][f]["registered"].get<bool>()) << f;
    const Eigen::Matrix4d written = MatrixOf(json["frames"][f]["model_from_frame"]);
    EXPECT_LT((shown[f].linear() - written.topLeftCorner<3, 3>()).cwiseAbs().maxCoeff(), 1e-9) << f;
    EXPECT_LT((shown[f].translation() - written.topRightCorner<3, 1>()).norm(), 1e-6) << f;
  }
}

TEST_F(MergeViewTest, AlignsAFrameLeftUnplacedByPickedPairsToItsTruePose) {
  panel_->SetPlaceByHand({2});
  EXPECT_TRUE(panel_->frame_list()->item(2)->text().contains("(place by hand)"));
  QSignalSpy finished(panel_, &MergePanel::mergeFinished);
  QSignalSpy model_shown(window_.get(), &MainWindow::loadFinished);
  QTest::mouseClick(MergeButton(), Qt::LeftButton);
  ASSERT_TRUE(WaitForMerge(finished)) << panel_->status_text().toStdString();
  ASSERT_TRUE(finished.front().at(0).toBool()) << panel_->status_text().toStdString();
  ASSERT_TRUE(WaitFor([&] { return !model_shown.isEmpty(); }, 60000));  // the model of frames 0 and 1
  EXPECT_TRUE(panel_->frame_list()->item(2)->text().contains("NOT placed")) << panel_->frame_list()->item(2)->text().toStdString();
  EXPECT_FALSE(ReadJson(project_ + "/registration.json")["frames"][2]["registered"].get<bool>());
  const std::size_t model_points_before = core::ReadPly(project_ + "/model.ply").size();

  // The alignment mode, from the Merge panel.
  auto* align = panel_->findChild<QPushButton*>("merge_align");
  panel_->frame_list()->setCurrentRow(1);
  EXPECT_FALSE(align->isEnabled());  // frame 1 is placed
  panel_->frame_list()->setCurrentRow(2);
  ASSERT_TRUE(align->isEnabled());
  QTest::mouseClick(align, Qt::LeftButton);
  ManualAlignPanel* mode = window_->align_panel();
  ASSERT_TRUE(mode->active());
  EXPECT_EQ(mode->merge_index(), 2);

  // Picks at true corresponding points: on the frame (drawn beside the model) and where the
  // ground truth puts them on the model.
  const app::GroundTruth truth = app::ReadGroundTruth(project_ + "/ground_truth");
  const core::PointCloud& frame = panel_->last_result()->registration.objects[2];
  std::vector<Eigen::Vector3f> model;
  const auto& shown = window_->cloud_view().cloud().positions_mm;
  for (std::size_t i = 0; i < shown.size(); ++i)
    if (window_->cloud_view().frame_of_point()[i] != 2) model.push_back(shown[i]);
  const std::vector<Eigen::Vector3f> picks = MatchablePoints(frame, truth.model_from_frame[2], model, 4);
  ASSERT_EQ(picks.size(), 4u);
  auto pick_pair = [&](const Eigen::Vector3f& p) {
    ASSERT_TRUE(mode->PickNearest(p + mode->frame_offset_mm()));
    ASSERT_TRUE(mode->PickNearest(truth.model_from_frame[2].cast<float>() * p));
  };
  pick_pair(picks[0]);
  pick_pair(picks[1]);
  QTest::mouseClick(mode->findChild<QPushButton*>("align_join"), Qt::LeftButton);
  EXPECT_TRUE(mode->message_text().contains("pick at least 3")) << mode->message_text().toStdString();
  EXPECT_FALSE(mode->busy());
  pick_pair(picks[2]);
  pick_pair(picks[3]);
  ASSERT_EQ(mode->pairs().size(), 4u);
  ASSERT_EQ(mode->residuals_mm().size(), 4u) << mode->message_text().toStdString();
  for (const double r : mode->residuals_mm()) EXPECT_LT(r, 1.0);
  window_->findChild<QDockWidget*>("align_dock")->raise();  // (for the screenshot)
  WaitFor([this] { return window_->viewport()->progressive_complete(); }, 10000);
  SaveWindowShot(*window_, "gui_align_by_hand");

  QSignalSpy joined(mode, &ManualAlignPanel::joined);
  QSignalSpy loaded(window_.get(), &MainWindow::loadFinished);
  QTest::mouseClick(mode->findChild<QPushButton*>("align_join"), Qt::LeftButton);
  ASSERT_TRUE(WaitFor([&] { return !joined.isEmpty(); }, 120000)) << mode->message_text().toStdString();
  EXPECT_FALSE(mode->active());

  // registration.json now places frame 2, within the floors of the true pose.
  const nlohmann::json json = ReadJson(project_ + "/registration.json");
  ASSERT_TRUE(json["frames"][2]["registered"].get<bool>());
  std::vector<Eigen::Isometry3d> poses(kFrames);
  for (int f = 0; f < kFrames; ++f) poses[f].matrix() = MatrixOf(json["frames"][std::size_t(f)]["model_from_frame"]);
  const app::PoseErrors errors = app::MeasurePoseErrors(poses, {false, false, true}, truth);
  EXPECT_LT(errors.rotation_deg[2], 0.05);
  EXPECT_LT(errors.translation_mm[2], 0.05);
  std::cout << "frame 2 placed by hand: " << errors.rotation_deg[2] << " deg, " << errors.translation_mm[2] << " mm off the truth\n";
  EXPECT_FALSE(json.contains("message"));  // no frame left unplaced
  EXPECT_TRUE(panel_->frame_list()->item(2)->text().contains("placed by hand")) << panel_->frame_list()->item(2)->text().toStdString();

  // The model was fused again with the frame, and is what the view shows.
  ASSERT_TRUE(WaitFor([&] { return !loaded.isEmpty(); }, 60000));
  const std::size_t model_points = core::ReadPly(project_ + "/model.ply").size();
  EXPECT_GT(model_points, model_points_before);
  EXPECT_EQ(window_->cloud_view().point_count(), model_points);
}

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
  ASSERT_GE(int(frame_1_point.size()), MergeAnimation::kSteps + 1);
  const float moved = (frame_1_point.back() - frame_1_point.front()).norm();
  EXPECT_GT(moved, 5.0f);  // it moved
  // In steps, not a jump: some drawing shows it part of the way.
  EXPECT_TRUE(std::any_of(frame_1_point.begin(), frame_1_point.end(), [&](const Eigen::Vector3f& p) {
    const float along = (p - frame_1_point.front()).norm();
    return along > 0.1f * moved && along < 0.9f * moved;
  }));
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
