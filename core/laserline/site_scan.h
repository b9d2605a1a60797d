#pragma once
// The hot loops of line extraction: the maximum of a run of sensor sites and where it is.
// A "site" is every stride-th byte of a row (stride 1: Mono8, 2: the red sites of a Bayer RG8
// row, 3: the red channel of RGB8). Stride 1 and 2 use SSE2 (part of baseline x86-64, so no
// run-time dispatch is needed); other strides and other machines take a plain loop.

#include <cstdint>

namespace colorscan::core {

// The highest value of sites [begin, end) of `row`; 0 for an empty range.
std::uint8_t MaxSite(const std::uint8_t* row, int stride, int begin, int end);

// The first site in [begin, end) whose value is at least `value`; end when there is none.
int FirstSiteAtLeast(const std::uint8_t* row, int stride, int begin, int end, std::uint8_t value);

}  // namespace colorscan::core
