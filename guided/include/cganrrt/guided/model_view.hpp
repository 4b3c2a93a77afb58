#pragma once

#include <array>
#include <string_view>
#include <utility>

#include "cganrrt/core/geometry.hpp"
#include "cganrrt/core/grid.hpp"
#include "cganrrt/core/occupancy.hpp"

namespace cganrrt::guided {

// How a map of any size becomes the model's square input and how the model's output comes back.
//
// The map (W x H) is centred in a square of side L = max(W, H); the margin is obstacle (pad_x
// map pixels on the left, L - W - pad_x on the right; likewise pad_y on top and bottom). View
// pixel (u, v) of the model's size x size input covers the square's box
// [u s, (u + 1) s) x [v s, (v + 1) s) with s = L / size map pixels: s > 1 reduces the map, s < 1
// scales it up, s = 1 (a map of the model's size) is the identity.
struct ModelView {
  int size = 0;        // the model's side, in view pixels
  double scale = 1.0;  // map pixels per view pixel (s)
  int pad_x = 0;       // map pixels of obstacle margin left of the map
  int pad_y = 0;       // ... and above it
  int map_width = 0;
  int map_height = 0;

  core::Point2 to_view(core::Point2 p) const {
    return {(p.x + pad_x) / scale, (p.y + pad_y) / scale};
  }
  bool identity() const { return scale == 1.0 && pad_x == 0 && pad_y == 0; }
};
ModelView fit_view(int map_width, int map_height, int size);

// What the generator sees of a map larger than its input (docs/lab/experiments.md):
//   kReduced: one pass on the map reduced to the model's size (fit_view with the model's size);
//   kNative:  one fully convolutional pass at the map's own resolution, the square padded up to a
//             multiple of the model's size (the cost grows with the map's area);
//   kTiled:   that padded square cut into tiles of the model's size, one pass per tile, each tile
//             seeing only the part of the discs that falls in it.
// Maps no larger than the model are fitted to it in every mode.
enum class ViewMode { kReduced, kNative, kTiled };
constexpr std::array<std::pair<ViewMode, std::string_view>, 3> enum_names(ViewMode) {
  return {{{ViewMode::kReduced, "reduced"},
           {ViewMode::kNative, "native"},
           {ViewMode::kTiled, "tiled"}}};
}
// The view of a map for `mode` and a model of side `model_size`: fit_view(.., model_size) when
// reduced or when the map is no larger than the model; else the map at scale 1, centred in the
// smallest square of whole model-sized tiles that holds it.
ModelView fit_view(int map_width, int map_height, int model_size, ViewMode mode);

// How the map pixels under one view pixel decide whether it is an obstacle (s > 1; for s <= 1
// each view pixel takes the one map pixel under its centre).
//   kAny:      any map pixel the view pixel's box touches is an obstacle (walls never vanish;
//              doors narrower than about 2 s may close)
//   kMajority: at least half of the map pixels whose centres lie in the box are obstacles
//   kFree:     all of them are (free space never vanishes; walls thinner than s may)
enum class Reduction { kAny, kMajority, kFree };
constexpr std::array<std::pair<Reduction, std::string_view>, 3> enum_names(Reduction) {
  return {
      {{Reduction::kAny, "any"}, {Reduction::kMajority, "majority"}, {Reduction::kFree, "free"}}};
}

// The view of `map` the model sees (size x size; the margin is obstacle).
core::OccupancyGrid reduce_map(const core::OccupancyGrid& map, const ModelView& view,
                               Reduction reduction);

// A weight over the view taken back to the map: each map pixel takes the view pixel under its
// centre, and real obstacles get 0.
core::Grid<float> weight_to_map(const core::Grid<float>& view_weight, const ModelView& view,
                                const core::OccupancyGrid& map);

}  // namespace cganrrt::guided
