#include "cganrrt/guided/corridor.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <queue>
#include <sstream>

#include "cganrrt/core/error.hpp"
#include "support.hpp"

namespace cganrrt::guided {

std::vector<float> grid_distances(const core::OccupancyGrid& map, int x0, int y0) {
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

CorridorSource::CorridorSource(CorridorOptions options) : options_(options) {
  CGANRRT_CHECK(options.slack >= 0 && std::isfinite(options.slack),
                "corridor slack must be a finite number >= 0, got " << options.slack);
}

std::string CorridorSource::describe() const {
  std::ostringstream out;
  out << "corridor (slack " << options_.slack << ")";
  return out.str();
}

Region CorridorSource::region(const core::OccupancyGrid& map, const planner::Problem& problem) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto [sx, sy] = detail::pixel_of(map, problem.start);
  const auto [gx, gy] = detail::pixel_of(map, problem.goal);
  const std::vector<float> ds = grid_distances(map, sx, sy);
  const std::vector<float> dg = grid_distances(map, gx, gy);
  float best = std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i < ds.size(); ++i) best = std::min(best, ds[i] + dg[i]);
  Region r;
  r.weight = core::Grid<float>(map.width(), map.height(), 0.0f);
  if (std::isfinite(best)) {
    const float limit = best * static_cast<float>(1.0 + options_.slack) + 1e-3f;
    std::vector<float>& w = r.weight.cells();
    for (std::size_t i = 0; i < ds.size(); ++i) w[i] = ds[i] + dg[i] <= limit ? 1.0f : 0.0f;
  }
  r.guidance_s = detail::seconds_since(t0);
  return r;
}

}  // namespace cganrrt::guided
