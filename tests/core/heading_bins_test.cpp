#include "cganrrt/core/heading_bins.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace cganrrt::core {
namespace {

// The yaw of an image's heading after the image is mirrored and transposed (a picture's arrow).
double turned_yaw(double yaw, bool x, bool y, bool transpose) {
  double dx = std::cos(yaw);
  double dy = std::sin(yaw);
  if (x) dx = -dx;
  if (y) dy = -dy;
  if (transpose) std::swap(dx, dy);
  return std::atan2(dy, dx);
}

TEST(HeadingBins, ABinHoldsTheYawsNearestItsCentre) {
  EXPECT_EQ(heading_bin(0.0, 8), 0);
  EXPECT_EQ(heading_bin(2 * M_PI - 0.01, 8), 0);
  EXPECT_EQ(heading_bin(-M_PI / 4, 8), 7);
  EXPECT_EQ(heading_bin(M_PI, 8), 4);
  EXPECT_EQ(heading_bin(0.39, 8), 0);  // 22.3 degrees
  EXPECT_EQ(heading_bin(0.40, 8), 1);  // 22.9 degrees
  EXPECT_EQ(heading_bin(9 * M_PI / 4, 8), 1);
}

TEST(HeadingBins, AMirroredBinIsTheBinOfTheMirroredYaw) {
  for (const int bins : {4, 8, 72}) {
    for (int s = 0; s < 8; ++s) {
      const bool x = (s & 1) != 0;
      const bool y = (s & 2) != 0;
      const bool t = (s & 4) != 0;
      for (int k = 0; k < bins; ++k) {
        const double centre = 2 * M_PI * k / bins;
        EXPECT_EQ(mirrored_bin(k, bins, x, y, t), heading_bin(turned_yaw(centre, x, y, t), bins))
            << "bin " << k << " of " << bins << ", symmetry " << s;
      }
    }
  }
  EXPECT_THROW(mirrored_bin(0, 6, true, false, false), Error);
}

TEST(HeadingBins, MirroredSetsMoveWithTheirPixelsAndTurn) {
  Grid<std::uint8_t> bits(5, 3, 0);
  bits(1, 0) = 1 << 0 | 1 << 1;  // 0 and 45 degrees
  for (int s = 0; s < 8; ++s) {
    const bool x = (s & 1) != 0;
    const bool y = (s & 2) != 0;
    const bool t = (s & 4) != 0;
    const Grid<std::uint8_t> out = mirrored_heading_bits(bits, x, y, t);
    int px = x ? 3 : 1;
    int py = y ? 2 : 0;
    if (t) std::swap(px, py);
    ASSERT_EQ(out.width(), t ? 3 : 5);
    const std::uint8_t want = static_cast<std::uint8_t>(1u << mirrored_bin(0, 8, x, y, t) |
                                                        1u << mirrored_bin(1, 8, x, y, t));
    EXPECT_EQ(out(px, py), want) << "symmetry " << s;
    int set = 0;
    for (const std::uint8_t v : out.cells()) set += v != 0;
    EXPECT_EQ(set, 1);
  }
}

TEST(HeadingBins, AHistogramPoolsIntoTheCoarseBinsOfItsWeightedBins) {
  // Two pixels, 72 fine bins of 5 degrees: 20 degrees pools into bin 0, 25 into bin 1, 355 into
  // bin 0 again; a pixel without weight has no bin.
  std::vector<float> histogram(2 * 72, 0.0f);
  histogram[4] = 0.5f;
  histogram[5] = 1.0f;
  histogram[71] = 2.0f;
  const Grid<std::uint8_t> bits = heading_bits(2, 1, 72, histogram);
  EXPECT_EQ(bits(0, 0), 0b11);
  EXPECT_EQ(bits(1, 0), 0);
  histogram[72 + 36] = 1.0f;  // 180 degrees
  EXPECT_EQ(heading_bits(2, 1, 72, histogram)(1, 0), 1 << 4);
  EXPECT_THROW(heading_bits(3, 1, 72, histogram), Error);
}

}  // namespace
}  // namespace cganrrt::core
