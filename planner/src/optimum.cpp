#include "cganrrt/planner/optimum.hpp"

#include <algorithm>
#include <cstdint>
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

constexpr std::uint32_t kNone = 0xffffffffu;

}  // namespace

OptimalPath shortest_path(const core::OccupancyGrid& map, core::Point2 start, core::Point2 goal) {
  OptimalPath out;
  if (!map.point_free(start) || !map.point_free(goal)) return out;
  if (start == goal) {
    out.exists = true;
    out.path = {start, goal};
    out.length = 0.0;
    return out;
  }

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

}  // namespace cganrrt::planner
