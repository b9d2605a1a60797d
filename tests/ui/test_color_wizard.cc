// GUI test of the color chart wizard (Calibrate > Color chart) on the simulated rig, walked as
// a service engineer would: a capture with the chart partly out of view is refused (framed in
// red, named) and retaken; the good capture shows every patch found and its error before and
// after; the saved file holds the simulator's matrix and becomes the rig's. Also a photograph
// of the chart loaded from a file, and one without the chart refused naming it. Under Xvfb.

#include <QAction>
#include <QCheckBox>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QStatusBar>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

#include <gtest/gtest.h>

#include "app/calibration/calibration_capture.h"
#include "app/calibration/color_calibration.h"
#include "core/calibration/calibration_file.h"
#include "core/image/bayer.h"
#include "core/image/image_file.h"
#include "hardware/rig.h"
#include "hardware/sim/sim_world.h"
#include "tests/ui/pixel_census.h"
#include "tests/ui/sim_window_fixture.h"
#include "ui/calibration/color_calibration_wizard.h"
#include "ui/calibration/color_chart_view.h"
#include "ui/calibration/save_calibration_page.h"

namespace colorscan::ui {
namespace {

using namespace colorscan::ui::test;

std::string Local(const QString& path) { return QFile::encodeName(path).toStdString(); }

// Pixels of the drawing that are the colour of a measured patch's outline (green) or of the
// refusal's frame (red).
long CountColor(const QImage& image, bool green) {
  long count = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const QRgb p = image.pixel(x, y);
      const bool is = green ? (qGreen(p) > 200 && qRed(p) < 80 && qBlue(p) < 100)
                            : (qRed(p) > 200 && qGreen(p) < 60 && qBlue(p) < 60);
      count += is;
    }
  return count;
}

class ColorWizardTest : public SimWindowTest {
 protected:
  void SetUp() override {
    ASSERT_TRUE(dir_.isValid());
    SimWindowTest::SetUp();
    // As the laser wizard leaves the rig: its geometry measured, no color matrix yet.
    truth_ = hw::OpenRig("sim").simulation->true_calibration();
    core::Calibration camera_and_laser = truth_;
    camera_and_laser.color.ccm.setIdentity();
    RigController* controller = window_->controller();
    QMetaObject::invokeMethod(
        controller, [controller, camera_and_laser] { controller->UseCalibration(camera_and_laser, "laser.json"); },
        Qt::BlockingQueuedConnection);
  }

  ColorCalibrationWizard* Open() {
    auto* action = window_->findChild<QAction*>("calibrate_color_action");
    EXPECT_NE(action, nullptr);
    if (action == nullptr) return nullptr;
    action->trigger();
    action->trigger();  // raises the open one
    EXPECT_EQ(window_->findChildren<ColorCalibrationWizard*>().size(), 1);
    auto* wizard = window_->findChild<ColorCalibrationWizard*>();
    EXPECT_TRUE(QTest::qWaitForWindowExposed(wizard));
    return wizard;
  }

  // Saves at `name` in the test's folder and reads the file back.
  core::Calibration SaveAndRead(ColorCalibrationWizard* wizard, const QString& name) {
    wizard->next();
    EXPECT_EQ(wizard->currentId(), ColorCalibrationWizard::kSavePage);
    const QString path = dir_.filePath(name);
    wizard->save_page()->SetPath(path);
    QTest::mouseClick(Find<QPushButton>(wizard, "calibration_save"), Qt::LeftButton);
    EXPECT_TRUE(WaitFor([&] { return wizard->save_page()->isComplete(); }, 30000))
        << wizard->save_page()->status_text().toStdString();
    return core::ReadCalibration(Local(path));
  }

