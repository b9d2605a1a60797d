// GUI tests of the main window and its VTK viewport. They need a real X server with OpenGL
// (ctest runs them under xvfb-run; QT_QPA_PLATFORM=offscreen cannot host a QOpenGLWidget).
//
// The scene: a dense square of pure red points left of the origin and one of pure green
// points right of it, in the plane z = 0, seen along -z by VTK's default camera. The tests
// read back the viewport's pixels and check where red, green and the background are, so
// they fail when nothing (or something wrong) is drawn.

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QFile>
#include <QLocale>
#include <QMessageBox>
#include <QMouseEvent>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QWheelEvent>

#include <gtest/gtest.h>

#include <QSignalSpy>

#include "core/io/ply.h"
#include "tests/ui/pixel_census.h"
#include "ui/panels/view_panel.h"
#include "ui/main_window.h"
#include "ui/viewport/cloud_view.h"
#include "ui/viewport/vtk_viewport.h"

namespace colorscan::ui {
namespace {

using namespace colorscan::ui::test;

class MainWindowTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(dir_.isValid());
    window_.viewport()->SetBackgroundColor(kBackground);
    window_.resize(800, 600);
    window_.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window_));
  }

  QString WriteCloud(const QString& name, const core::PointCloud& cloud) {
    const QString path = dir_.filePath(name);
    core::WritePly(path.toStdString(), cloud);
    return path;
  }

  QString WriteText(const QString& name, const QByteArray& text) {
    const QString path = dir_.filePath(name);
    QFile file(path);
    EXPECT_TRUE(file.open(QIODevice::WriteOnly));
    file.write(text);
    return path;
  }

  // Lets Qt handle pending events (posted updates), then renders and reads the viewport back
  // in device pixels.
  QImage Grab() {
    QApplication::processEvents();
    const QImage image = window_.viewport()->grabFramebuffer();
    SaveForInspection(image);
    return image;
  }

  // Sends a Qt event to the viewport as if the user had made it.
  void Send(QEvent&& event) { QApplication::sendEvent(window_.viewport(), &event); }

  void Drag(QPointF from, QPointF to, int moves) {
    Send(QMouseEvent(QEvent::MouseButtonPress, from, window_.viewport()->mapToGlobal(from),
                     Qt::LeftButton, Qt::LeftButton, Qt::NoModifier));
    for (int i = 1; i <= moves; ++i) {
      const QPointF at = from + (to - from) * (static_cast<double>(i) / moves);
      Send(QMouseEvent(QEvent::MouseMove, at, window_.viewport()->mapToGlobal(at),
                       Qt::NoButton, Qt::LeftButton, Qt::NoModifier));
    }
    Send(QMouseEvent(QEvent::MouseButtonRelease, to, window_.viewport()->mapToGlobal(to),
                     Qt::LeftButton, Qt::NoButton, Qt::NoModifier));
  }

  QTemporaryDir dir_;
  MainWindow window_;
};

// Asserts red fills part of the left half, green part of the right half, symmetrically about
// the centre, with the background between the squares, above and below them.
void ExpectTwoSquares(const QImage& image, Pixel left, Pixel right) {
  ASSERT_FALSE(image.isNull());
  const int w = image.width(), h = image.height();
  const QRect left_half(0, 0, w / 2, h), right_half(w / 2, 0, w - w / 2, h);
  const Census left_in_left = Count(image, left, left_half);
  const Census right_in_right = Count(image, right, right_half);
  const double half_area = 0.5 * w * h;

  // Each square covers about 15 % of its half of the view.
  EXPECT_GT(left_in_left.count, 0.08 * half_area);
  EXPECT_GT(right_in_right.count, 0.08 * half_area);
  EXPECT_EQ(Count(image, left, right_half).count, 0);
  EXPECT_EQ(Count(image, right, left_half).count, 0);

  // The camera fits the scene: the squares sit symmetrically about the centre of the view
  // (a render window of the wrong size, e.g. not times the device pixel ratio, breaks this).
  EXPECT_NEAR(left_in_left.mean_x + right_in_right.mean_x, w, 0.02 * w);
  EXPECT_NEAR(left_in_left.mean_y, 0.5 * h, 0.02 * h);
  EXPECT_NEAR(right_in_right.mean_y, 0.5 * h, 0.02 * h);
  EXPECT_LT(left_in_left.mean_x, 0.4 * w);
  EXPECT_GT(right_in_right.mean_x, 0.6 * w);
  // The squares are solid: their centres are their color.
  EXPECT_EQ(Classify(image.pixel(qRound(left_in_left.mean_x), qRound(left_in_left.mean_y))),
            left);
  EXPECT_EQ(Classify(image.pixel(qRound(right_in_right.mean_x), qRound(right_in_right.mean_y))),
            right);

  // Background in the gap between the squares and in bands above and below them.
  const QRect gap(qRound(0.48 * w), 0, qRound(0.04 * w), h);
  const QRect top(0, 0, w, qRound(0.1 * h)), bottom(0, h - qRound(0.1 * h), w, qRound(0.1 * h));
  for (const QRect& area : {gap, top, bottom}) {
    EXPECT_EQ(Count(image, Pixel::kBackground, area).count,
              static_cast<long>(area.width()) * area.height());
  }
  // Nothing else is in the picture (no stray colors, no unblended alpha).
  EXPECT_LT(Count(image, Pixel::kOther, image.rect()).count, 0.01 * w * h);
}

