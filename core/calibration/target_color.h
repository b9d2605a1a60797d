#pragma once
// The camera's color response from the two-plane target's own picture: the plate and the pits
// have known, neutral reflectances, so per channel plate = black + r_plate * W and
// pit = black + r_pit * W give the black level and the white value W of a perfect white under
// this light and exposure (a white balance; the color chart is future work).

#include "core/calibration/calibration.h"
#include "core/calibration/pit_detection.h"
#include "core/image/image.h"

namespace colorscan::core {

// Uses the detected pits' floors and the plate around them. Throws InputError when the
// detection was refused.
ColorResponse MeasureColorResponse(const Image8& picture, PixelFormat format, const PitDetection& detection,
                                   const TwoPlaneTarget& target);

}  // namespace colorscan::core
