#include "cganrrt/core/distances.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace cganrrt::core {

std::vector<float> grid_distances(const OccupancyGrid& map, int x0, int y0) {
  const int w = map.width();
  const int h = map.height();
  constexpr float kInf = std::numeric_limits<float>::infinity();
  std::vector<float> dist(static_cast<std::size_t>(w) * h, kInf);
  if (map.occupied(x0, y0)) return dist;
  using Entry = std::pair<float, std::uint32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  const auto index = [w](int x, int y) { return static_cast<std::uint32_t>(y) * w + x; };
  dist[index(x0, y0)] = 0.0f;
  open.push({0.0f, index(x0, y0)});
  constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  constexpr float kStep[8] = {1, 1, 1, 1, 1.41421356f, 1.41421356f, 1.41421356f, 1.41421356f};
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (d > dist[i]) continue;
    const int x = static_cast<int>(i % w);
    const int y = static_cast<int>(i / w);
    for (int k = 0; k < 8; ++k) {
      const int nx = x + kDx[k];
      const int ny = y + kDy[k];
      if (map.occupied(nx, ny)) continue;
      if (k >= 4 && (map.occupied(nx, y) || map.occupied(x, ny))) continue;
      const std::uint32_t j = index(nx, ny);
      const float nd = d + kStep[k];
      if (nd < dist[j]) {
        dist[j] = nd;
        open.push({nd, j});
      }
    }
  }
  return dist;
}

Grid<std::uint8_t> near_optimal_cells(const OccupancyGrid& map, Pixel a, Pixel b, double slack) {
  const std::vector<float> da = grid_distances(map, a.first, a.second);
  const std::vector<float> db = grid_distances(map, b.first, b.second);
  float best = std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i < da.size(); ++i) best = std::min(best, da[i] + db[i]);
  Grid<std::uint8_t> cells(map.width(), map.height(), 0);
  if (!std::isfinite(best)) return cells;
  // The small absolute term keeps the cells of the optimum itself whatever the float rounding.
  const float limit = best * static_cast<float>(1.0 + slack) + 1e-3f;
  std::vector<std::uint8_t>& c = cells.cells();
  for (std::size_t i = 0; i < da.size(); ++i) c[i] = da[i] + db[i] <= limit ? 1 : 0;
  return cells;
}

}  // namespace cganrrt::core
