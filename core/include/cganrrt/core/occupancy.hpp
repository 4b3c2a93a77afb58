#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "cganrrt/core/geometry.hpp"
#include "cganrrt/core/grid.hpp"

namespace cganrrt::core {

// Binary occupancy map in pixel coordinates. Pixel (x, y) is the closed unit square
// [x, x+1] x [y, y+1]; the map is the square [0, W) x [0, H).
//
// Collision semantics (shared by the planners, the optimum oracle and the OMPL benchmark):
// the obstacle set is the union of the occupied pixel squares and everything outside the map.
// A point or segment is free when it does not touch the interior of that set. A lattice vertex
// where two obstacle squares (or an obstacle square and the outside) touch diagonally counts as
// interior, so no path slips between diagonal neighbours. Running along an obstacle edge whose
// other side is free is allowed.
class OccupancyGrid {
 public:
  OccupancyGrid() = default;
  // An all-free map.
  OccupancyGrid(int width, int height);
  // From a grid of cells where non-zero means occupied.
  explicit OccupancyGrid(const Grid<std::uint8_t>& occupied);

  int width() const { return width_; }
  int height() const { return height_; }
  bool empty() const { return width_ == 0; }

  // Cells outside the map report occupied (any distance out: the padding is one cell wide).
  bool occupied(int x, int y) const {
    if (x < -1 || y < -1 || x > width_ || y > height_) return true;
    return padded_[padded_index(x, y)] != 0;
  }
  // Editing a map switches off the clearance fast path until update_clearance() is called.
  void set_occupied(int x, int y, bool value);
  // Fills the cells of the axis-aligned rectangle [x0, x1) x [y0, y1), clipped to the map.
  void fill_rect(int x0, int y0, int x1, int y1, bool value);
  // Computes, per cell, the Chebyshev distance in cells to the nearest obstacle cell (the outside
  // counts). segment_free then accepts a segment at once when it is shorter than the clearance
  // around its start, and walks the grid otherwise: the answer is the same, only faster. The
  // loaders and map generators call this when they are done; call it after editing a map.
  void update_clearance();
  bool has_clearance() const { return !clearance_.empty(); }

  // True where the lattice vertex (vx, vy) is inside the obstacle set: all four cells around it
  // are obstacles, or exactly two that touch only diagonally (see above).
  bool vertex_blocked(int vx, int vy) const {
    const bool nw = occupied(vx - 1, vy - 1);
    const bool ne = occupied(vx, vy - 1);
    const bool sw = occupied(vx - 1, vy);
    const bool se = occupied(vx, vy);
    return (nw && se && ne == sw) || (ne && sw && nw == se);
  }

  bool point_free(Point2 p) const;
  // Exact test of the closed segment [a, b] against the obstacle set.
  bool segment_free(Point2 a, Point2 b) const;
  bool path_free(const Path& path) const;

  std::size_t free_cell_count() const;
  // Occupancy as a plain grid (1 = occupied), without the border.
  Grid<std::uint8_t> to_grid() const;

 private:
  std::size_t padded_index(int x, int y) const {
    return static_cast<std::size_t>(y + 1) * stride_ + static_cast<std::size_t>(x + 1);
  }
  bool axis_segment_free(double fixed, double lo, double hi, bool vertical) const;

  int width_ = 0;
  int height_ = 0;
  std::size_t stride_ = 0;
  // (W + 2) x (H + 2) cells; the one-cell border is permanently occupied.
  std::vector<std::uint8_t> padded_;
  // Same layout; empty while the map is being edited.
  std::vector<std::uint8_t> clearance_;
};

// InputError unless p lies on the map and in free space; `what` names the point ("--start") and
// `map_name` the map in the message.
void check_point_on_map(const OccupancyGrid& map, Point2 p, const std::string& what,
                        const std::string& map_name);

}  // namespace cganrrt::core
