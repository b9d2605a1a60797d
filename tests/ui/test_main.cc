// main() of test_ui: the GUI tests need the VTK surface format and a QApplication before
// the first widget exists.

#include <QApplication>
#include <QSettings>
#include <QStandardPaths>

#include <gtest/gtest.h>

#include "ui/viewport/vtk_viewport.h"

int main(int argc, char** argv) {
  colorscan::ui::VtkViewport::SetDefaultSurfaceFormat();  // before QApplication
  ::testing::InitGoogleTest(&argc, argv);
  // Settings (recent files, window layout) go to a test location, not the user's.
  QStandardPaths::setTestModeEnabled(true);
  QApplication::setOrganizationName(QStringLiteral("colorscan-tests"));
  QApplication::setApplicationName(QStringLiteral("test_ui"));
  QApplication app(argc, argv);
  QSettings().clear();  // each run starts from no recent files and the default layout
  return RUN_ALL_TESTS();
}
