// GUI tests of the viewport's tools on the two-squares scene (pixel_census.h): progressive
// drawing (the level of detail), picking and measuring, the clipping box, shading per frame,
// standard views and screenshots. Run under Xvfb.

#include <algorithm>

#include <QApplication>
#include <QElapsedTimer>
#include <QImage>
#include <QTemporaryDir>
#include <QTest>

#include <gtest/gtest.h>

#include "core/common/errors.h"
#include "tests/ui/pixel_census.h"
#include "ui/viewport/cloud_view.h"
#include "ui/viewport/measure_tool.h"
#include "ui/viewport/scene_overlay.h"
#include "ui/viewport/shading.h"
#include "ui/viewport/vtk_viewport.h"

namespace colorscan::ui {
namespace {

using namespace colorscan::ui::test;

constexpr int kWidth = 400, kHeight = 300;

class ViewportToolsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    viewport_.SetBackgroundColor(kBackground);
    viewport_.resize(kWidth, kHeight);
    viewport_.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&viewport_));
  }

  // Lets the refinement run until every pass is drawn (at most 10 s), then reads back.
  QImage GrabComplete() {
    QElapsedTimer timer;
    timer.start();
    QApplication::processEvents();
    while (!viewport_.progressive_complete() && timer.elapsed() < 10000) {
      QApplication::processEvents(QEventLoop::AllEvents, 50);
    }
    EXPECT_TRUE(viewport_.progressive_complete());
    return Grab();
  }

  QImage Grab() {
    const QImage image = viewport_.grabFramebuffer();
    SaveForInspection(image);
    return image;
  }

  // Where a world point lands in the widget (device-independent pixels), found by picking
  // being exact: the centre of a square is at the centre of its red (or green) pixels.
  QPointF CentreOf(Pixel which) {
    const QImage image = GrabComplete();
    const Census census = Count(image, which, image.rect());
    const double ratio = viewport_.devicePixelRatioF();
    return QPointF(census.mean_x / ratio, census.mean_y / ratio);
  }

  VtkViewport viewport_;
  CloudView cloud_view_{&viewport_, CloudViewOptions{.points_per_pass = 1000}};
};

TEST_F(ViewportToolsTest, ProgressiveDrawingStartsWithAShareAndEndsWithTheWholeCloud) {
  // 20 000 points in passes of 1 000: the first paint draws one twentieth of them, spread
  // over both squares; the refinement then adds the rest without being asked.
  cloud_view_.Show(TwoSquares(kRed, kGreen));
  ASSERT_EQ(cloud_view_.PassCount(), 20);
  cloud_view_.SetStyle(CloudStyle{.point_size_px = 1.0f});
  viewport_.repaint();  // exactly one paint: pass 0
  const QImage first = Grab();
  ASSERT_FALSE(viewport_.progressive_complete());
  const long red_first = Count(first, Pixel::kRed, first.rect()).count;
  const long green_first = Count(first, Pixel::kGreen, first.rect()).count;
  EXPECT_GT(red_first, 0);  // the level of detail shows the whole shape: both squares
  EXPECT_GT(green_first, 0);

  const QImage complete = GrabComplete();
  const long red_complete = Count(complete, Pixel::kRed, complete.rect()).count;
  EXPECT_GT(red_complete, 4 * red_first);

  // The same cloud drawn in one pass gives the same picture.
  VtkViewport reference;
  reference.SetBackgroundColor(kBackground);
  reference.resize(kWidth, kHeight);
  reference.show();  // first: the point size in device pixels needs the shown window's ratio
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&reference));
  CloudView reference_view(&reference, CloudViewOptions{.points_per_pass = 100000});
  reference_view.Show(TwoSquares(kRed, kGreen));
  reference_view.SetStyle(CloudStyle{.point_size_px = 1.0f});
  QApplication::processEvents();
  const QImage whole = reference.grabFramebuffer();
  SaveForInspection(whole);
  ASSERT_EQ(whole.size(), complete.size());
  EXPECT_LT(CountDifferentPixels(whole, complete), 0.002 * whole.width() * whole.height());
}

TEST_F(ViewportToolsTest, ACameraChangeStartsThePictureOver) {
  cloud_view_.Show(TwoSquares(kRed, kGreen));
  GrabComplete();
  ASSERT_TRUE(viewport_.progressive_complete());
  viewport_.SetStandardView(StandardView::kIsometric);
  QApplication::processEvents();
  EXPECT_FALSE(viewport_.progressive_complete());
  GrabComplete();
}

