#include "tests/ui/pixel_census.h"

#include <algorithm>
#include <cstdlib>

#include <QString>
#include <QtGlobal>

#include <gtest/gtest.h>

namespace colorscan::ui::test {

void AddSquare(float center_x, core::Rgb8 color, core::PointCloud& cloud) {
  const float step = kSquareSide / (kPointsPerSide - 1);
  for (int i = 0; i < kPointsPerSide; ++i) {
    for (int j = 0; j < kPointsPerSide; ++j) {
      cloud.positions_mm.emplace_back(center_x - kSquareSide / 2 + i * step,
                                      -kSquareSide / 2 + j * step, 0.0f);
      cloud.colors.push_back(color);
    }
  }
}

core::PointCloud TwoSquares(core::Rgb8 left, core::Rgb8 right) {
  core::PointCloud cloud;
  AddSquare(-kSquareCenterX, left, cloud);
  AddSquare(kSquareCenterX, right, cloud);
  return cloud;
}

Pixel Classify(QRgb rgb) {
  const int r = qRed(rgb), g = qGreen(rgb), b = qBlue(rgb);
  if (r > 200 && g < 60 && b < 60) return Pixel::kRed;
  if (g > 200 && r < 60 && b < 60) return Pixel::kGreen;
  auto near = [](int value, int expected) { return std::abs(value - expected) <= 8; };
  if (near(r, kBackground.red()) && near(g, kBackground.green()) &&
      near(b, kBackground.blue())) {
    return Pixel::kBackground;
  }
  return Pixel::kOther;
}

Census Count(const QImage& image, Pixel wanted, const QRect& area) {
  Census census;
  for (int y = area.top(); y <= area.bottom(); ++y) {
    for (int x = area.left(); x <= area.right(); ++x) {
      if (Classify(image.pixel(x, y)) != wanted) continue;
      ++census.count;
      census.mean_x += x;
      census.mean_y += y;
      census.bounds |= QRect(x, y, 1, 1);
    }
  }
  if (census.count > 0) {
    census.mean_x /= census.count;
    census.mean_y /= census.count;
  }
  return census;
}

long CountDifferentPixels(const QImage& a, const QImage& b) {
  long different = 0;
  for (int y = 0; y < std::min(a.height(), b.height()); ++y) {
    for (int x = 0; x < std::min(a.width(), b.width()); ++x) {
      if (a.pixel(x, y) != b.pixel(x, y)) ++different;
    }
  }
  return different;
}

void SaveForInspection(const QImage& image) {
  const QByteArray dir = qgetenv("COLORSCAN_TEST_IMAGE_DIR");
  if (dir.isEmpty()) return;
  static int serial = 0;
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  image.save(QString("%1/%2_%3.png").arg(QString::fromLocal8Bit(dir), test->name()).arg(++serial));
}

void SaveWindowShot(QWidget& window, const QString& name) {
  const QByteArray dir = qgetenv("COLORSCAN_SCREENSHOT_DIR");
  if (dir.isEmpty()) return;
  window.grab().save(QString("%1/%2.png").arg(QString::fromLocal8Bit(dir), name));
}

}  // namespace colorscan::ui::test
