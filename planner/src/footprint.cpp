#include "cganrrt/planner/footprint.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <limits>
#include <utility>

#include "cganrrt/core/error.hpp"

namespace cganrrt::planner {
namespace {

constexpr float kFar = std::numeric_limits<float>::infinity();

// One pass of the squared distance transform (Felzenszwalb & Huttenlocher 2012): d[i] becomes
// min_j f[j] + (i - j)^2, the lower envelope of parabolas rooted at the finite f[j].
void transform_1d(const std::vector<double>& f, std::vector<double>& d, std::vector<int>& v,
                  std::vector<double>& z) {
  const int n = static_cast<int>(f.size());
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (!std::isfinite(f[q])) continue;
    for (;;) {
      if (k < 0) {
        v[++k] = q;
        z[k] = -std::numeric_limits<double>::infinity();
        break;
      }
      const int p = v[k];
      const double s = ((f[q] + double(q) * q) - (f[p] + double(p) * p)) / (2.0 * (q - p));
      if (s <= z[k]) {
        --k;
        continue;
      }
      v[++k] = q;
      z[k] = s;
      break;
    }
  }
  if (k < 0) {
    std::fill(d.begin(), d.end(), std::numeric_limits<double>::infinity());
    return;
  }
  z[k + 1] = std::numeric_limits<double>::infinity();
  int j = 0;
  for (int q = 0; q < n; ++q) {
    while (z[j + 1] < q) ++j;
    const double dq = q - v[j];
    d[q] = dq * dq + f[v[j]];
  }
}

// Distance from p to the closed square [x, x + 1] x [y, y + 1].
double square_distance(core::Point2 p, int x, int y) {
  const double dx = std::max({x - p.x, 0.0, p.x - (x + 1)});
  const double dy = std::max({y - p.y, 0.0, p.y - (y + 1)});
  return std::sqrt(dx * dx + dy * dy);
}

}  // namespace

ClearanceField::ClearanceField(const core::OccupancyGrid& map)
    : map_(map), width_(map.width()), height_(map.height()) {
  const int vw = width_ + 1;
  const int vh = height_ + 1;
  std::vector<double> grid(static_cast<std::size_t>(vw) * vh);
  for (int y = 0; y < vh; ++y) {
    for (int x = 0; x < vw; ++x) {
      const bool touches = map.occupied(x - 1, y - 1) || map.occupied(x, y - 1) ||
                           map.occupied(x - 1, y) || map.occupied(x, y);
      grid[static_cast<std::size_t>(y) * vw + x] =
          touches ? 0.0 : std::numeric_limits<double>::infinity();
    }
  }
  const int n = std::max(vw, vh);
  std::vector<double> f(n), d(n), z(n + 1);
  std::vector<int> v(n);
  // Columns, then rows.
  f.resize(vh);
  d.resize(vh);
  for (int x = 0; x < vw; ++x) {
    for (int y = 0; y < vh; ++y) f[y] = grid[static_cast<std::size_t>(y) * vw + x];
    transform_1d(f, d, v, z);
    for (int y = 0; y < vh; ++y) grid[static_cast<std::size_t>(y) * vw + x] = d[y];
  }
  f.resize(vw);
  d.resize(vw);
  for (int y = 0; y < vh; ++y) {
    std::copy_n(grid.begin() + static_cast<std::ptrdiff_t>(y) * vw, vw, f.begin());
    transform_1d(f, d, v, z);
    std::copy_n(d.begin(), vw, grid.begin() + static_cast<std::ptrdiff_t>(y) * vw);
  }
  vertex_distance_.resize(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) {
    vertex_distance_[i] = std::isfinite(grid[i]) ? static_cast<float>(std::sqrt(grid[i])) : kFar;
  }
}

double ClearanceField::at_vertex(int vx, int vy) const {
  vx = std::clamp(vx, 0, width_);
  vy = std::clamp(vy, 0, height_);
  return vertex_distance_[static_cast<std::size_t>(vy) * (width_ + 1) + vx];
}

