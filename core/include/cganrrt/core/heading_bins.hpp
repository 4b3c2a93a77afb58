#pragma once

#include <cstdint>
#include <vector>

#include "cganrrt/core/grid.hpp"

namespace cganrrt::core {

// A car's headings per pixel as a set of coarse bins: bin k is centred on k 360 / kHeadingBins
// degrees (yaw in the image frame: 0 along +x, 90 along +y). A car dataset's heading target and a
// heading model's output use these bins; a pixel's set is one byte, bit k for bin k.
inline constexpr int kHeadingBins = 8;

// The bin of `yaw` (radians, any value) among `bins` bins centred on k 2 pi / bins.
int heading_bin(double yaw, int bins);

// The bin that bin `bin` of `bins` becomes when the image is mirrored left-right (`x`), upside
// down (`y`), then transposed: yaw pi - yaw, -yaw, pi / 2 - yaw in that order. `bins` must be a
// multiple of 4, so that each bin goes to a bin.
int mirrored_bin(int bin, int bins, bool x, bool y, bool transpose);

// Heading sets (heading_bits) mirrored left-right (`x`), upside down (`y`), then transposed, as
// a picture of them is: each pixel moves as in core::mirrored and core::transposed, and each of
// its bins turns as mirrored_bin says.
Grid<std::uint8_t> mirrored_heading_bits(const Grid<std::uint8_t>& bits, bool x, bool y,
                                         bool transpose);

// A heading histogram (`fine` weights per pixel, pixel-major, bin j centred on j 2 pi / fine) as
// kHeadingBins-bit sets: bit k set where a fine bin of positive weight falls in coarse bin k.
Grid<std::uint8_t> heading_bits(int width, int height, int fine,
                                const std::vector<float>& histogram);

}  // namespace cganrrt::core
