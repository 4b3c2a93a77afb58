#pragma once

#include <cmath>
#include <limits>
#include <vector>

#include "cganrrt/core/occupancy.hpp"

namespace cganrrt::testing {

// Brute force: Dijkstra over every free lattice vertex plus start and goal, with every pair
// checked eagerly. A superset of the convex corners, no tangency pruning, no laziness.
inline double brute_force_length(const core::OccupancyGrid& map, core::Point2 s, core::Point2 g) {
  std::vector<core::Point2> v{s, g};
  for (int y = 0; y <= map.height(); ++y) {
    for (int x = 0; x <= map.width(); ++x) {
      const core::Point2 p{double(x), double(y)};
      if (map.point_free(p)) v.push_back(p);
    }
  }
  std::vector<double> dist(v.size(), std::numeric_limits<double>::infinity());
  std::vector<bool> done(v.size(), false);
  dist[0] = 0;
  for (;;) {
    std::size_t u = v.size();
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (!done[i] && std::isfinite(dist[i]) && (u == v.size() || dist[i] < dist[u])) u = i;
    }
    if (u == v.size()) break;
    done[u] = true;
    if (u == 1) break;
    for (std::size_t w = 0; w < v.size(); ++w) {
      if (done[w]) continue;
      const double nd = dist[u] + core::distance(v[u], v[w]);
      if (nd < dist[w] && map.segment_free(v[u], v[w])) dist[w] = nd;
    }
  }
  return dist[1];
}

}  // namespace cganrrt::testing