  QTemporaryDir dir_;
  core::Calibration truth_;
};

TEST_F(ColorWizardTest, ARefusedCaptureIsRetakenAndTheSavedMatrixIsTheSimulators) {
  ColorCalibrationWizard* wizard = Open();
  ASSERT_NE(wizard, nullptr);
  auto* verdict = Find<QLabel>(wizard, "chart_verdict");
  auto* retake = Find<QPushButton>(wizard, "retake_chart");
  auto* view = Find<ColorChartView>(wizard, "chart_view");
  auto* table = Find<QTableWidget>(wizard, "patch_errors");

  // Partly out of view: refused with the reason, framed in red, cannot be accepted.
  Find<QCheckBox>(wizard, "sim_chart_out_of_view")->setChecked(true);
  ASSERT_TRUE(Click(Find<QPushButton>(wizard, "capture_chart"), 30000));
  ASSERT_TRUE(WaitFor([&] { return retake->isEnabled(); }, 60000)) << verdict->text().toStdString();
  EXPECT_TRUE(verdict->text().startsWith("Refused: camera picture 1:")) << verdict->text().toStdString();
  EXPECT_TRUE(verdict->text().contains("not found")) << verdict->text().toStdString();
  EXPECT_FALSE(NextEnabled(wizard));
  EXPECT_FALSE(Find<QPushButton>(wizard, "capture_chart")->isEnabled());  // retake first
  EXPECT_GT(CountColor(view->Render(QSize(320, 256)), false), 2000);       // the red frame
  SaveWindowShot(*wizard, "wizard_color_refused");

  // Retaken in view: every patch outlined in green, each with its error before and after.
  QTest::mouseClick(retake, Qt::LeftButton);
  Find<QCheckBox>(wizard, "sim_chart_out_of_view")->setChecked(false);
  ASSERT_TRUE(Click(Find<QPushButton>(wizard, "capture_chart"), 30000));
  ASSERT_TRUE(WaitFor([&] { return NextEnabled(wizard); }, 60000)) << verdict->text().toStdString();
  EXPECT_TRUE(verdict->text().contains("camera picture 2")) << verdict->text().toStdString();
  ASSERT_EQ(table->rowCount(), 24);
  double before = 0, after = 0;
  for (int row = 0; row < table->rowCount(); ++row) {
    before += table->item(row, 3)->text().toDouble();
    after += table->item(row, 4)->text().toDouble();
    EXPECT_LT(table->item(row, 4)->text().toDouble(), 3.0) << table->item(row, 0)->text().toStdString();
  }
  EXPECT_GT(before, 2 * after);  // the identity matrix the rig had is far off on this camera
  EXPECT_EQ(table->item(0, 0)->text(), "dark skin");
  const QImage drawn = view->Render(QSize(640, 512));
  SaveForInspection(drawn);
  EXPECT_GT(CountColor(drawn, true), 24 * 40);  // 24 outlines of at least ~10 px a side
  EXPECT_LT(CountColor(drawn, false), 200);     // no red: nothing refused or left out
  SaveWindowShot(*wizard, "wizard_color_chart");

  // Accept and save: the simulator's matrix, and the rig uses it from now on.
  const core::Calibration saved = SaveAndRead(wizard, "color.json");
  EXPECT_LT((saved.color.ccm - truth_.color.ccm).cwiseAbs().maxCoeff(), 0.02) << saved.color.ccm;
  EXPECT_FALSE(saved.color.ccm.isIdentity(0.02));
  EXPECT_DOUBLE_EQ(saved.camera.fx_px, truth_.camera.fx_px);  // the geometry kept
  EXPECT_TRUE(window_->statusBar()->currentMessage().contains("Color calibration saved"));
  Eigen::Matrix3d rig_ccm;
  RigController* controller = window_->controller();
  QMetaObject::invokeMethod(controller, [&] { rig_ccm = controller->calibration().color.ccm; },
                            Qt::BlockingQueuedConnection);
  EXPECT_LT((rig_ccm - saved.color.ccm).cwiseAbs().maxCoeff(), 1e-9);
  wizard->accept();
  EXPECT_FALSE(state_.laser_on);
}

TEST_F(ColorWizardTest, APhotographIsLoadedAndOneWithoutTheChartIsRefusedNamingIt) {
  // Two photographs taken on a simulated rig of their own: the object alone, and the chart.
  hw::Rig rig = hw::OpenRig("sim");
  const QString object_png = dir_.filePath("object.png"), chart_png = dir_.filePath("chart.png");
  const hw::Picture object = app::CaptureTargetPicture(rig, std::chrono::milliseconds(2000));
  core::WritePng(Local(object_png), core::ToRgb(object.image, object.format));
  {
    const app::SimChartInView held(rig, core::ColorChartByName("colorchecker24"));
    const hw::Picture chart = app::CaptureTargetPicture(rig, std::chrono::milliseconds(2000));
    core::WritePng(Local(chart_png), core::ToRgb(chart.image, chart.format));
  }
  ColorCalibrationWizard* wizard = Open();
  ASSERT_NE(wizard, nullptr);
  auto* verdict = Find<QLabel>(wizard, "chart_verdict");
  auto* path = Find<QLineEdit>(wizard, "chart_photo_path");
  auto* retake = Find<QPushButton>(wizard, "retake_chart");

  path->setText(object_png);
  ASSERT_TRUE(Click(Find<QPushButton>(wizard, "load_chart"), 30000));
  ASSERT_TRUE(WaitFor([&] { return retake->isEnabled(); }, 60000)) << verdict->text().toStdString();
  EXPECT_TRUE(verdict->text().startsWith("Refused: " + object_png)) << verdict->text().toStdString();
  EXPECT_FALSE(NextEnabled(wizard));

  QTest::mouseClick(retake, Qt::LeftButton);
  path->setText(chart_png);
  ASSERT_TRUE(Click(Find<QPushButton>(wizard, "load_chart"), 30000));
  ASSERT_TRUE(WaitFor([&] { return NextEnabled(wizard); }, 60000)) << verdict->text().toStdString();
  EXPECT_EQ(Find<QTableWidget>(wizard, "patch_errors")->rowCount(), 24);
  const core::Calibration saved = SaveAndRead(wizard, "from_photo.json");
  EXPECT_LT((saved.color.ccm - truth_.color.ccm).cwiseAbs().maxCoeff(), 0.02) << saved.color.ccm;
  wizard->accept();
}

}  // namespace
}  // namespace colorscan::ui
