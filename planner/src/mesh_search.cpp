#include "mesh_search.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>
#include <unordered_map>
#include <utility>
#include <vector>

namespace cganrrt::planner::detail {
namespace {

using core::Point2;

// Orientation tests within this are collinear. Lattice vertices, start and goal are exact in
// doubles (and so are their orientations); only the points where a ray crosses an edge are not.
constexpr double kEps = 1e-9;

double orient(Point2 a, Point2 b, Point2 c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// One convex cell of the mesh: the free pixels [x0, x1) x [y0, y1), a rectangle whose top and
// bottom sides are split where its neighbours above and below begin and end (its left and right
// sides always border obstacles: each row of it is a maximal run of free pixels). Its vertices run
// so that the inside is where orient(v[i], v[i + 1], q) > 0; edge i (v[i] to v[i + 1]) borders
// polygon nb[i] (-1: an obstacle or the map's edge), along that polygon's edge twin[i].
struct Polygon {
  int x0 = 0;
  int y0 = 0;
  int x1 = 0;
  int y1 = 0;
  std::vector<Point2> v;
  std::vector<int> nb;
  std::vector<int> twin;
  int exits = 0;  // edges with a neighbour
  bool contains(Point2 p) const { return p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1; }
};

// The free space as rectangles: each row's maximal runs of free pixels, a run merged into the
// rectangle above it when that rectangle's last row has the same span. Every vertex of the mesh
// then touches an obstacle, and a vertex where two obstacles touch diagonally joins no two
// polygons by an edge, so no path slips between them (core::OccupancyGrid's collision rules).
std::vector<Polygon> build_mesh(const core::OccupancyGrid& map) {
  const int w = map.width();
  const int h = map.height();
  std::vector<Polygon> polys;
  std::vector<std::pair<int, int>> prev_runs;
  std::vector<int> prev_ids;
  std::vector<std::vector<int>> ending(static_cast<std::size_t>(h) + 1);  // by bottom line
  for (int y = 0; y < h; ++y) {
    std::vector<std::pair<int, int>> runs;
    std::vector<int> ids;
    for (int x = 0; x < w;) {
      if (map.occupied(x, y)) {
        ++x;
        continue;
      }
      int end = x;
      while (end < w && !map.occupied(end, y)) ++end;
      runs.emplace_back(x, end);
      x = end;
    }
    std::size_t p = 0;
    for (const auto& run : runs) {
      while (p < prev_runs.size() && prev_runs[p].first < run.first) ++p;
      int id = 0;
      if (p < prev_runs.size() && prev_runs[p] == run) {
        id = prev_ids[p];
        polys[static_cast<std::size_t>(id)].y1 = y + 1;
      } else {
        id = static_cast<int>(polys.size());
        Polygon poly;
        poly.x0 = run.first;
        poly.x1 = run.second;
        poly.y0 = y;
        poly.y1 = y + 1;
        polys.push_back(std::move(poly));
      }
      ids.push_back(id);
    }
    prev_runs = std::move(runs);
    prev_ids = std::move(ids);
  }
  std::vector<std::vector<int>> starting(static_cast<std::size_t>(h) + 1);  // by top line
  for (std::size_t i = 0; i < polys.size(); ++i) {
    starting[static_cast<std::size_t>(polys[i].y0)].push_back(static_cast<int>(i));
    ending[static_cast<std::size_t>(polys[i].y1)].push_back(static_cast<int>(i));
  }
  const auto by_x0 = [&](int a, int b) {
    return polys[static_cast<std::size_t>(a)].x0 < polys[static_cast<std::size_t>(b)].x0;
  };
  for (auto& line : ending) std::sort(line.begin(), line.end(), by_x0);
  for (auto& line : starting) std::sort(line.begin(), line.end(), by_x0);
  // The polygons on a line that overlap [x0, x1] by more than a point, left to right.
  const auto overlapping = [&](const std::vector<int>& line, int x0, int x1) {
    std::vector<int> out;
    auto it = std::partition_point(line.begin(), line.end(), [&](int q) {
      return polys[static_cast<std::size_t>(q)].x1 <= x0;
    });
    for (; it != line.end() && polys[static_cast<std::size_t>(*it)].x0 < x1; ++it) {
      out.push_back(*it);
    }
    return out;
  };
  for (std::size_t i = 0; i < polys.size(); ++i) {
    Polygon& p = polys[i];
    const std::vector<int> above = overlapping(ending[static_cast<std::size_t>(p.y0)], p.x0, p.x1);
    const std::vector<int> below =
        overlapping(starting[static_cast<std::size_t>(p.y1)], p.x0, p.x1);
    const auto add = [&p](int x, int y, int nb) {
      p.v.push_back({static_cast<double>(x), static_cast<double>(y)});
      p.nb.push_back(nb);
    };
    int cur = p.x0;  // the top side, left to right
    for (const int q : above) {
      const int lo = std::max(polys[static_cast<std::size_t>(q)].x0, p.x0);
      if (lo > cur) add(cur, p.y0, -1);
      add(std::max(lo, cur), p.y0, q);
      cur = std::min(polys[static_cast<std::size_t>(q)].x1, p.x1);
    }
    if (cur < p.x1) add(cur, p.y0, -1);
    add(p.x1, p.y0, -1);  // the right side
    cur = p.x1;           // the bottom side, right to left
    for (auto it = below.rbegin(); it != below.rend(); ++it) {
      const int hi = std::min(polys[static_cast<std::size_t>(*it)].x1, p.x1);
      if (hi < cur) add(cur, p.y1, -1);
      add(std::min(hi, cur), p.y1, *it);
      cur = std::max(polys[static_cast<std::size_t>(*it)].x0, p.x0);
    }
    if (cur > p.x0) add(cur, p.y1, -1);
    add(p.x0, p.y1, -1);  // the left side
  }
  for (std::size_t i = 0; i < polys.size(); ++i) {
    Polygon& p = polys[i];
    p.twin.assign(p.nb.size(), -1);
    for (std::size_t e = 0; e < p.nb.size(); ++e) {
      if (p.nb[e] < 0) continue;
      const Polygon& q = polys[static_cast<std::size_t>(p.nb[e])];
      const auto back = std::find(q.nb.begin(), q.nb.end(), static_cast<int>(i));
      p.twin[e] = static_cast<int>(back - q.nb.begin());
      ++p.exits;
    }
  }
  return polys;
}

// A turning point of a path being searched: the start or a mesh vertex (vid its lattice index).
struct Root {
  Point2 p;
  std::int64_t vid = -1;  // -1: the start, -2: the goal
  int parent = -1;
};

// A search node: the points [a, b] of edge `edge` of polygon `poly`, seen from root `root` on the
// far side of that edge, with a nearer the edge's first vertex. poly < 0: the goal, reached.
struct Node {
  double f = 0.0;
  double g = 0.0;
  int root = -1;
  int poly = -1;
  int edge = -1;
  Point2 a;
  Point2 b;
};

static_assert(sizeof(Node) <= kOptimumOpenEntryBytes);

struct Later {
  bool operator()(const Node& x, const Node& y) const {
    return x.f > y.f || (x.f == y.f && x.g < y.g);
  }
};

// The length of the shortest path from r through a point of [a, b] to t: t reflected to the far
// side of the interval when it lies on r's side, then the straight line when it passes through the
// interval, else the way round its nearer end. A lower bound on any path through the interval.
double heuristic(Point2 r, Point2 a, Point2 b, Point2 t) {
  const double sr = orient(a, b, r);
  const double st = orient(a, b, t);
  if (a == b || std::abs(sr) <= kEps) {
    return std::min(core::distance(r, a) + core::distance(a, t),
                    core::distance(r, b) + core::distance(b, t));
  }
  Point2 tt = t;
  if ((sr > 0) == (st > 0) && std::abs(st) > kEps) {
    const Point2 d = b - a;
    const double s = ((t.x - a.x) * d.x + (t.y - a.y) * d.y) / (d.x * d.x + d.y * d.y);
    const Point2 foot = a + s * d;
    tt = 2.0 * foot - t;
  }
  // r lies outside across [a, b]; the wedge from r through a and b, as the search's cones.
  const double sa = orient(r, a, tt) * (sr < 0 ? 1 : -1);
  const double sb = orient(r, b, tt) * (sr < 0 ? 1 : -1);
  if (sa <= 0 && sb >= 0) return core::distance(r, tt);
  return std::min(core::distance(r, a) + core::distance(a, tt),
                  core::distance(r, b) + core::distance(b, tt));
}

class MeshSearch {
 public:
  MeshSearch(const core::OccupancyGrid& map, Point2 start, Point2 goal)
      : polys_(build_mesh(map)), stride_(map.width() + 1), goal_(goal) {
    roots_.push_back({start, -1, -1});
  }

  std::optional<OptimalPath> run(const OptimumBudget& budget) {
    const Point2 start = roots_[0].p;
    const auto t0 = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < polys_.size(); ++i) {
      const Polygon& p = polys_[i];
      if (!p.contains(start)) continue;
      if (p.contains(goal_)) return finish(push_goal_path(0));
      for (std::size_t e = 0; e < p.v.size(); ++e) {
        if (p.nb[e] < 0) continue;
        const Point2 u = p.v[e];
        const Point2 w = p.v[(e + 1) % p.v.size()];
        // A start on this edge lies in the neighbour as well: it is searched from there.
        if (orient(u, w, start) == 0.0 && std::min(u.x, w.x) <= start.x &&
            start.x <= std::max(u.x, w.x) && std::min(u.y, w.y) <= start.y &&
            start.y <= std::max(u.y, w.y)) {
          continue;
        }
        push(0, 0.0, p.nb[e], p.twin[e], u, w);
      }
    }
    while (!open_.empty()) {
      if (open_.size() > budget.max_open) return std::nullopt;
      if ((expanded_ & 255u) == 0 &&
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() >
              budget.seconds) {
        return std::nullopt;
      }
      const Node n = open_.top();
      open_.pop();
      if (n.poly < 0) return finish(n.root);
      const Root& root = roots_[static_cast<std::size_t>(n.root)];
      if (root.vid >= 0 && n.g > best_[root.vid] + kEps) continue;  // reached better since
      ++expanded_;
      expand(n);
    }
    return OptimalPath{};  // the mesh found no way: the caller's exact check decides
  }

 private:
  std::int64_t vid(Point2 p) const {
    return static_cast<std::int64_t>(p.y) * stride_ + static_cast<std::int64_t>(p.x);
  }

  // A root at mesh vertex p reached with g, or -1 when p was reached before with less.
  int new_root(int parent, Point2 p, double g) {
    const std::int64_t id = vid(p);
    const auto [it, fresh] = best_.try_emplace(id, g);
    if (!fresh) {
      if (g > it->second + kEps) return -1;
      it->second = std::min(it->second, g);
    }
    roots_.push_back({p, id, parent});
    return static_cast<int>(roots_.size()) - 1;
  }

  // The node for the points p0 (nearer u) to p1 (nearer w) of an edge from u to w, entering
  // polygon q across its edge `edge` (which runs from w to u).
  void push(int root, double g, int q, int edge, Point2 p0, Point2 p1) {
    const Polygon& poly = polys_[static_cast<std::size_t>(q)];
    if (poly.exits == 1 && !poly.contains(goal_)) return;  // a dead end
    Node n;
    n.g = g;
    n.root = root;
    n.poly = q;
    n.edge = edge;
    n.a = p1;
    n.b = p0;
    n.f = g + heuristic(roots_[static_cast<std::size_t>(root)].p, n.a, n.b, goal_);
    open_.push(n);
  }

  int push_goal_path(int root) {
    roots_.push_back({goal_, -2, root});
    return static_cast<int>(roots_.size()) - 1;
  }

  void push_goal(int root, double g) {
    Node n;
    n.f = n.g = g;
    n.root = push_goal_path(root);
    open_.push(n);
  }

  void expand(const Node& n) {
    const Polygon& p = polys_[static_cast<std::size_t>(n.poly)];
    const int sz = static_cast<int>(p.v.size());
    const Point2 A = p.v[static_cast<std::size_t>(n.edge)];
    const Point2 B = p.v[static_cast<std::size_t>((n.edge + 1) % sz)];
    int root = n.root;
    Point2 r = roots_[static_cast<std::size_t>(root)].p;
    double g = n.g;
    const Point2 a = n.a;
    const Point2 b = n.b;
    // Seen along the edge's own line, or through a single point: nothing of the polygon is
    // visible past the interval but from its vertices, so the path turns at the one nearer the
    // root (straight on: no longer), from which the whole polygon is visible.
    bool whole = false;
    if (orient(A, B, r) > -kEps || a == b) {
      if (r != a && r != b) {
        const Point2 near = core::squared_distance(r, a) <= core::squared_distance(r, b) ? a : b;
        if (near != A && near != B) return;
        g += core::distance(r, near);
        root = new_root(root, near, g);
        if (root < 0) return;
        r = near;
      }
      whole = true;
      const std::uint64_t key =
          static_cast<std::uint64_t>(roots_[static_cast<std::size_t>(root)].vid + 2) *
              polys_.size() +
          static_cast<std::uint64_t>(n.poly);
      const auto [it, fresh] = swept_.try_emplace(key, g);
      if (!fresh) {
        if (g >= it->second - kEps) return;
        it->second = g;
      }
    }
    // Turning at the interval's ends, when they are the edge's vertices, reaches the rest.
    int turn_a = -2;
    int turn_b = -2;
    const double g_a = g + core::distance(r, A);
    const double g_b = g + core::distance(r, B);
    const auto at_a = [&] {
      if (turn_a == -2) turn_a = a == A ? new_root(root, A, g_a) : -1;
      return turn_a;
    };
    const auto at_b = [&] {
      if (turn_b == -2) turn_b = b == B ? new_root(root, B, g_b) : -1;
      return turn_b;
    };
    if (p.contains(goal_)) {
      const double sb = orient(r, b, goal_);
      const double sa = orient(r, a, goal_);
      if (whole || (sb > -kEps && sa < kEps)) {
        push_goal(root, g + core::distance(r, goal_));
      } else if (sb <= -kEps && at_b() >= 0) {
        push_goal(turn_b, g_b + core::distance(B, goal_));
      } else if (sa >= kEps && at_a() >= 0) {
        push_goal(turn_a, g_a + core::distance(A, goal_));
      }
    }
    for (int step = 1; step < sz; ++step) {
      const int j = (n.edge + step) % sz;
      const int q = p.nb[static_cast<std::size_t>(j)];
      if (q < 0) continue;
      const int twin = p.twin[static_cast<std::size_t>(j)];
      const Point2 u = p.v[static_cast<std::size_t>(j)];
      const Point2 w = p.v[static_cast<std::size_t>((j + 1) % sz)];
      if (whole) {
        push(root, g, q, twin, u, w);
        continue;
      }
      // Along the far side, from B round to A: the part right of the ray through b (which only a
      // turn at B sees), the part inside the cone, the part left of the ray through a.
      const double bu = orient(r, b, u);
      const double bw = orient(r, b, w);
      const double au = orient(r, a, u);
      const double aw = orient(r, a, w);
      const auto snap = [](double s) { return s < 1e-12 ? 0.0 : s > 1 - 1e-12 ? 1.0 : s; };
      const double s_b = bu >= -kEps && bw >= -kEps ? 0.0
                         : bu < -kEps && bw < -kEps ? 1.0
                                                    : snap(std::clamp(bu / (bu - bw), 0.0, 1.0));
      const double s_a = au <= kEps && aw <= kEps ? 1.0
                         : au > kEps && aw > kEps ? 0.0
                                                  : snap(std::clamp(au / (au - aw), 0.0, 1.0));
      const auto point = [&](double s) { return s <= 0 ? u : s >= 1 ? w : u + s * (w - u); };
      if (s_b > 0 && at_b() >= 0) push(turn_b, g_b, q, twin, u, point(s_b));
      // A cone that touches the edge at one of its vertices only still passes it on there.
      const bool touches = s_a == s_b && ((s_a == 0.0 && bu > -kEps && au < kEps) ||
                                          (s_a == 1.0 && bw > -kEps && aw < kEps));
      if (s_a > s_b || touches) push(root, g, q, twin, point(s_b), point(s_a));
      const double s_out = std::max(s_a, s_b);
      if (s_out < 1 && at_a() >= 0) push(turn_a, g_a, q, twin, point(s_out), w);
    }
  }

  std::optional<OptimalPath> finish(int goal_root) {
    OptimalPath out;
    out.exists = true;
    for (int i = goal_root; i >= 0; i = roots_[static_cast<std::size_t>(i)].parent) {
      const Point2 p = roots_[static_cast<std::size_t>(i)].p;
      if (out.path.empty() || out.path.back() != p) out.path.push_back(p);
    }
    std::reverse(out.path.begin(), out.path.end());
    // Straight-on turns (a root reached along a line) are no bends.
    core::Path taut;
    for (const Point2 p : out.path) {
      while (taut.size() >= 2) {
        const Point2 x = taut[taut.size() - 2];
        const Point2 y = taut.back();
        if (orient(x, y, p) != 0.0 || (y.x - x.x) * (p.x - y.x) + (y.y - x.y) * (p.y - y.y) < 0) {
          break;
        }
        taut.pop_back();
      }
      taut.push_back(p);
    }
    if (taut.size() == 1) taut.push_back(taut.front());
    out.path = std::move(taut);
    out.length = core::path_length(out.path);
    out.expanded = expanded_;
    return out;
  }

  std::vector<Polygon> polys_;
  std::int64_t stride_;
  Point2 goal_;
  std::vector<Root> roots_;
  std::unordered_map<std::int64_t, double> best_;    // per mesh vertex: the least g as a root
  std::unordered_map<std::uint64_t, double> swept_;  // (root, polygon) seen whole: its g
  std::priority_queue<Node, std::vector<Node>, Later> open_;
  std::size_t expanded_ = 0;
};

}  // namespace

std::optional<OptimalPath> mesh_shortest_path(const core::OccupancyGrid& map, core::Point2 start,
                                              core::Point2 goal, const OptimumBudget& budget) {
  return MeshSearch(map, start, goal).run(budget);
}

}  // namespace cganrrt::planner::detail
