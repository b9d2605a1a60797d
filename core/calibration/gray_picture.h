#pragma once
// A calibration picture as float gray levels for the target detectors (include only from .cc
// files: it returns a cv::Mat).

#include <opencv2/core.hpp>

#include "core/image/image.h"

namespace colorscan::core {

// The targets are neutral (white plate, dark print or pits), so a Bayer mosaic needs no
// demosaicing: each of the four sites of a 2 x 2 cell is scaled so that the bright plate reads
// alike on all of them (the 90th percentile of each), which keeps the full resolution and adds
// no interpolation shifts to the edges. Mono and RGB pictures become their luma. CV_32F.
cv::Mat GrayPicture(const Image8& picture, PixelFormat format);

}  // namespace colorscan::core
