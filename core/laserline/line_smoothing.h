#pragma once
// Rule 9 of laser_line.h (internal to core/laserline): the centres smoothed along the line.
// Speckle moves each row's centre by a few tenths of a pixel (on `sim` 0.32 px RMS, against
// 0.038 px from everything else), and on the default rig at f/4 the errors of red-site rows
// 2 px apart are nearly independent (correlation 0.05 to 0.08; docs/accuracy.md, "Where a
// frame's error comes from"): the speckle limit of one measurement (Dorsch et al., speckle.h)
// is beaten by averaging several rows, at the cost of lateral resolution along the line
// (4 px, about 0.5 mm on the object at the default rig's scale). The fit is a parabola in the
// row, so a slanted or evenly curved line keeps its centres; where the line kinks (a crease of
// the surface) a wider window would bias the centres, which is why the default is 4 px (on
// sim:ideal the line-extraction RMS stays 0.047 px at 4 px and rises to 0.052 px at 6 px).

#include <optional>
#include <vector>

#include "core/laserline/laser_line.h"
#include "core/laserline/line_rows.h"

namespace colorscan::core {

// `found` is indexed by picture row; the rows searched are those of `rows` that are multiples
// of `row_step` (2 on Bayer: the red-site rows). Each found row's centre becomes the value at
// its row of the least-squares parabola through the found site rows at most
// options.along_line_half_px / row_step site rows above and below it; each side stops at the
// first centre that jumps by more than max_row_jump_px from the previous one (never across a
// depth jump). Rows not found are skipped; with fewer than 4 site rows the centre is kept.
void SmoothAlongLine(std::vector<std::optional<LineSample>>& found, const RowRange& rows, int row_step,
                     const LaserLineOptions& options);

}  // namespace colorscan::core