TEST_F(MainWindowTest, ShowsRedAndGreenPointsWhereTheyAre) {
  ASSERT_TRUE(window_.OpenFile(WriteCloud("squares.ply", TwoSquares(kRed, kGreen))));
  EXPECT_EQ(window_.cloud_view().point_count(), 2u * kPointsPerSide * kPointsPerSide);
  EXPECT_TRUE(window_.cloud_status_text().contains("squares.ply"));
  EXPECT_TRUE(window_.cloud_status_text().contains(
      QLocale().toString(2 * kPointsPerSide * kPointsPerSide)));

  const QImage image = Grab();
  ExpectTwoSquares(image, Pixel::kRed, Pixel::kGreen);
}

TEST_F(MainWindowTest, FramebufferCoversTheWidgetInDevicePixels) {
  ASSERT_TRUE(window_.OpenFile(WriteCloud("squares.ply", TwoSquares(kRed, kGreen))));
  const QImage image = Grab();
  const qreal ratio = window_.viewport()->devicePixelRatioF();
  EXPECT_EQ(image.width(), qRound(window_.viewport()->width() * ratio));
  EXPECT_EQ(image.height(), qRound(window_.viewport()->height() * ratio));
  // The picture is opaque everywhere (paintGL forces alpha to 1).
  EXPECT_EQ(qAlpha(image.pixel(0, 0)), 255);
  EXPECT_EQ(qAlpha(image.pixel(image.width() / 2, image.height() / 2)), 255);
}

TEST_F(MainWindowTest, BadFileShowsAnErrorAndKeepsTheWindowUsable) {
  ASSERT_TRUE(window_.OpenFile(WriteCloud("squares.ply", TwoSquares(kRed, kGreen))));

  const QString bad = WriteText("broken.ply", "this is not a PLY file\n");
  EXPECT_FALSE(window_.OpenFile(bad));
  auto* box = window_.findChild<QMessageBox*>("open_error_box");
  ASSERT_NE(box, nullptr);
  EXPECT_TRUE(box->isVisible());
  EXPECT_TRUE(box->text().contains("broken.ply"));
  EXPECT_FALSE(box->informativeText().isEmpty());  // core's message says what is wrong
  EXPECT_TRUE(window_.statusBar()->currentMessage().contains("broken.ply"));
  box->close();
  QApplication::processEvents();

  // The cloud shown before is still there, unchanged.
  EXPECT_TRUE(window_.cloud_status_text().contains("squares.ply"));
  ExpectTwoSquares(Grab(), Pixel::kRed, Pixel::kGreen);

  EXPECT_FALSE(window_.OpenFile(dir_.filePath("missing.ply")));
  EXPECT_TRUE(window_.statusBar()->currentMessage().contains("missing.ply"));

  // And the window still opens and draws a good file (colors swapped this time).
  ASSERT_TRUE(window_.OpenFile(WriteCloud("swapped.ply", TwoSquares(kGreen, kRed))));
  EXPECT_TRUE(window_.cloud_status_text().contains("swapped.ply"));
  EXPECT_TRUE(window_.statusBar()->currentMessage().isEmpty());
  ExpectTwoSquares(Grab(), Pixel::kGreen, Pixel::kRed);
}

TEST_F(MainWindowTest, DragRotatesTheCameraWithOneRenderPerPaint) {
  ASSERT_TRUE(window_.OpenFile(WriteCloud("squares.ply", TwoSquares(kRed, kGreen))));
  const QImage before = Grab();
  const int renders_before = window_.viewport()->render_count();

  const QPointF centre(window_.viewport()->width() / 2.0, window_.viewport()->height() / 2.0);
  Drag(centre, centre + QPointF(150, 40), 14);
  QApplication::processEvents();  // the one batched paint
  const int renders_for_drag = window_.viewport()->render_count() - renders_before;
  EXPECT_GE(renders_for_drag, 1);
  EXPECT_LE(renders_for_drag, 2);  // not one per mouse move

  const QImage after = Grab();
  EXPECT_GT(CountDifferentPixels(before, after), 0.02 * before.width() * before.height());
}

