#pragma once
// Demosaicing the four 8-bit Bayer layouts cameras deliver (GenICam BayerRG8, BayerGR8,
// BayerBG8, BayerGB8). core::ToRgb (bayer.h) handles BayerRG8, the layout the pipeline reads.

#include "core/image/image.h"

namespace colorscan::core {

// Named by the colors of the first row's first two sites, as GenICam names them.
enum class BayerLayout { kRG, kGR, kBG, kGB };

// One-channel mosaic to RGB (edge-aware, OpenCV's EA method). Throws InputError on a picture
// that is not one channel.
Image8 DemosaicToRgb(const Image8& mosaic, BayerLayout layout);

}  // namespace colorscan::core
