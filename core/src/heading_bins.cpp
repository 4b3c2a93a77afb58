#include "cganrrt/core/heading_bins.hpp"

#include <cmath>

#include "cganrrt/core/error.hpp"

namespace cganrrt::core {

int heading_bin(double yaw, int bins) {
  CGANRRT_CHECK(bins >= 1, "heading bins must be at least 1, got " << bins);
  const double turns = yaw / (2 * M_PI);
  const long k = std::lround((turns - std::floor(turns)) * bins);
  return static_cast<int>(k % bins);
}

int mirrored_bin(int bin, int bins, bool x, bool y, bool transpose) {
  CGANRRT_CHECK(bins >= 4 && bins % 4 == 0,
                "mirrored_bin: bins must be a multiple of 4, got " << bins);
  const auto wrap = [bins](int k) { return ((k % bins) + bins) % bins; };
  if (x) bin = wrap(bins / 2 - bin);
  if (y) bin = wrap(-bin);
  if (transpose) bin = wrap(bins / 4 - bin);
  return bin;
}

Grid<std::uint8_t> mirrored_heading_bits(const Grid<std::uint8_t>& bits, bool x, bool y,
                                         bool transpose) {
  std::uint8_t turned[256];
  for (int set = 0; set < 256; ++set) {
    std::uint8_t out = 0;
    for (int k = 0; k < kHeadingBins; ++k) {
      if (set & (1 << k))
        out |= static_cast<std::uint8_t>(1u << mirrored_bin(k, kHeadingBins, x, y, transpose));
    }
    turned[set] = out;
  }
  Grid<std::uint8_t> out = mirrored(bits, x, y);
  if (transpose) out = transposed(out);
  for (std::uint8_t& v : out.cells()) v = turned[v];
  return out;
}

Grid<std::uint8_t> heading_bits(int width, int height, int fine,
                                const std::vector<float>& histogram) {
  static_assert(kHeadingBins <= 8, "a pixel's heading set is one byte");
  CGANRRT_CHECK(fine >= 1 && histogram.size() == static_cast<std::size_t>(width) * height * fine,
                "heading_bits: expected " << width << "x" << height << "x" << fine
                                          << " weights, got " << histogram.size());
  std::vector<std::uint8_t> coarse(static_cast<std::size_t>(fine));
  for (int j = 0; j < fine; ++j) {
    coarse[static_cast<std::size_t>(j)] =
        static_cast<std::uint8_t>(1u << heading_bin(2 * M_PI * j / fine, kHeadingBins));
  }
  Grid<std::uint8_t> bits(width, height, 0);
  for (std::size_t p = 0; p < bits.size(); ++p) {
    std::uint8_t set = 0;
    for (int j = 0; j < fine; ++j) {
      if (histogram[p * static_cast<std::size_t>(fine) + static_cast<std::size_t>(j)] > 0) {
        set |= coarse[static_cast<std::size_t>(j)];
      }
    }
    bits.cells()[p] = set;
  }
  return bits;
}

}  // namespace cganrrt::core
