#pragma once
// The plain reference implementation of ExtractLaserLine's rules (laser_line.h): every row
// copied into a float vector, std::max_element for the peak, loops for everything else, in
// double precision. Slow and obviously right; tests check the fast path against it on many
// random pictures (same rows, same centres within 1e-4 px).

#include <vector>

#include "core/image/image.h"
#include "core/laserline/laser_line.h"

namespace colorscan::core {

std::vector<LineSample> ExtractLaserLineReference(const Image8& picture, PixelFormat format,
                                                  const LaserLineOptions& options = {});
// With rule 10's albedo (laser_albedo.h), the size of the picture.
std::vector<LineSample> ExtractLaserLineReference(const Image8& picture, const LaserAlbedo& albedo, PixelFormat format,
                                                  const LaserLineOptions& options = {});

}  // namespace colorscan::core