double ClearanceField::lower_bound(core::Point2 p) const {
  if (!(p.x > 0 && p.y > 0 && p.x < width_ && p.y < height_)) return 0.0;
  const int cx = std::min(static_cast<int>(p.x), width_ - 1);
  const int cy = std::min(static_cast<int>(p.y), height_ - 1);
  double best = 0.0;
  for (int dy = 0; dy <= 1; ++dy) {
    for (int dx = 0; dx <= 1; ++dx) {
      const core::Point2 v{double(cx + dx), double(cy + dy)};
      // float storage: the vertex distances are exact to ~1e-7 relative; keep the bound safe.
      const double dv = at_vertex(cx + dx, cy + dy) * (1 - 1e-6);
      best = std::max(best, dv - core::distance(p, v));
    }
  }
  return best;
}

double ClearanceField::at(core::Point2 p) const {
  if (!(p.x > 0 && p.y > 0 && p.x < width_ && p.y < height_)) return 0.0;
  const int cx = std::min(static_cast<int>(p.x), width_ - 1);
  const int cy = std::min(static_cast<int>(p.y), height_ - 1);
  // An upper bound from the corners, attained by some obstacle point.
  double best = std::min({p.x, width_ - p.x, p.y, height_ - p.y});  // the outside
  for (int dy = 0; dy <= 1; ++dy) {
    for (int dx = 0; dx <= 1; ++dx) {
      const core::Point2 v{double(cx + dx), double(cy + dy)};
      best = std::min(best, at_vertex(cx + dx, cy + dy) * (1 + 1e-6) + core::distance(p, v));
    }
  }
  // Every obstacle square closer than `best` lies in this box of cells.
  const int x0 = std::max(0, static_cast<int>(std::floor(p.x - best)));
  const int x1 = std::min(width_ - 1, static_cast<int>(std::floor(p.x + best)));
  const int y0 = std::max(0, static_cast<int>(std::floor(p.y - best)));
  const int y1 = std::min(height_ - 1, static_cast<int>(std::floor(p.y + best)));
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      if (map_.occupied(x, y)) best = std::min(best, square_distance(p, x, y));
    }
  }
  return best;
}

std::shared_ptr<const ClearanceField> clearance_of(const core::OccupancyGrid& map,
                                                   std::shared_ptr<const ClearanceField> field) {
  if (field == nullptr) return std::make_shared<const ClearanceField>(map);
  CGANRRT_CHECK(&field->map() == &map, "the shared clearance field was built from another map");
  return field;
}

FootprintChecker::FootprintChecker(const core::OccupancyGrid& map, double robot_radius)
    : FootprintChecker(std::make_shared<const ClearanceField>(map), robot_radius) {}

FootprintChecker::FootprintChecker(std::shared_ptr<const ClearanceField> field, double robot_radius)
    : field_(std::move(field)), radius_(robot_radius) {
  CGANRRT_CHECK(field_ != nullptr, "FootprintChecker needs a clearance field");
  CGANRRT_CHECK(robot_radius >= 0 && std::isfinite(robot_radius),
                "robot_radius must be finite and >= 0, got " << robot_radius);
}

double FootprintChecker::margin(core::Point2 p) const {
  const double cheap = field_->lower_bound(p) - radius_;
  if (cheap >= kSkin) return cheap;
  return field_->at(p) - radius_;
}

bool FootprintChecker::point_free(core::Point2 p) const { return margin(p) >= kSkin; }

bool FootprintChecker::curve_free(const CarSteering& steering, const Pose2& from,
                                  const Curve& curve, double length) const {
  double s = 0.0;
  for (;;) {
    const Pose2 q = steering.pose_at(from, curve, s);
    const double m = margin(q.point());
    if (m < kSkin) return false;
    if (s >= length) return true;
    s = std::min(length, s + m);
  }
}

