#pragma once

// Small pieces every region source of the guided library uses (not installed).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

#include "cganrrt/core/geometry.hpp"
#include "cganrrt/core/occupancy.hpp"

namespace cganrrt::guided::detail {

inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The pixel (x, y) that holds point p, clamped to the map (a point on the far border belongs to
// the last pixel).
inline std::pair<int, int> pixel_of(const core::OccupancyGrid& map, core::Point2 p) {
  return {std::clamp(static_cast<int>(std::floor(p.x)), 0, map.width() - 1),
          std::clamp(static_cast<int>(std::floor(p.y)), 0, map.height() - 1)};
}

}  // namespace cganrrt::guided::detail
