// main() of test_ui: the GUI tests need the VTK surface format and a QApplication before
// the first widget exists.

#include <QApplication>

#include <gtest/gtest.h>

#include "ui/viewport/vtk_viewport.h"

int main(int argc, char** argv) {
  colorscan::ui::VtkViewport::SetDefaultSurfaceFormat();  // before QApplication
  ::testing::InitGoogleTest(&argc, argv);
  QApplication app(argc, argv);
  return RUN_ALL_TESTS();
}
