#pragma once

#include "cganrrt/core/grid.hpp"
#include "cganrrt/core/image.hpp"
#include "cganrrt/core/occupancy.hpp"

namespace cganrrt::gan {

// The colour filter that reads a path region off an image: a pixel is "green" when its green
// channel is at least 128 and exceeds both red and blue by at least 64. Pure path green
// (0, 255, 0) passes; white, black, the red start and the blue goal do not.
inline bool is_green(core::Rgb c) { return c.g >= 128 && c.g >= c.r + 64 && c.g >= c.b + 64; }

core::Grid<std::uint8_t> green_mask(const core::RgbImage& image);
// 1 where a weight is positive: a sampling region as a mask, to score against green_mask.
core::Grid<std::uint8_t> positive_mask(const core::Grid<float>& weight);

// The probability head's region: weight 1 where the path probability reaches `threshold`, 0
// elsewhere, compared in float (the threshold rounded to float, as LibTorch compares a float
// tensor with a scalar). The Predictor's picture and the guided library's merged samples both
// cut here.
core::Grid<float> probability_region(const core::Grid<float>& probability, double threshold);

// Sampling weights from a generator output: 1 on green pixels that are free in `map`, 0 elsewhere
// (never on a real obstacle).
core::Grid<float> region_weights(const core::RgbImage& output, const core::OccupancyGrid& map);

// Grows a region (cells > 0) by `px` pixels through the free cells of `map`, never across an
// obstacle: `px` rounds of a 3x3 dilation (OpenCV), alternately 8- and 4-connected, so in open
// space the grown border is an octagon between the diamond and the square of radius `px`. Grown
// cells get weight 1; the region's own cells keep theirs.
void grow_region(core::Grid<float>& region, const core::OccupancyGrid& map, int px);

struct RegionScores {
  double iou = 0.0;   // |A n B| / |A u B|; 1 when both are empty
  double dice = 0.0;  // 2 |A n B| / (|A| + |B|)
};
RegionScores region_scores(const core::Grid<std::uint8_t>& predicted,
                           const core::Grid<std::uint8_t>& truth);

}  // namespace cganrrt::gan
