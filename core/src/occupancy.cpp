#include "cganrrt/core/occupancy.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "cganrrt/core/error.hpp"

namespace cganrrt::core {

OccupancyGrid::OccupancyGrid(int width, int height) : width_(width), height_(height) {
  CGANRRT_CHECK(width > 0 && height > 0,
                "map size must be positive, got " << width << "x" << height);
  stride_ = static_cast<std::size_t>(width) + 2;
  padded_.assign(stride_ * (static_cast<std::size_t>(height) + 2), 1);
  for (int y = 0; y < height; ++y) {
    std::fill_n(padded_.begin() + static_cast<std::ptrdiff_t>(padded_index(0, y)), width, 0);
  }
}

OccupancyGrid::OccupancyGrid(const Grid<std::uint8_t>& occupied)
    : OccupancyGrid(occupied.width(), occupied.height()) {
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) padded_[padded_index(x, y)] = occupied(x, y) ? 1 : 0;
  }
  update_clearance();
}

void OccupancyGrid::set_occupied(int x, int y, bool value) {
  CGANRRT_CHECK(
      x >= 0 && y >= 0 && x < width_ && y < height_,
      "cell (" << x << ", " << y << ") is outside the " << width_ << "x" << height_ << " map");
  padded_[padded_index(x, y)] = value ? 1 : 0;
  clearance_.clear();
}

void OccupancyGrid::fill_rect(int x0, int y0, int x1, int y1, bool value) {
  clearance_.clear();
  x0 = std::max(x0, 0);
  y0 = std::max(y0, 0);
  x1 = std::min(x1, width_);
  y1 = std::min(y1, height_);
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) padded_[padded_index(x, y)] = value ? 1 : 0;
  }
}

void OccupancyGrid::update_clearance() {
  // Two-pass chamfer transform with unit weights on all 8 neighbours: exact Chebyshev distance.
  const std::size_t w = stride_;
  const std::size_t h = static_cast<std::size_t>(height_) + 2;
  clearance_.assign(w * h, 0);
  for (std::size_t i = 0; i < w * h; ++i) clearance_[i] = padded_[i] ? 0 : 255;
  const auto relax = [&](std::size_t i, std::size_t j) {
    const int via = clearance_[j] + 1;
    if (via < clearance_[i]) clearance_[i] = static_cast<std::uint8_t>(via);
  };
  for (std::size_t y = 1; y + 1 < h; ++y) {
    for (std::size_t x = 1; x + 1 < w; ++x) {
      const std::size_t i = y * w + x;
      relax(i, i - w - 1);
      relax(i, i - w);
      relax(i, i - w + 1);
      relax(i, i - 1);
    }
  }
  for (std::size_t y = h - 2; y >= 1; --y) {
    for (std::size_t x = w - 2; x >= 1; --x) {
      const std::size_t i = y * w + x;
      relax(i, i + w + 1);
      relax(i, i + w);
      relax(i, i + w - 1);
      relax(i, i + 1);
    }
  }
}

namespace {
bool in_closed_box(Point2 p, int w, int h) {
  // Written so that NaN fails.
  return p.x >= 0.0 && p.y >= 0.0 && p.x <= w && p.y <= h;
}
}  // namespace

bool OccupancyGrid::point_free(Point2 p) const {
  if (!in_closed_box(p, width_, height_)) return false;
  const double fx = std::floor(p.x);
  const double fy = std::floor(p.y);
  const int ix = static_cast<int>(fx);
  const int iy = static_cast<int>(fy);
  const bool on_x = fx == p.x;
  const bool on_y = fy == p.y;
  if (on_x && on_y) return !vertex_blocked(ix, iy);
  if (on_x) return !(occupied(ix - 1, iy) && occupied(ix, iy));
  if (on_y) return !(occupied(ix, iy - 1) && occupied(ix, iy));
  return !occupied(ix, iy);
}

// A segment along one axis: `fixed` is its x (vertical) or y (horizontal), [lo, hi] its extent.
bool OccupancyGrid::axis_segment_free(double fixed, double lo, double hi, bool vertical) const {
  // u runs across the segment, v along it.
  const auto occ = [&](int u, int v) { return vertical ? occupied(u, v) : occupied(v, u); };
  const double fu = std::floor(fixed);
  const int u = static_cast<int>(fu);
  const bool on_line = fu == fixed;
  const int first = static_cast<int>(std::floor(lo));
  const int last = static_cast<int>(std::ceil(hi)) - 1;
  for (int v = first; v <= last; ++v) {
    if (on_line ? (occ(u - 1, v) && occ(u, v)) : occ(u, v)) return false;
  }
  if (on_line) {
    const int v_end = static_cast<int>(std::floor(hi));
    for (int v = static_cast<int>(std::ceil(lo)); v <= v_end; ++v) {
      if (vertical ? vertex_blocked(u, v) : vertex_blocked(v, u)) return false;
    }
  }
  return true;
}