TEST_F(MainWindowTest, WheelZoomsIn) {
  // One square at the centre of the view: zooming toward the focal point keeps it in view
  // however narrow the panels leave the viewport (two squares off-centre could leave it).
  core::PointCloud square;
  AddSquare(0.0f, kRed, square);
  ASSERT_TRUE(window_.OpenFile(WriteCloud("square.ply", square)));
  const QImage before = Grab();
  const QPointF centre(window_.viewport()->width() / 2.0, window_.viewport()->height() / 2.0);
  Send(QWheelEvent(centre, window_.viewport()->mapToGlobal(centre), QPoint(), QPoint(0, 3 * 120),
                   Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false));
  const QImage after = Grab();
  // Zooming spreads the points apart (their size stays in pixels), so the red square's
  // extent is what grows, not its pixel count.
  const QRect red_before = Count(before, Pixel::kRed, before.rect()).bounds;
  const QRect red_after = Count(after, Pixel::kRed, after.rect()).bounds;
  ASSERT_GT(red_before.height(), 0);
  EXPECT_GT(red_after.height(), 1.2 * red_before.height());
}

TEST_F(MainWindowTest, OpensObjAndStlMeshes) {
  // One unit square of two triangles, red vertices in the OBJ; the STL has no colors.
  const QString obj = WriteText("square.obj",
                                "v 0 0 0 1 0 0\nv 1 0 0 1 0 0\nv 1 1 0 1 0 0\nv 0 1 0 1 0 0\n"
                                "f 1 2 3\nf 1 3 4\n");
  ASSERT_TRUE(window_.OpenFile(obj));
  EXPECT_EQ(window_.cloud_view().point_count(), 4u);
  EXPECT_EQ(window_.cloud_view().face_count(), 2u);
  const QImage image = Grab();
  // Fitted, the square fills about half of the view's shorter side squared.
  const double side = std::min(image.width(), image.height());
  EXPECT_GT(Count(image, Pixel::kRed, image.rect()).count, 0.3 * side * side);

  const QString stl = WriteText("square.stl",
                                "solid square\n"
                                "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 1 0\nendloop\nendfacet\n"
                                "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 1 0\nvertex 0 1 0\nendloop\nendfacet\n"
                                "endsolid square\n");
  ASSERT_TRUE(window_.OpenFile(stl));
  EXPECT_EQ(window_.cloud_view().point_count(), 4u);  // the shared corners merged
  EXPECT_EQ(window_.cloud_view().face_count(), 2u);
  EXPECT_TRUE(window_.cloud_status_text().contains("square.stl"));
}

TEST_F(MainWindowTest, CorruptStlAndProjectAreNamedInTheErrorMessage) {
  ASSERT_TRUE(window_.OpenFile(WriteCloud("squares.ply", TwoSquares(kRed, kGreen))));
  EXPECT_FALSE(window_.OpenFile(WriteText("broken.stl", "solid nothing here\n")));
  auto* box = window_.findChild<QMessageBox*>("open_error_box");
  ASSERT_NE(box, nullptr);
  EXPECT_TRUE(box->informativeText().contains("broken.stl"));
  box->close();
  QApplication::processEvents();
  QDir(dir_.path()).mkdir("project");
  WriteText("project/project.json", "{ \"format\": 12 ");
  EXPECT_FALSE(window_.OpenFile(dir_.filePath("project")));
  EXPECT_TRUE(window_.statusBar()->currentMessage().contains("project"));
  EXPECT_FALSE(window_.OpenFile(WriteText("notes.txt", "hello")));
  EXPECT_TRUE(window_.statusBar()->currentMessage().contains("unknown kind of file"));
  // The cloud shown before is still there.
  EXPECT_EQ(window_.cloud_view().point_count(), 2u * kPointsPerSide * kPointsPerSide);
}

