// GUI tests of the calibration wizards on the simulated rig, walked as a service engineer
// would: the camera wizard (a refused view retaken, views accepted, the result with its
// per-view chart, a view retaken from the result, the save that will not overwrite without
// asking), and the laser wizard (a cancelled sweep with the laser off, a full sweep, the
// per-step chart, the save). The saved files are read back and checked against the
// simulator's true calibration. Run under Xvfb.

#include <cmath>
#include <fstream>
#include <sstream>

#include <QAction>
#include <QCheckBox>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QRegularExpression>
#include <QPushButton>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>

#include <gtest/gtest.h>

#include "core/calibration/calibration_file.h"
#include "hardware/rig.h"
#include "hardware/sim/sim_world.h"
#include "tests/ui/pixel_census.h"
#include "tests/ui/sim_window_fixture.h"
#include "tests/ui/wait_for.h"
#include "ui/calibration/calibration_charts.h"
#include "ui/calibration/camera_calibration_wizard.h"
#include "ui/calibration/laser_calibration_wizard.h"
#include "ui/calibration/save_calibration_page.h"
#include "ui/main_window.h"
#include "ui/rig/rig_controller.h"

namespace colorscan::ui {
namespace {

using namespace colorscan::ui::test;

constexpr int kViews = 4;         // enough for the sim's camera; the wizard's default asks 6
constexpr int kLaserStride = 4;   // about 100 laser pictures

std::string Local(const QString& path) { return QFile::encodeName(path).toStdString(); }

std::string ReadText(const QString& path) {
  std::ifstream in(Local(path));
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

class CalibrationWizardTest : public SimWindowTest {
 protected:
  static void SetUpTestSuite() { truth_ = new core::Calibration(hw::OpenRig("sim").simulation->true_calibration()); }
  static void TearDownTestSuite() { delete truth_; }

  void SetUp() override {
    ASSERT_TRUE(dir_.isValid());
    SimWindowTest::SetUp();
  }

  // Captures one view (the simulator places the target) and accepts it.
  void CaptureAndAccept(QWidget* wizard, int accepted_after) {
    ASSERT_TRUE(Click(Find<QPushButton>(wizard, "capture_view"), 30000));
    QPushButton* accept = Find<QPushButton>(wizard, "accept_view");
    ASSERT_TRUE(Click(accept, 60000)) << Find<QLabel>(wizard, "view_verdict")->text().toStdString();
    auto* views = Find<QListWidget>(wizard, "accepted_views");
    ASSERT_TRUE(WaitFor([&] { return views->count() == accepted_after; }, 30000));
  }

  static core::Calibration* truth_;
  QTemporaryDir dir_;
};

core::Calibration* CalibrationWizardTest::truth_ = nullptr;

TEST_F(CalibrationWizardTest, TheCalibrateMenuOpensEachWizardOnce) {
  auto* camera_action = window_->findChild<QAction*>("calibrate_camera_action");
  auto* laser_action = window_->findChild<QAction*>("calibrate_laser_action");
  ASSERT_NE(camera_action, nullptr);
  ASSERT_NE(laser_action, nullptr);
  camera_action->trigger();
  camera_action->trigger();  // raises the open one
  laser_action->trigger();
  ASSERT_EQ(window_->findChildren<CameraCalibrationWizard*>().size(), 1);
  ASSERT_EQ(window_->findChildren<LaserCalibrationWizard*>().size(), 1);
  auto* camera = window_->findChild<CameraCalibrationWizard*>();
  auto* laser = window_->findChild<LaserCalibrationWizard*>();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(camera));
  ASSERT_TRUE(QTest::qWaitForWindowExposed(laser));
  // The first view can be captured: the wizard's engine started on the rig thread.
  EXPECT_TRUE(WaitFor([&] { return Find<QPushButton>(camera, "capture_view")->isEnabled(); }, 30000));
  camera->reject();
  laser->reject();
  EXPECT_TRUE(WaitFor([this] { return window_->findChildren<QWizard*>().isEmpty(); }, 5000));  // closed and gone
}

TEST_F(CalibrationWizardTest, CameraWizardRetakesRefusedAndFlaggedViewsAndSavesWithoutOverwriting) {
  CameraCalibrationWizard* wizard = window_->OpenCameraWizard(kViews);
  ASSERT_TRUE(QTest::qWaitForWindowExposed(wizard));
  auto* verdict = Find<QLabel>(wizard, "view_verdict");
  auto* accept = Find<QPushButton>(wizard, "accept_view");
  auto* views = Find<QListWidget>(wizard, "accepted_views");

  // A bad placement: the view is refused with its reason, named, and cannot be accepted.
  Find<QCheckBox>(wizard, "sim_out_of_view")->setChecked(true);
  ASSERT_TRUE(Click(Find<QPushButton>(wizard, "capture_view"), 30000));
  QPushButton* retake = Find<QPushButton>(wizard, "retake_view");
  ASSERT_TRUE(WaitFor([&] { return retake->isEnabled(); }, 60000));
  EXPECT_TRUE(verdict->text().contains("view 1 is refused")) << verdict->text().toStdString();
  EXPECT_FALSE(accept->isEnabled());
  // The refused view is framed in red on the picture.
  const QImage drawn = Find<DetectionView>(wizard, "detection_view")->Render(QSize(320, 256));
  long red = 0;
  for (int y = 0; y < drawn.height(); ++y)
    for (int x = 0; x < drawn.width(); ++x)
      if (qRed(drawn.pixel(x, y)) > 200 && qGreen(drawn.pixel(x, y)) < 60) ++red;
  EXPECT_GT(red, 2000);  // the frame: about 6 px around the picture
  SaveWindowShot(*wizard, "wizard_camera_refused");
  QTest::mouseClick(retake, Qt::LeftButton);
  Find<QCheckBox>(wizard, "sim_out_of_view")->setChecked(false);

  for (int i = 1; i <= kViews; ++i) ASSERT_NO_FATAL_FAILURE(CaptureAndAccept(wizard, i));
  EXPECT_EQ(views->item(0)->text(), "view 1");  // the retake kept the refused view's name
  EXPECT_GT(Find<CoverageMap>(wizard, "coverage_map")->covered_cells(), 8);
  SaveWindowShot(*wizard, "wizard_camera_views");

  // Compute: the result page with one bar per view.
  ASSERT_TRUE(WaitFor([&] { return NextEnabled(wizard); }, 10000));
  wizard->next();
  ASSERT_EQ(wizard->currentId(), CameraCalibrationWizard::kResultPage);
  ASSERT_TRUE(WaitFor([&] { return NextEnabled(wizard); }, 120000)) << Find<QLabel>(wizard, "flagged_views")->text().toStdString();
  auto* chart = Find<ResidualChart>(wizard, "view_error_chart");
  EXPECT_EQ(chart->bars().size(), kViews);
  EXPECT_TRUE(Find<QPlainTextEdit>(wizard, "camera_report")->toPlainText().contains("reprojection RMS"));

  // Retake view 2 from the result: back to the views, one fewer; a new view; compute again.
  auto* result_views = Find<QListWidget>(wizard, "result_views");
  result_views->setCurrentRow(1);
  QTest::mouseClick(Find<QPushButton>(wizard, "retake_selected"), Qt::LeftButton);
  ASSERT_TRUE(WaitFor([&] { return wizard->currentId() == CameraCalibrationWizard::kViewsPage; }, 30000));
  ASSERT_TRUE(WaitFor([&] { return views->count() == kViews - 1; }, 5000));
  ASSERT_NO_FATAL_FAILURE(CaptureAndAccept(wizard, kViews));
  ASSERT_TRUE(WaitFor([&] { return NextEnabled(wizard); }, 10000));
  wizard->next();
  ASSERT_TRUE(WaitFor([&] { return NextEnabled(wizard); }, 120000));
  QStringList names;
  for (const ChartBar& bar : chart->bars()) names << bar.name;
  EXPECT_FALSE(names.contains("view 2")) << names.join(", ").toStdString();
  EXPECT_TRUE(names.contains(QString("view %1").arg(kViews + 1))) << names.join(", ").toStdString();
  SaveWindowShot(*wizard, "wizard_camera_result");

  // Save: an existing file is not overwritten unless asked; a new one is written.
  wizard->next();
  SaveCalibrationPage* save = wizard->save_page();
  const QString existing = dir_.filePath("existing.json");
  {
    std::ofstream(Local(existing)) << "mine";
  }
  save->SetPath(existing);
  QTest::mouseClick(Find<QPushButton>(wizard, "calibration_save"), Qt::LeftButton);
  EXPECT_TRUE(save->status_text().contains("exists")) << save->status_text().toStdString();
  EXPECT_FALSE(save->isComplete());
  EXPECT_EQ(ReadText(existing), "mine");
  const QString path = dir_.filePath("camera.json");
  save->SetPath(path);
  QTest::mouseClick(Find<QPushButton>(wizard, "calibration_save"), Qt::LeftButton);
  ASSERT_TRUE(WaitFor([&] { return save->isComplete(); }, 30000)) << save->status_text().toStdString();
  const core::Calibration saved = core::ReadCalibration(Local(path));
  EXPECT_LT(std::abs(saved.camera.fx_px / truth_->camera.fx_px - 1), 0.005);
  EXPECT_LT(std::abs(saved.camera.cx_px - truth_->camera.cx_px), 3.0);
  EXPECT_TRUE(saved.laser.empty());  // the camera wizard writes the camera part only
  EXPECT_TRUE(window_->statusBar()->currentMessage().contains("Camera calibration saved"));
  SaveWindowShot(*wizard, "wizard_camera_saved");
  wizard->accept();
  EXPECT_FALSE(state_.laser_on);
}

TEST_F(CalibrationWizardTest, LaserWizardCancelsWithTheLaserOffThenSweepsFitsAndSaves) {
  LaserCalibrationWizard* wizard = window_->OpenLaserWizard(kLaserStride);
  ASSERT_TRUE(QTest::qWaitForWindowExposed(wizard));
  auto* progress = Find<QProgressBar>(wizard, "laser_progress");
  auto* status = Find<QLabel>(wizard, "laser_status");

  // A sweep cancelled part way: it says so, the laser is off, there is nothing to go on with.
  ASSERT_TRUE(Click(Find<QPushButton>(wizard, "laser_sweep"), 5000));
  ASSERT_TRUE(WaitFor([&] { return progress->value() > 2; }, 120000));
  QTest::mouseClick(Find<QPushButton>(wizard, "laser_cancel"), Qt::LeftButton);
  ASSERT_TRUE(WaitFor([&] { return status->text().contains("cancelled"); }, 60000)) << status->text().toStdString();
  EXPECT_TRUE(WaitFor([this] { return !state_.laser_on; }, 5000));
  EXPECT_FALSE(NextEnabled(wizard));

  // The whole sweep and the fit.
  ASSERT_TRUE(Click(Find<QPushButton>(wizard, "laser_sweep"), 5000));
  ASSERT_TRUE(WaitFor([&] { return NextEnabled(wizard); }, 240000)) << status->text().toStdString();
  EXPECT_TRUE(status->text().contains("Swept and fitted")) << status->text().toStdString();
  SaveWindowShot(*wizard, "wizard_laser_sweep");
  wizard->next();
  auto* chart = Find<ResidualChart>(wizard, "step_residual_chart");
  // One bar per step whose line crossed both planes, as the report lists them (at stride 4,
  // 4 steps of the sweep cross the target).
  const QString report = Find<QPlainTextEdit>(wizard, "laser_report")->toPlainText();
  EXPECT_TRUE(report.contains("laser calibration"));
  EXPECT_GE(chart->bars().size(), 3);
  EXPECT_EQ(chart->bars().size(), report.count(QRegularExpression("\\n    step \\d+:")));
  SaveWindowShot(*wizard, "wizard_laser_result");

  wizard->next();
  const QString path = dir_.filePath("calibration.json");
  wizard->save_page()->SetPath(path);
  QTest::mouseClick(Find<QPushButton>(wizard, "calibration_save"), Qt::LeftButton);
  ASSERT_TRUE(WaitFor([&] { return wizard->save_page()->isComplete(); }, 30000))
      << wizard->save_page()->status_text().toStdString();
  const core::Calibration saved = core::ReadCalibration(Local(path));
  ASSERT_FALSE(saved.laser.empty());
  // The plane of the sweep's middle step, against the simulator's (same world frame: the
  // target's home place).
  const int middle = state_.first_step + state_.step_count / 2;
  const auto plane = saved.laser.PlaneAtStep(middle);
  const auto true_plane = truth_->laser.PlaneAtStep(middle);
  ASSERT_TRUE(plane && true_plane);
  const double cos_angle = std::abs(plane->head<3>().normalized().dot(true_plane->head<3>().normalized()));
  EXPECT_GT(cos_angle, std::cos(0.2 * M_PI / 180));
  wizard->accept();
  EXPECT_FALSE(state_.laser_on);
}

}  // namespace
}  // namespace colorscan::ui
