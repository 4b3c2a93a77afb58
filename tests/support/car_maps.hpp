#pragma once

// Maps the car tests share.
#include "cganrrt/core/occupancy.hpp"

namespace cganrrt::testing {

// 96 x 48: an open room on the left and, on the right, a dead-end corridor 8 px wide (rows
// 20-27, closed at x = 80). A car deep in it facing the closed end gets out only by reversing.
inline core::OccupancyGrid dead_end_map() {
  core::OccupancyGrid map(96, 48);
  map.fill_rect(40, 0, 96, 20, true);
  map.fill_rect(40, 28, 96, 48, true);
  map.fill_rect(80, 20, 96, 28, true);
  map.update_clearance();
  return map;
}

}  // namespace cganrrt::testing
