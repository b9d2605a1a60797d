#pragma once
// A camera picture made ready for the live camera view: an RGB QImage (color pictures
// demosaiced; laser pictures shown as their raw values in grey so the line stands out),
// saturated pixels painted magenta, and the extracted laser line (core/laserline) to draw
// over it. Built on the device thread; QImage may be made outside the GUI thread.

#include <QImage>
#include <QMetaType>
#include <QPointF>
#include <QVector>

#include "hardware/devices.h"
#include "ui/rig/device_tap.h"

namespace colorscan::ui {

struct LivePicture {
  QImage image;                // RGB888, the picture's full size
  QVector<QPointF> line_px;    // laser pictures: (u, row) of each extracted line sample
  int saturated_px = 0;        // pixels at 255 in any channel
  bool laser = false;          // a laser picture (filter closed)
  int step = 0;                // the laser stepper's step when it was taken
};

// The saturation colour drawn over the picture.
inline constexpr QRgb kSaturatedColor = 0xffff00ff;

// Throws core::InputError when the picture's format and size do not fit.
LivePicture MakeLivePicture(const hw::Picture& picture, const PictureContext& context);

}  // namespace colorscan::ui

Q_DECLARE_METATYPE(colorscan::ui::LivePicture)