namespace {

constexpr double kHalfDiagonal = 0.70710678118654752;

// Whether some point of pixel (x, y)'s square may have a clearance above r: never false where one
// has. The clearance c is 1-Lipschitz, so c(p) <= min over the corners k of c(k) + |p - k| =: u(p)
// everywhere in the square. u is 1-Lipschitz too, so its maximum is at most its largest value on
// the 3 x 3 points half a pixel apart plus the farthest a point lies from them, 0.354 px.
bool may_hold_footprint(const ClearanceField& field, int x, int y, double r) {
  const std::array<double, 4> c{field.at_vertex(x, y), field.at_vertex(x + 1, y),
                                field.at_vertex(x, y + 1), field.at_vertex(x + 1, y + 1)};
  const double corner = std::max({c[0], c[1], c[2], c[3]});
  if (corner > r) return true;
  if (corner + kHalfDiagonal <= r) return false;
  double best = corner;
  for (const auto& [px, py] :
       {std::pair{0.5, 0.0}, {1.0, 0.5}, {0.5, 1.0}, {0.0, 0.5}, {0.5, 0.5}}) {
    double u = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 4; ++k) {
      u = std::min(u, c[k] + std::hypot(px - (k & 1), py - (k >> 1)));
    }
    best = std::max(best, u);
  }
  return best + kHalfDiagonal / 2 > r;
}

}  // namespace

FootprintCells footprint_cells(const ClearanceField& field, double robot_radius, int side) {
  CGANRRT_CHECK(side >= 1, "footprint_cells: side must be at least 1, got " << side);
  FootprintCells cells;
  cells.side = side;
  cells.width = (field.width() + side - 1) / side;
  cells.height = (field.height() + side - 1) / side;
  cells.open.assign(static_cast<std::size_t>(cells.width) * cells.height, 0);
  for (int y = 0; y < field.height(); ++y) {
    for (int x = 0; x < field.width(); ++x) {
      std::uint8_t& cell = cells.open[static_cast<std::size_t>(y / side) * cells.width + x / side];
      if (cell == 0 && may_hold_footprint(field, x, y, robot_radius)) cell = 1;
    }
  }
  return cells;
}

bool footprint_may_join(const FootprintCells& cells, core::Point2 a, core::Point2 b) {
  const auto cell_of = [&](core::Point2 p) {
    const int x = std::clamp(static_cast<int>(std::floor(p.x)) / cells.side, 0, cells.width - 1);
    const int y = std::clamp(static_cast<int>(std::floor(p.y)) / cells.side, 0, cells.height - 1);
    return std::pair{x, y};
  };
  const auto is_open = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < cells.width && y < cells.height &&
           cells.open[static_cast<std::size_t>(y) * cells.width + x] != 0;
  };
  const auto [ax, ay] = cell_of(a);
  const auto [bx, by] = cell_of(b);
  if (!is_open(ax, ay) || !is_open(bx, by)) return false;
  std::vector<std::uint8_t> seen(cells.open.size(), 0);
  std::deque<std::pair<int, int>> queue{{ax, ay}};
  seen[static_cast<std::size_t>(ay) * cells.width + ax] = 1;
  while (!queue.empty()) {
    const auto [x, y] = queue.front();
    queue.pop_front();
    if (x == bx && y == by) return true;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = x + dx;
        const int ny = y + dy;
        if ((dx == 0 && dy == 0) || !is_open(nx, ny)) continue;
        if (dx != 0 && dy != 0 && !is_open(nx, y) && !is_open(x, ny)) continue;
        std::uint8_t& s = seen[static_cast<std::size_t>(ny) * cells.width + nx];
        if (s != 0) continue;
        s = 1;
        queue.push_back({nx, ny});
      }
    }
  }
  return false;
}

}  // namespace cganrrt::planner