TEST_F(ViewportToolsTest, PicksTheClickedPointAndMeasuresTheDistance) {
  cloud_view_.Show(TwoSquares(kRed, kGreen));
  SceneOverlay overlay(&viewport_);
  MeasureTool tool(&viewport_, &cloud_view_, &overlay);
  ASSERT_TRUE(tool.PickAt(CentreOf(Pixel::kRed)));
  ASSERT_TRUE(tool.PickAt(CentreOf(Pixel::kGreen)));
  ASSERT_EQ(tool.picks_mm().size(), 2u);
  // The squares' centres are at x = -1.25 and +1.25 mm, z = 0; picking finds the grid
  // point nearest the click (grid spacing 0.015 mm, a pixel about 0.01 mm here).
  EXPECT_NEAR(tool.picks_mm()[0].x(), -kSquareCenterX, 0.05);
  EXPECT_NEAR(tool.picks_mm()[1].x(), kSquareCenterX, 0.05);
  EXPECT_NEAR(tool.picks_mm()[0].y(), 0.0, 0.05);
  ASSERT_TRUE(tool.distance_mm().has_value());
  EXPECT_NEAR(*tool.distance_mm(), 2 * kSquareCenterX, 0.07);
  EXPECT_TRUE(tool.text().contains("Distance 2.5"));
  // The gap between the squares holds no point.
  const QPointF gap = (CentreOf(Pixel::kRed) + CentreOf(Pixel::kGreen)) / 2;
  EXPECT_FALSE(tool.PickAt(gap));
}

// Picked points are marked white inside a black ring, so they stand out on every frame color
// of the per-frame shading (a marker in one of those colors vanished on its frame).
TEST_F(ViewportToolsTest, PickMarkersStandOutOnEveryFrameColor) {
  cloud_view_.Show(TwoSquares(kRed, kGreen));
  const QPointF left_at = CentreOf(Pixel::kRed);
  const double ratio = viewport_.devicePixelRatioF();
  const QRect around(qRound((left_at.x() - 12) * ratio), qRound((left_at.y() - 12) * ratio), qRound(24 * ratio),
                     qRound(24 * ratio));
  SceneOverlay overlay(&viewport_);
  overlay.SetMarkers({Eigen::Vector3f(-kSquareCenterX, 0, 0), Eigen::Vector3f(kSquareCenterX, 0, 0)});
  for (int frame = 0; frame < 12; ++frame) {
    core::PointCloud cloud = TwoSquares(kRed, kRed);
    cloud_view_.Show(cloud, ShowOptions{.frame_of_point = std::vector<std::uint16_t>(cloud.size(), frame)});
    cloud_view_.SetStyle(CloudStyle{.shading = Shading::kFrame});
    const QImage image = GrabComplete();
    long white = 0, black = 0;
    for (int y = around.top(); y <= around.bottom(); ++y)
      for (int x = around.left(); x <= around.right(); ++x) {
        const QRgb p = image.pixel(x, y);
        white += qRed(p) > 235 && qGreen(p) > 235 && qBlue(p) > 235;
        black += qRed(p) < 20 && qGreen(p) < 20 && qBlue(p) < 20;
      }
    // About 11 x 11 white pixels inside a ring of about 100 black ones (at ratio 1).
    EXPECT_GT(white, 60 * ratio * ratio) << "frame " << frame;
    EXPECT_GT(black, 40 * ratio * ratio) << "frame " << frame;
  }
}

TEST_F(ViewportToolsTest, TheClippingBoxHidesAndUnpicksWhatIsOutside) {
  cloud_view_.Show(TwoSquares(kRed, kGreen));
  const QPointF green_at = CentreOf(Pixel::kGreen);
  ClipBox clip;
  clip.enabled = true;
  clip.box_mm = Eigen::AlignedBox3f(Eigen::Vector3f(-5, -5, -1), Eigen::Vector3f(0, 5, 1));
  cloud_view_.SetClipBox(clip);
  const QImage image = GrabComplete();
  EXPECT_EQ(Count(image, Pixel::kGreen, image.rect()).count, 0);
  EXPECT_GT(Count(image, Pixel::kRed, image.rect()).count, 0.03 * image.width() * image.height());
  EXPECT_FALSE(cloud_view_.PickPoint(green_at).has_value());

  ClipBox empty;
  empty.enabled = true;
  empty.box_mm = Eigen::AlignedBox3f(Eigen::Vector3f(1, 1, 1), Eigen::Vector3f(0, 2, 2));
  EXPECT_THROW(cloud_view_.SetClipBox(empty), core::InputError);
}

