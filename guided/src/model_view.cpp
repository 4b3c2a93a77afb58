#include "cganrrt/guided/model_view.hpp"

#include <algorithm>
#include <cmath>

#include "cganrrt/core/error.hpp"

namespace cganrrt::guided {

ModelView fit_view(int map_width, int map_height, int size) {
  CGANRRT_CHECK(map_width > 0 && map_height > 0 && size > 0,
                "fit_view: sizes must be positive, got " << map_width << "x" << map_height
                                                         << " into " << size);
  ModelView v;
  const int side = std::max(map_width, map_height);
  v.size = size;
  v.scale = static_cast<double>(side) / size;
  v.pad_x = (side - map_width) / 2;
  v.pad_y = (side - map_height) / 2;
  v.map_width = map_width;
  v.map_height = map_height;
  return v;
}

ModelView fit_view(int map_width, int map_height, int model_size, ViewMode mode) {
  const int side = std::max(map_width, map_height);
  if (mode == ViewMode::kReduced || side <= model_size) {
    return fit_view(map_width, map_height, model_size);
  }
  // The map at its own resolution (scale 1), centred in a square of whole tiles.
  const int tiles = (side + model_size - 1) / model_size;
  ModelView v;
  v.size = tiles * model_size;
  v.scale = 1.0;
  v.pad_x = (v.size - map_width) / 2;
  v.pad_y = (v.size - map_height) / 2;
  v.map_width = map_width;
  v.map_height = map_height;
  return v;
}

namespace {
// Map pixel range [lo, hi) covered by view pixels' boxes along one axis: the box [u s, (u+1) s)
// of the square, shifted by the padding.
struct Span {
  int lo;
  int hi;
};
Span touched(int u, double s, int pad) {
  const double a = u * s - pad;
  const double b = (u + 1) * s - pad;
  return {static_cast<int>(std::floor(a)), static_cast<int>(std::ceil(b))};
}
Span centred(int u, double s, int pad) {
  // Pixels whose centre x + 0.5 lies in [a, b).
  const double a = u * s - pad;
  const double b = (u + 1) * s - pad;
  return {static_cast<int>(std::ceil(a - 0.5)), static_cast<int>(std::ceil(b - 0.5))};
}
}  // namespace

namespace {
// Whether view pixel (u, v) is an obstacle (see Reduction).
bool view_occupied(const core::OccupancyGrid& map, const ModelView& view, Reduction reduction,
                   int u, int v) {
  const double s = view.scale;
  if (s <= 1.0) {  // the one map pixel under the view pixel's centre
    return map.occupied(static_cast<int>(std::floor((u + 0.5) * s - view.pad_x)),
                        static_cast<int>(std::floor((v + 0.5) * s - view.pad_y)));
  }
  if (reduction == Reduction::kAny) {
    const Span xs = touched(u, s, view.pad_x);
    const Span ys = touched(v, s, view.pad_y);
    for (int y = ys.lo; y < ys.hi; ++y) {
      for (int x = xs.lo; x < xs.hi; ++x) {
        if (map.occupied(x, y)) return true;
      }
    }
    return false;
  }
  const Span xs = centred(u, s, view.pad_x);
  const Span ys = centred(v, s, view.pad_y);
  int n = 0;
  int blocked = 0;
  for (int y = ys.lo; y < ys.hi; ++y) {
    for (int x = xs.lo; x < xs.hi; ++x) {
      ++n;
      blocked += map.occupied(x, y);  // the margin outside the map is obstacle
    }
  }
  return reduction == Reduction::kMajority ? n == 0 || 2 * blocked >= n : blocked == n;
}
}  // namespace

core::OccupancyGrid reduce_map(const core::OccupancyGrid& map, const ModelView& view,
                               Reduction reduction) {
  CGANRRT_CHECK(map.width() == view.map_width && map.height() == view.map_height,
                "reduce_map: the view was fitted to a " << view.map_width << "x" << view.map_height
                                                        << " map");
  core::OccupancyGrid out(view.size, view.size);
  for (int v = 0; v < view.size; ++v) {
    for (int u = 0; u < view.size; ++u)
      out.set_occupied(u, v, view_occupied(map, view, reduction, u, v));
  }
  out.update_clearance();
  return out;
}

core::Grid<float> weight_to_map(const core::Grid<float>& view_weight, const ModelView& view,
                                const core::OccupancyGrid& map) {
  CGANRRT_CHECK(view_weight.width() == view.size && view_weight.height() == view.size,
                "weight_to_map: expected a " << view.size << "x" << view.size << " weight");
  core::Grid<float> out(map.width(), map.height(), 0.0f);
  // The view column of each map column (and row), computed once.
  const auto lookup = [&](int n, int pad) {
    std::vector<int> index(static_cast<std::size_t>(n));
    for (int x = 0; x < n; ++x) {
      const int u = static_cast<int>(std::floor((x + 0.5 + pad) / view.scale));
      index[static_cast<std::size_t>(x)] = std::clamp(u, 0, view.size - 1);
    }
    return index;
  };
  const std::vector<int> us = lookup(map.width(), view.pad_x);
  const std::vector<int> vs = lookup(map.height(), view.pad_y);
  for (int y = 0; y < map.height(); ++y) {
    const int v = vs[static_cast<std::size_t>(y)];
    for (int x = 0; x < map.width(); ++x) {
      if (map.occupied(x, y)) continue;
      out(x, y) = view_weight(us[static_cast<std::size_t>(x)], v);
    }
  }
  return out;
}

}  // namespace cganrrt::guided