TEST_F(MainWindowTest, ResizingKeepsTheSceneFittedAndFilled) {
  ASSERT_TRUE(window_.OpenFile(WriteCloud("squares.ply", TwoSquares(kRed, kGreen))));
  window_.resize(1000, 700);
  QApplication::processEvents();
  const QImage image = Grab();
  const qreal ratio = window_.viewport()->devicePixelRatioF();
  EXPECT_EQ(image.width(), qRound(window_.viewport()->width() * ratio));
  EXPECT_EQ(image.height(), qRound(window_.viewport()->height() * ratio));
  const Census red = Count(image, Pixel::kRed, image.rect());
  const Census green = Count(image, Pixel::kGreen, image.rect());
  ASSERT_GT(red.count, 0);
  ASSERT_GT(green.count, 0);
  // Still symmetric about the centre of the (new) view.
  EXPECT_NEAR(red.mean_x + green.mean_x, image.width(), 0.02 * image.width());
  EXPECT_NEAR(red.mean_y, 0.5 * image.height(), 0.02 * image.height());
}

TEST_F(MainWindowTest, CropAndExportWriteOnlyWhatIsInsideTheBox) {
  ASSERT_TRUE(window_.OpenFile(WriteCloud("squares.ply", TwoSquares(kRed, kGreen))));
  window_.view_panel()->SetClipRange(0, -5, 0);  // x from -5 to 0: the red square only
  window_.view_panel()->SetClipRange(1, -5, 5);
  window_.view_panel()->SetClipRange(2, -1, 1);
  window_.view_panel()->SetClipEnabled(true);
  window_.CropToClipBox();
  EXPECT_EQ(window_.cloud_view().point_count(), std::size_t(kPointsPerSide * kPointsPerSide));
  QSignalSpy exported(&window_, &MainWindow::exportFinished);
  const QString out = dir_.filePath("cropped.ply");
  window_.ExportInBackground(out);
  ASSERT_TRUE(exported.wait(30000));
  EXPECT_TRUE(exported.front().at(0).toBool());
  const core::PointCloud back = core::ReadPly(out.toStdString());
  ASSERT_EQ(back.size(), std::size_t(kPointsPerSide * kPointsPerSide));
  for (const core::Rgb8& color : back.colors) ASSERT_EQ(color, kRed);
}

TEST_F(MainWindowTest, LassoDeletesThePointsItEnclosesAndLeavesTheCamera) {
  ASSERT_TRUE(window_.OpenFile(WriteCloud("squares.ply", TwoSquares(kRed, kGreen))));
  const QImage before = Grab();
  const qreal ratio = window_.viewport()->devicePixelRatioF();
  const QRect green = Count(before, Pixel::kGreen, before.rect()).bounds;
  const QPointF tl(green.left() / ratio - 5, green.top() / ratio - 5);
  const QPointF br((green.right() + 1) / ratio + 5, (green.bottom() + 1) / ratio + 5);
  window_.findChild<QAction*>("lasso_action")->setChecked(true);
  // Around the green square: press, four corners, release.
  const QPointF corners[] = {tl, QPointF(br.x(), tl.y()), br, QPointF(tl.x(), br.y())};
  Send(QMouseEvent(QEvent::MouseButtonPress, tl, window_.viewport()->mapToGlobal(tl), Qt::LeftButton,
                   Qt::LeftButton, Qt::NoModifier));
  for (const QPointF& at : corners) {
    Send(QMouseEvent(QEvent::MouseMove, at, window_.viewport()->mapToGlobal(at), Qt::NoButton,
                     Qt::LeftButton, Qt::NoModifier));
  }
  Send(QMouseEvent(QEvent::MouseButtonRelease, tl, window_.viewport()->mapToGlobal(tl), Qt::LeftButton,
                   Qt::NoButton, Qt::NoModifier));
  EXPECT_EQ(window_.cloud_view().point_count(), std::size_t(kPointsPerSide * kPointsPerSide));
  const QImage after = Grab();
  EXPECT_EQ(Count(after, Pixel::kGreen, after.rect()).count, 0);
  // The drag drew the outline instead of turning the camera: the red square has not moved.
  EXPECT_EQ(Count(after, Pixel::kRed, after.rect()).bounds, Count(before, Pixel::kRed, before.rect()).bounds);
}

TEST_F(MainWindowTest, OpeningInTheBackgroundLeavesTheWindowResponsive) {
  QSignalSpy loaded(&window_, &MainWindow::loadFinished);
  window_.OpenFileInBackground(WriteCloud("squares.ply", TwoSquares(kRed, kGreen)));
  EXPECT_TRUE(window_.busy());
  ASSERT_TRUE(loaded.wait(30000));
  EXPECT_TRUE(loaded.front().at(0).toBool());
  EXPECT_FALSE(window_.busy());
  EXPECT_EQ(window_.cloud_view().point_count(), 2u * kPointsPerSide * kPointsPerSide);
  EXPECT_TRUE(window_.recent_files().front().endsWith("squares.ply"));
}

}  // namespace
}  // namespace colorscan::ui