bool OccupancyGrid::segment_free(Point2 a, Point2 b) const {
  if (!in_closed_box(a, width_, height_) || !in_closed_box(b, width_, height_)) return false;
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  if (!clearance_.empty()) {
    // Every point of a's cell is at least clearance - 1 away from every obstacle cell.
    const int cx = std::min(static_cast<int>(a.x), width_ - 1);
    const int cy = std::min(static_cast<int>(a.y), height_ - 1);
    const double room = clearance_[padded_index(cx, cy)] - 1.0;
    if (dx * dx + dy * dy < room * room && room > 0) return true;
  }
  if (dx == 0.0 && dy == 0.0) return point_free(a);
  if (dx == 0.0) return axis_segment_free(a.x, std::min(a.y, b.y), std::max(a.y, b.y), true);
  if (dy == 0.0) return axis_segment_free(a.y, std::min(a.x, b.x), std::max(a.x, b.x), false);

  // Grid traversal (Amanatides & Woo) over the cells the open segment passes through. Which line
  // comes first is decided by cross-multiplication, exact for integer and short dyadic
  // coordinates, so a segment through a lattice vertex is recognised as such.
  const int sx = dx > 0 ? 1 : -1;
  const int sy = dy > 0 ? 1 : -1;
  int ix = dx > 0 ? static_cast<int>(std::floor(a.x)) : static_cast<int>(std::ceil(a.x)) - 1;
  int iy = dy > 0 ? static_cast<int>(std::floor(a.y)) : static_cast<int>(std::ceil(a.y)) - 1;
  int nx = dx > 0 ? ix + 1 : ix;  // next vertical line crossed
  int ny = dy > 0 ? iy + 1 : iy;  // next horizontal line crossed
  const double adx = std::abs(dx);
  const double ady = std::abs(dy);
  if (std::floor(a.x) == a.x && std::floor(a.y) == a.y &&
      vertex_blocked(static_cast<int>(a.x), static_cast<int>(a.y))) {
    return false;
  }
  for (;;) {
    if (occupied(ix, iy)) return false;
    const double ex = std::abs(nx - a.x);
    const double ey = std::abs(ny - a.y);
    const double lx = ex * ady;  // proportional to the parameter t of the next x crossing
    const double ly = ey * adx;
    if (lx < ly) {
      if (ex >= adx) return true;
      ix += sx;
      nx += sx;
    } else if (ly < lx) {
      if (ey >= ady) return true;
      iy += sy;
      ny += sy;
    } else {
      if (ex > adx) return true;
      if (vertex_blocked(nx, ny)) return false;
      if (ex == adx) return true;
      ix += sx;
      nx += sx;
      iy += sy;
      ny += sy;
    }
  }
}

bool OccupancyGrid::path_free(const Path& path) const {
  if (path.size() == 1) return point_free(path.front());
  for (std::size_t i = 1; i < path.size(); ++i) {
    if (!segment_free(path[i - 1], path[i])) return false;
  }
  return !path.empty();
}

std::size_t OccupancyGrid::free_cell_count() const {
  std::size_t n = 0;
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) n += occupied(x, y) ? 0 : 1;
  }
  return n;
}

Grid<std::uint8_t> OccupancyGrid::to_grid() const {
  Grid<std::uint8_t> g(width_, height_);
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) g(x, y) = occupied(x, y) ? 1 : 0;
  }
  return g;
}

void check_point_on_map(const OccupancyGrid& map, Point2 p, const std::string& what,
                        const std::string& map_name) {
  std::ostringstream where;
  where << what << " " << p.x << "," << p.y;
  if (!(p.x >= 0 && p.y >= 0 && p.x < map.width() && p.y < map.height())) {
    throw InputError(where.str() + " is outside the " + std::to_string(map.width()) + "x" +
                     std::to_string(map.height()) + " map " + map_name +
                     " (x is the column, y the row, both from 0)");
  }
  if (!map.point_free(p)) {
    throw InputError(where.str() + " lies inside an obstacle of " + map_name +
                     "; pick a point in free (light) space");
  }
}

}  // namespace cganrrt::core
