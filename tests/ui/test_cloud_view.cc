// GUI tests of CloudView in a bare VtkViewport (no main window): point size, triangles,
// refusal of bad input, and surviving a new GL context. Run under Xvfb, like test_viewport.

#include <QApplication>
#include <QTest>
#include <QWidget>

#include <gtest/gtest.h>

#include "core/common/errors.h"
#include "tests/ui/pixel_census.h"
#include "ui/viewport/cloud_view.h"
#include "ui/viewport/vtk_viewport.h"

namespace colorscan::ui {
namespace {

using namespace colorscan::ui::test;

class CloudViewTest : public ::testing::Test {
 protected:
  void SetUp() override {
    viewport_.SetBackgroundColor(kBackground);
    viewport_.resize(400, 300);
    viewport_.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&viewport_));
  }

  long RedPixels() {
    QApplication::processEvents();
    const QImage image = viewport_.grabFramebuffer();
    SaveForInspection(image);
    return Count(image, Pixel::kRed, image.rect()).count;
  }

  VtkViewport viewport_;
  CloudView cloud_view_{&viewport_};
};

TEST_F(CloudViewTest, PointSizeIsAStyleSetting) {
  // A sparse row of points, so that the points' size decides how much of the view is red.
  core::PointCloud sparse;
  for (int i = 0; i < 10; ++i) {
    sparse.positions_mm.emplace_back(static_cast<float>(i), 0.0f, 0.0f);
    sparse.colors.push_back(kRed);
  }
  cloud_view_.Show(sparse);
  cloud_view_.SetStyle(CloudStyle{.point_size_px = 2.0f});
  const long small_count = RedPixels();
  cloud_view_.SetStyle(CloudStyle{.point_size_px = 8.0f});
  const long large_count = RedPixels();
  EXPECT_GT(small_count, 0);
  EXPECT_GT(large_count, 8 * small_count);  // 16 times the area of each point
}

TEST_F(CloudViewTest, RefusesABadStyleAndABadCloud) {
  EXPECT_THROW(cloud_view_.SetStyle(CloudStyle{.point_size_px = 0.0f}), core::InputError);
  core::PointCloud bad_face;
  bad_face.positions_mm = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  bad_face.faces = {{0, 1, 3}};
  EXPECT_THROW(cloud_view_.Show(bad_face), core::InputError);
  core::PointCloud too_few_colors;
  too_few_colors.positions_mm = {{0, 0, 0}, {1, 0, 0}};
  too_few_colors.colors = {kRed};
  EXPECT_THROW(cloud_view_.Show(too_few_colors), core::InputError);
  EXPECT_EQ(cloud_view_.point_count(), 0u);  // nothing was changed
}

TEST_F(CloudViewTest, DrawsTrianglesOfAMesh) {
  // Two red triangles making a square, points hidden: red must fill the square's inside.
  core::PointCloud mesh;
  mesh.positions_mm = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  mesh.colors.assign(4, kRed);
  mesh.faces = {{0, 1, 2}, {0, 2, 3}};
  cloud_view_.Show(mesh);
  cloud_view_.SetStyle(CloudStyle{.show_points = false});
  EXPECT_EQ(cloud_view_.face_count(), 2u);
  // Seen face-on and fitted, the square covers a good part of the view (about 40 %).
  EXPECT_GT(RedPixels(), 0.2 * 400 * 300 * viewport_.devicePixelRatioF() *
                             viewport_.devicePixelRatioF());
}

TEST_F(CloudViewTest, KeepsDrawingAfterReparenting) {
  // Moving a QOpenGLWidget to another window makes Qt destroy its GL context and call
  // initializeGL again: VTK must release its GL objects with the old context and rebuild
  // them in the new one.
  core::PointCloud square;
  AddSquare(0.0f, kRed, square);
  cloud_view_.Show(square);
  ASSERT_GT(RedPixels(), 0);

  QWidget other_window;
  other_window.resize(500, 400);
  viewport_.setParent(&other_window);
  viewport_.setGeometry(0, 0, 400, 300);
  other_window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&other_window));
  EXPECT_GT(RedPixels(), 0.05 * 400 * 300);

  viewport_.setParent(nullptr);  // back out, before other_window deletes it
}

}  // namespace
}  // namespace colorscan::ui
