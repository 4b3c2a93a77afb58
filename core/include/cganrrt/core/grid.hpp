#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "cganrrt/core/error.hpp"

namespace cganrrt::core {

// A dense row-major 2-D array: cell (x, y) is column x, row y.
template <class T>
class Grid {
 public:
  Grid() = default;
  Grid(int width, int height, T fill = T{}) : width_(width), height_(height) {
    CGANRRT_CHECK(width > 0 && height > 0,
                  "grid size must be positive, got " << width << "x" << height);
    cells_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), fill);
  }

  int width() const { return width_; }
  int height() const { return height_; }
  std::size_t size() const { return cells_.size(); }
  bool empty() const { return cells_.empty(); }
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }

  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(x);
  }
  T& operator()(int x, int y) { return cells_[index(x, y)]; }
  const T& operator()(int x, int y) const { return cells_[index(x, y)]; }

  T* data() { return cells_.data(); }
  const T* data() const { return cells_.data(); }
  const std::vector<T>& cells() const { return cells_; }
  std::vector<T>& cells() { return cells_; }

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<T> cells_;
};

// The grid scaled by `k` > 0 by nearest neighbour: size round(k W) x round(k H), cell (x, y) takes
// the cell under its centre, ((x + 0.5) / k, (y + 0.5) / k). An integer k replicates every cell
// k x k times.
template <class T>
Grid<T> resampled(const Grid<T>& grid, double k) {
  CGANRRT_CHECK(k > 0, "resampled: the factor must be positive, got " << k);
  const int w = std::max(1, static_cast<int>(std::lround(k * grid.width())));
  const int h = std::max(1, static_cast<int>(std::lround(k * grid.height())));
  Grid<T> out(w, h);
  std::vector<int> xs(static_cast<std::size_t>(w));
  for (int x = 0; x < w; ++x) {
    xs[static_cast<std::size_t>(x)] = std::min(grid.width() - 1, static_cast<int>((x + 0.5) / k));
  }
  for (int y = 0; y < h; ++y) {
    const int sy = std::min(grid.height() - 1, static_cast<int>((y + 0.5) / k));
    for (int x = 0; x < w; ++x) out(x, y) = grid(xs[static_cast<std::size_t>(x)], sy);
  }
  return out;
}

// The grid mirrored left-right (`x`) and/or upside down (`y`); its own inverse (as
// core::mirrored for images).
template <class T>
Grid<T> mirrored(const Grid<T>& grid, bool x, bool y) {
  Grid<T> out(grid.width(), grid.height());
  for (int r = 0; r < grid.height(); ++r) {
    for (int c = 0; c < grid.width(); ++c) {
      out(x ? grid.width() - 1 - c : c, y ? grid.height() - 1 - r : r) = grid(c, r);
    }
  }
  return out;
}

// The grid mirrored about its main diagonal (cell (x, y) moves to (y, x)); its own inverse.
template <class T>
Grid<T> transposed(const Grid<T>& grid) {
  Grid<T> out(grid.height(), grid.width());
  for (int r = 0; r < grid.height(); ++r) {
    for (int c = 0; c < grid.width(); ++c) out(r, c) = grid(c, r);
  }
  return out;
}

}  // namespace cganrrt::core
