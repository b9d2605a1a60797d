#pragma once
// The fixture the wizard tests share: the main window on the simulated rig, shown and with the
// rig open, the rig's last state kept, and the helpers that find a wizard's widgets and press
// its buttons once they are enabled. Run under Xvfb.

#include <memory>

#include <QAbstractButton>
#include <QPushButton>
#include <QTest>
#include <QWizard>

#include <gtest/gtest.h>

#include "tests/ui/wait_for.h"
#include "ui/main_window.h"
#include "ui/rig/rig_controller.h"

namespace colorscan::ui::test {

class SimWindowTest : public ::testing::Test {
 protected:
  void SetUp() override {
    window_ = std::make_unique<MainWindow>(MainWindowOptions{.rig_spec = "sim"});
    QObject::connect(window_->controller(), &RigController::stateChanged, window_.get(),
                     [this](const RigState& state) { state_ = state; });
    window_->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
    ASSERT_TRUE(WaitFor([this] { return state_.open; }, 60000)) << "the simulated rig did not open";
  }

  template <typename T>
  T* Find(QWidget* parent, const char* name) {
    T* found = parent->findChild<T*>(QString::fromLatin1(name));
    EXPECT_NE(found, nullptr) << name;
    return found;
  }

  // Clicks `button` once it is enabled.
  bool Click(QPushButton* button, int timeout_ms) {
    if (!WaitFor([button] { return button->isEnabled(); }, timeout_ms)) return false;
    QTest::mouseClick(button, Qt::LeftButton);
    return true;
  }

  // Whether the wizard's way on (Next, or Commit on a commit page) can be pressed.
  static bool NextEnabled(QWizard* wizard) {
    QAbstractButton* next =
        wizard->button(wizard->currentPage()->isCommitPage() ? QWizard::CommitButton : QWizard::NextButton);
    return next->isEnabled() && next->isVisible();
  }

  std::unique_ptr<MainWindow> window_;
  RigState state_;
};

}  // namespace colorscan::ui::test
