#include "cganrrt/planner/optimum.hpp"

#include "mesh_search.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <optional>
#include <queue>
#include <vector>

namespace cganrrt::planner {
namespace {

struct Vertex {
  core::Point2 p;
  // Quadrant of the single occupied cell around a corner (+1 = towards larger x / y), 0 for the
  // start and goal, which need no tangency.
  int qx = 0;
  int qy = 0;
};

// A path bending at a convex corner must stay tangent to it: the line through the corner along
// the edge must not enter the corner's occupied quadrant.
bool tangent(const Vertex& v, double dx, double dy) {
  return v.qx == 0 || (v.qx * dx) * (v.qy * dy) <= 0.0;
}

struct Entry {
  double f;
  double g;
  std::uint32_t node;
  std::uint32_t parent;
  bool operator>(const Entry& o) const { return f > o.f; }
};
static_assert(sizeof(Entry) <= kOptimumOpenEntryBytes);

constexpr std::uint32_t kNone = 0xffffffffu;

// The free pixels a point touches: the one it lies in, or the two or four around an edge or vertex.
template <class F>
void touching_free_pixels(const core::OccupancyGrid& map, core::Point2 p, F&& f) {
  const auto span = [](double v, int out[2]) {
    const int fl = static_cast<int>(std::floor(v));
    out[0] = fl;
    out[1] = (v == fl) ? fl - 1 : fl;
  };
  int xs[2];
  int ys[2];
  span(p.x, xs);
  span(p.y, ys);
  for (const int y : ys) {
    for (const int x : xs) {
      if (!map.occupied(x, y)) f(x, y);
    }
  }
}

}  // namespace

bool reachable(const core::OccupancyGrid& map, core::Point2 start, core::Point2 goal) {
  if (!map.point_free(start) || !map.point_free(goal)) return false;
  const int w = map.width();
  const auto id = [w](int x, int y) { return static_cast<std::size_t>(y) * w + x; };
  std::vector<std::uint8_t> seen(static_cast<std::size_t>(w) * map.height(), 0);
  std::vector<std::uint32_t> stack;
  touching_free_pixels(map, start, [&](int x, int y) {
    if (!seen[id(x, y)]) {
      seen[id(x, y)] = 1;
      stack.push_back(static_cast<std::uint32_t>(id(x, y)));
    }
  });
  while (!stack.empty()) {
    const std::uint32_t c = stack.back();
    stack.pop_back();
    const int x = static_cast<int>(c % static_cast<std::uint32_t>(w));
    const int y = static_cast<int>(c / static_cast<std::uint32_t>(w));
    const int nx[4] = {x - 1, x + 1, x, x};
    const int ny[4] = {y, y, y - 1, y + 1};
    for (int k = 0; k < 4; ++k) {
      if (map.occupied(nx[k], ny[k]) || seen[id(nx[k], ny[k])]) continue;
      seen[id(nx[k], ny[k])] = 1;
      stack.push_back(static_cast<std::uint32_t>(id(nx[k], ny[k])));
    }
  }
  bool found = false;
  touching_free_pixels(map, goal, [&](int x, int y) { found = found || seen[id(x, y)]; });
  return found;
}

OptimalPath visibility_graph_path(const core::OccupancyGrid& map, core::Point2 start,
                                  core::Point2 goal, const OptimumBudget& budget) {
  OptimalPath out;
  out.method = "visibility graph";
  if (!reachable(map, start, goal)) return out;
  if (start == goal) {
    out.exists = true;
    out.path = {start, goal};
    out.length = 0.0;
    return out;
  }
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const auto over = [&] {
    return std::chrono::duration<double>(Clock::now() - t0).count() > budget.seconds;
  };

  std::vector<Vertex> vertices{{start, 0, 0}, {goal, 0, 0}};
  for (int vy = 1; vy < map.height(); ++vy) {
    for (int vx = 1; vx < map.width(); ++vx) {
      const bool nw = map.occupied(vx - 1, vy - 1);
      const bool ne = map.occupied(vx, vy - 1);
      const bool sw = map.occupied(vx - 1, vy);
      const bool se = map.occupied(vx, vy);
      if (nw + ne + sw + se != 1) continue;
      const int qx = (ne || se) ? 1 : -1;
      const int qy = (sw || se) ? 1 : -1;
      const core::Point2 p{static_cast<double>(vx), static_cast<double>(vy)};
      if (p == start || p == goal) continue;
      vertices.push_back({p, qx, qy});
    }
  }
  out.corners = vertices.size() - 2;

  const std::size_t n = vertices.size();
  std::vector<double> g(n, std::numeric_limits<double>::infinity());
  std::vector<std::uint32_t> parent(n, kNone);
  std::vector<std::uint8_t> closed(n, 0);
  const auto h = [&](std::uint32_t v) { return core::distance(vertices[v].p, goal); };

  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  open.push({h(0), 0.0, 0, kNone});
  while (!open.empty()) {
    const Entry e = open.top();
    open.pop();
    if (closed[e.node]) continue;
    if (e.parent != kNone && !map.segment_free(vertices[e.parent].p, vertices[e.node].p)) continue;
    closed[e.node] = 1;
    g[e.node] = e.g;
    parent[e.node] = e.parent;
    ++out.expanded;
    if (e.node == 1) break;
    if (open.size() > budget.max_open || over()) {  // each expansion is O(corners) anyway
      out.exists = true;                            // reachable, as checked above
      out.over_budget = true;
      out.path.clear();
      return out;
    }
    const Vertex& u = vertices[e.node];
    for (std::uint32_t v = 1; v < n; ++v) {
      if (closed[v]) continue;
      const Vertex& w = vertices[v];
      const double dx = w.p.x - u.p.x;
      const double dy = w.p.y - u.p.y;
      if (!tangent(u, dx, dy) || !tangent(w, dx, dy)) continue;
      const double ng = e.g + std::sqrt(dx * dx + dy * dy);
      open.push({ng + h(v), ng, v, e.node});
    }
  }
  if (!closed[1]) return out;
  out.exists = true;
  out.length = g[1];
  for (std::uint32_t v = 1; v != kNone; v = parent[v]) out.path.push_back(vertices[v].p);
  std::reverse(out.path.begin(), out.path.end());
  return out;
}

namespace {

std::size_t convex_corners(const core::OccupancyGrid& map) {
  std::size_t n = 0;
  for (int vy = 1; vy < map.height(); ++vy) {
    for (int vx = 1; vx < map.width(); ++vx) {
      n += map.occupied(vx - 1, vy - 1) + map.occupied(vx, vy - 1) + map.occupied(vx - 1, vy) +
               map.occupied(vx, vy) ==
           1;
    }
  }
  return n;
}

}  // namespace

OptimalPath shortest_path(const core::OccupancyGrid& map, core::Point2 start, core::Point2 goal,
                          const OptimumBudget& budget) {
  OptimalPath out;
  out.method = "mesh";
  if (!reachable(map, start, goal)) return out;
  out.corners = convex_corners(map);
  if (start == goal) {
    out.exists = true;
    out.path = {start, goal};
    out.length = 0.0;
    return out;
  }
  std::optional<OptimalPath> found = detail::mesh_shortest_path(map, start, goal, budget);
  if (!found) {
    out.exists = true;  // reachable, as checked above
    out.over_budget = true;
    return out;
  }
  // The exact segment test has the last word over the search's rounding: a path it refuses (none
  // seen in the tests) goes to the visibility graph's search instead.
  if (found->exists && map.path_free(found->path)) {
    found->corners = out.corners;
    found->method = out.method;
    return *std::move(found);
  }
  OptimalPath fallback = visibility_graph_path(map, start, goal, budget);
  fallback.corners = out.corners;
  return fallback;
}

}  // namespace cganrrt::planner
