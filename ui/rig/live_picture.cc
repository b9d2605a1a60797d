#include "ui/rig/live_picture.h"

#include "core/image/bayer.h"
#include "core/laserline/laser_line.h"

namespace colorscan::ui {
namespace {

constexpr std::uint8_t kSaturatedDn = 255;

// Raw values as grey (a laser picture's line is brightest on the red sites of the mosaic).
QImage RawAsGrey(const core::Image8& raw, int* saturated) {
  QImage image(raw.width, raw.height, QImage::Format_RGB888);
  for (int v = 0; v < raw.height; ++v) {
    const std::uint8_t* in = raw.row(v);
    uchar* out = image.scanLine(v);
    for (int u = 0; u < raw.width; ++u, out += 3) {
      const std::uint8_t value = in[u * raw.channels];
      if (value >= kSaturatedDn) {
        ++*saturated;
        out[0] = qRed(kSaturatedColor), out[1] = qGreen(kSaturatedColor), out[2] = qBlue(kSaturatedColor);
      } else {
        out[0] = out[1] = out[2] = value;
      }
    }
  }
  return image;
}

QImage RgbImage(const core::Image8& rgb, int* saturated) {
  QImage image(rgb.width, rgb.height, QImage::Format_RGB888);
  for (int v = 0; v < rgb.height; ++v) {
    const std::uint8_t* in = rgb.row(v);
    uchar* out = image.scanLine(v);
    for (int u = 0; u < rgb.width; ++u, in += 3, out += 3) {
      if (in[0] >= kSaturatedDn || in[1] >= kSaturatedDn || in[2] >= kSaturatedDn) {
        ++*saturated;
        out[0] = qRed(kSaturatedColor), out[1] = qGreen(kSaturatedColor), out[2] = qBlue(kSaturatedColor);
      } else {
        out[0] = in[0], out[1] = in[1], out[2] = in[2];
      }
    }
  }
  return image;
}

}  // namespace

LivePicture MakeLivePicture(const hw::Picture& picture, const PictureContext& context) {
  LivePicture live;
  live.laser = context.filter_closed;
  live.step = context.step;
  if (live.laser) {
    live.image = RawAsGrey(picture.image, &live.saturated_px);
    for (const core::LineSample& sample : core::ExtractLaserLine(picture.image, picture.format)) {
      live.line_px.append(QPointF(sample.u_px, sample.row));
    }
  } else {
    live.image = RgbImage(core::ToRgb(picture.image, picture.format), &live.saturated_px);
  }
  return live;
}

}  // namespace colorscan::ui
