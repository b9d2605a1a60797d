#pragma once
// What the line extractors share (internal to core/laserline): where the laser's sites are in
// a picture, which rows and sites the region of interest covers, the quality score, and how
// the rows found are put together (the Bayer odd-row rule of laser_line.h, rule 1).

#include <optional>
#include <vector>

#include "core/image/image.h"
#include "core/laserline/laser_line.h"

namespace colorscan::core {

struct SiteLayout {
  int stride_bytes = 1;  // from one site to the next in a row
  int spacing_px = 1;    // columns from one site to the next
  bool bayer = false;    // red sites on even rows only
};

struct RowRange {
  int begin = 0, end = 0;  // [begin, end)
};
struct SiteRange {
  int begin = 0, end = 0;  // site indices [begin, end)
};

// Throws InputError when the picture does not fit the format.
SiteLayout LayoutOf(const Image8& picture, PixelFormat format);
// These two throw InputError when the region of interest leaves the picture.
RowRange RowsOf(const Image8& picture, const RegionOfInterest& roi);
SiteRange SitesOf(const Image8& picture, const SiteLayout& layout, const RegionOfInterest& roi);

// laser_line.h, rule 8.
double LineQuality(double height_dn, bool saturated, const LaserLineOptions& options);

// The samples of the rows found (indexed by row, set with their row already or not), with the
// Bayer odd rows filled in from their neighbours, in increasing row order.
std::vector<LineSample> CollectRows(std::vector<std::optional<LineSample>>& found, const RowRange& rows,
                                    const SiteLayout& layout, const LaserLineOptions& options);

}  // namespace colorscan::core
