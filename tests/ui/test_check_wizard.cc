// GUI test of the calibration check wizard (Calibrate > Check calibration) on the simulated
// rig, walked as a service engineer would: a check cancelled midway (nothing to go on with),
// then a check of the sphere bar whose figures appear with their limits and verdicts. Under Xvfb.

#include <cmath>

#include <QAction>
#include <QComboBox>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QTest>

#include <gtest/gtest.h>

#include "tests/ui/pixel_census.h"
#include "tests/ui/sim_window_fixture.h"
#include "tests/ui/wait_for.h"
#include "ui/calibration/check_calibration_wizard.h"
#include "ui/main_window.h"
#include "ui/rig/rig_controller.h"

namespace colorscan::ui {
namespace {

using namespace colorscan::ui::test;

class CheckWizardTest : public SimWindowTest {};

TEST_F(CheckWizardTest, TheCheckPageScansTheSphereBarAndShowsTheFigures) {
  auto* action = window_->findChild<QAction*>("calibrate_check_action");
  ASSERT_NE(action, nullptr);
  action->trigger();
  action->trigger();  // raises the open one
  ASSERT_EQ(window_->findChildren<CheckCalibrationWizard*>().size(), 1);
  auto* wizard = window_->findChild<CheckCalibrationWizard*>();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(wizard));
  auto* run = Find<QPushButton>(wizard, "check_run");
  auto* cancel = Find<QPushButton>(wizard, "check_cancel");
  auto* status = Find<QLabel>(wizard, "check_status");
  EXPECT_FALSE(NextEnabled(wizard));

  // Cancelled during the sweep: said so, and there is nothing to go on with.
  Find<QSpinBox>(wizard, "check_positions")->setValue(1);
  QTest::mouseClick(run, Qt::LeftButton);
  ASSERT_TRUE(WaitFor([&] { return status->text().contains(QLatin1String("laser sweep")); }, 60000))
      << status->text().toStdString();
  QTest::mouseClick(cancel, Qt::LeftButton);
  ASSERT_TRUE(WaitFor([&] { return status->text().contains(QLatin1String("cancelled")); }, 60000))
      << status->text().toStdString();
  EXPECT_FALSE(NextEnabled(wizard));
  EXPECT_TRUE(run->isEnabled());

  // The check itself: one position, every fourth laser step (quick, still thousands of points).
  Find<QSpinBox>(wizard, "check_stride")->setValue(4);
  EXPECT_EQ(Find<QComboBox>(wizard, "check_artifact")->currentData().toString(), QStringLiteral("sphere-bar"));
  QTest::mouseClick(run, Qt::LeftButton);
  ASSERT_TRUE(WaitFor([&] { return NextEnabled(wizard); }, 180000)) << status->text().toStdString();
  EXPECT_TRUE(status->text().contains(QLatin1String("Measured in 1 position(s)"))) << status->text().toStdString();
  wizard->next();
  auto* table = Find<QTableWidget>(wizard, "check_figures");
  ASSERT_EQ(table->rowCount(), 3);
  const QStringList symbols = {QStringLiteral("PF"), QStringLiteral("PS"), QStringLiteral("SD")};
  bool all_pass = true;
  for (int row = 0; row < 3; ++row) {
    EXPECT_TRUE(table->item(row, 0)->text().startsWith(symbols[row])) << table->item(row, 0)->text().toStdString();
    // Each verdict follows from its value and limit ("0.0123 mm", "0.100 mm").
    const double value_mm = table->item(row, 1)->text().split(QLatin1Char(' ')).first().toDouble();
    const double limit_mm = table->item(row, 2)->text().split(QLatin1Char(' ')).first().toDouble();
    const bool pass = std::abs(value_mm) <= limit_mm;
    EXPECT_EQ(table->item(row, 3)->text(), pass ? QStringLiteral("pass") : QStringLiteral("FAIL"));
    all_pass = all_pass && pass;
  }
  // The limits are the rig file's check_limits (resources/rigs/sim-default.json), and say so.
  const double rig_limits_mm[] = {0.60, 0.05, 0.10};
  for (int row = 0; row < 3; ++row) {
    const QString limit = table->item(row, 2)->text();
    EXPECT_NEAR(limit.split(QLatin1Char(' ')).first().toDouble(), rig_limits_mm[row], 1e-9) << limit.toStdString();
    EXPECT_TRUE(limit.contains(QLatin1String("(rig "))) << limit.toStdString();
  }
  // The spacing error on the simulated rig's calibration (the true one): well inside its 0.1 mm limit.
  const double sd_mm = table->item(2, 1)->text().split(QLatin1Char(' ')).first().toDouble();
  EXPECT_LT(std::abs(sd_mm), 0.05);
  EXPECT_EQ(table->item(2, 3)->text(), QStringLiteral("pass"));
  EXPECT_TRUE(Find<QLabel>(wizard, "check_verdict")->text().startsWith(all_pass ? QLatin1String("Check passed")
                                                                                 : QLatin1String("Check FAILED")));
  EXPECT_TRUE(Find<QPlainTextEdit>(wizard, "check_report")->toPlainText().contains(QLatin1String("sphere 2")));
  SaveWindowShot(*wizard, QStringLiteral("wizard_check_result"));
  wizard->reject();
  EXPECT_TRUE(WaitFor([this] { return window_->findChildren<QWizard*>().isEmpty(); }, 5000));
}

}  // namespace
}  // namespace colorscan::ui
