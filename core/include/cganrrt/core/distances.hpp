#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "cganrrt/core/grid.hpp"
#include "cganrrt/core/occupancy.hpp"

namespace cganrrt::core {

// Exact-as-cheap grid distances from one pixel over the free space: Dijkstra over 8-connected
// free pixels, diagonal steps sqrt(2) and only where both pixels beside them are free (the
// collision rule of OccupancyGrid). +inf where unreachable. Pixel centres are the nodes.
std::vector<float> grid_distances(const OccupancyGrid& map, int x, int y);

using Pixel = std::pair<int, int>;  // (x, y)

// The near-optimal corridor between pixels a and b: 1 on the cells with
// d_a + d_b <= (1 + slack) min(d_a + d_b), 0 elsewhere (all 0 when a and b are not connected).
// It is TransPath's focal map d* / (d_a + d_b) thresholded at 1 / (1 + slack), and it always
// joins a and b when they are connected at all.
Grid<std::uint8_t> near_optimal_cells(const OccupancyGrid& map, Pixel a, Pixel b, double slack);

}  // namespace cganrrt::core
