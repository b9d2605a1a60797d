#pragma once
// Helpers of the GUI tests: a scene of two colored squares whose place on screen is known,
// and a census of the pixels read back from the viewport.

#include <QColor>
#include <QImage>
#include <QRect>
#include <QString>
#include <QWidget>

#include "core/geometry/point_cloud.h"

namespace colorscan::ui::test {

inline constexpr core::Rgb8 kRed{255, 0, 0};
inline constexpr core::Rgb8 kGreen{0, 255, 0};
inline const QColor kBackground(0, 0, 96);  // a dark blue that neither square contains
// Dense enough that the squares are solid at the default point size: about 2 pixels from
// point to point in an 800 x 600 window.
inline constexpr int kPointsPerSide = 100;
inline constexpr float kSquareSide = 1.5f;      // mm
inline constexpr float kSquareCenterX = 1.25f;  // mm either side of the origin: a 1 mm gap

// kPointsPerSide^2 points of one color filling a square centred at (center_x, 0, 0) in the
// plane z = 0.
void AddSquare(float center_x, core::Rgb8 color, core::PointCloud& cloud);

// Two such squares, `left` of the origin and `right` of it, with a 1 mm gap between them.
core::PointCloud TwoSquares(core::Rgb8 left, core::Rgb8 right);

enum class Pixel { kRed, kGreen, kBackground, kOther };

// Which of the scene's colors a pixel is, with a margin for rounding.
Pixel Classify(QRgb rgb);

// Counts and centroid of one class of pixels in a rectangle of the image.
struct Census {
  long count = 0;
  double mean_x = 0.0;
  double mean_y = 0.0;
  QRect bounds;  // of the pixels counted
};

Census Count(const QImage& image, Pixel wanted, const QRect& area);

long CountDifferentPixels(const QImage& a, const QImage& b);

// With COLORSCAN_TEST_IMAGE_DIR set, saves `image` there as <test name>_<n>.png, to look at
// when a test fails. Does nothing otherwise.
void SaveForInspection(const QImage& image);

// With COLORSCAN_SCREENSHOT_DIR set, saves a picture of the whole `window` there as
// <name>.png (the screenshots of docs/images are made this way). Does nothing otherwise.
void SaveWindowShot(QWidget& window, const QString& name);

}  // namespace colorscan::ui::test
