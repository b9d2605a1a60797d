#pragma once
// Bayer RG8 pictures: demosaicing color pictures, and reading the red sites of laser pictures.

#include "core/image/image.h"

namespace colorscan::core {

// A camera picture to RGB: Bayer RG8 is demosaiced (edge-aware, OpenCV's EA method), Mono8 is
// copied to three channels, RGB8 is returned as it is.
Image8 ToRgb(const Image8& picture, PixelFormat format);

}  // namespace colorscan::core