TEST_F(ViewportToolsTest, FrameShadingPaintsEachFrameInItsColor) {
  core::PointCloud cloud = TwoSquares(kRed, kRed);
  std::vector<std::uint16_t> frames(cloud.size(), 0);
  std::fill(frames.begin() + static_cast<long>(frames.size() / 2), frames.end(), 1);
  cloud_view_.Show(cloud, ShowOptions{.frame_of_point = frames});
  ASSERT_TRUE(cloud_view_.HasShading(Shading::kFrame));
  cloud_view_.SetStyle(CloudStyle{.shading = Shading::kFrame});
  const QImage image = GrabComplete();
  const QRgb left = image.pixel(qRound(image.width() * 0.3), image.height() / 2);
  const QRgb right = image.pixel(qRound(image.width() * 0.7), image.height() / 2);
  const core::Rgb8 c0 = FrameColor(0), c1 = FrameColor(1);
  EXPECT_NEAR(qRed(left), c0[0], 3);
  EXPECT_NEAR(qGreen(left), c0[1], 3);
  EXPECT_NEAR(qRed(right), c1[0], 3);
  EXPECT_NEAR(qGreen(right), c1[1], 3);
}

TEST_F(ViewportToolsTest, ScreenshotIsThePictureAsShown) {
  cloud_view_.Show(TwoSquares(kRed, kGreen));
  const QImage shown = GrabComplete();
  QTemporaryDir dir;
  const QString path = dir.filePath("shot.png");
  viewport_.SaveScreenshot(path);
  const QImage saved(path);
  ASSERT_FALSE(saved.isNull());
  EXPECT_EQ(saved.size(), shown.size());
  EXPECT_EQ(CountDifferentPixels(saved.convertToFormat(shown.format()), shown), 0);
  EXPECT_THROW(viewport_.SaveScreenshot(dir.filePath("no/such/folder/shot.png")), core::RuntimeError);
}

TEST_F(ViewportToolsTest, ALassoAroundTheGreenSquareSelectsExactlyItsPoints) {
  cloud_view_.Show(TwoSquares(kRed, kGreen));
  const QImage image = GrabComplete();
  const double ratio = viewport_.devicePixelRatioF();
  // An outline a few pixels outside the green square's pixels (device-independent px).
  const QRect green = Count(image, Pixel::kGreen, image.rect()).bounds;
  const double l = green.left() / ratio - 4, r = (green.right() + 1) / ratio + 4;
  const double t = green.top() / ratio - 4, b = (green.bottom() + 1) / ratio + 4;
  const std::vector<bool> inside = cloud_view_.PointsInside({{l, t}, {r, t}, {r, b}, {l, b}});
  std::size_t green_inside = 0, red_inside = 0;
  for (std::size_t i = 0; i < inside.size(); ++i) {
    if (!inside[i]) continue;
    (cloud_view_.cloud().colors[i] == kGreen ? green_inside : red_inside) += 1;
  }
  EXPECT_EQ(green_inside, std::size_t(kPointsPerSide * kPointsPerSide));
  EXPECT_EQ(red_inside, 0u);
  // A triangle over the left half of the red square takes about half of it.
  const QRect red = Count(image, Pixel::kRed, image.rect()).bounds;
  const double rl = red.left() / ratio - 4, rr = (red.right() + 1) / ratio + 4;
  const double rt = red.top() / ratio - 4, rb = (red.bottom() + 1) / ratio + 4;
  const std::vector<bool> half = cloud_view_.PointsInside({{rl, rt}, {rr, rb}, {rl, rb}});
  const auto count = std::count(half.begin(), half.end(), true);
  EXPECT_NEAR(static_cast<double>(count), 0.5 * kPointsPerSide * kPointsPerSide, 0.06 * kPointsPerSide * kPointsPerSide);
}

TEST_F(ViewportToolsTest, TopViewLooksDownTheZAxis) {
  // The squares lie in z = 0: from the top they are side by side as from the front (-z
  // default); from the front (along +y) they are edge-on, a thin line.
  cloud_view_.Show(TwoSquares(kRed, kGreen));
  viewport_.SetStandardView(StandardView::kTop);
  const QImage top = GrabComplete();
  viewport_.SetStandardView(StandardView::kFront);
  const QImage front = GrabComplete();
  const QRect top_red = Count(top, Pixel::kRed, top.rect()).bounds;
  const QRect front_red = Count(front, Pixel::kRed, front.rect()).bounds;
  EXPECT_GT(top_red.height(), 0.2 * top.height());
  EXPECT_LT(front_red.height(), 0.05 * front.height());
}

}  // namespace
}  // namespace colorscan::ui
