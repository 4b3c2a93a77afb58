#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "cganrrt/core/grid.hpp"
#include "cganrrt/core/image.hpp"
#include "cganrrt/core/occupancy.hpp"
#include "cganrrt/guided/model_view.hpp"
#include "cganrrt/planner/tree_planner.hpp"

namespace cganrrt::guided {

// A sampling region for one problem, in the map's own pixels. The seam between whatever makes
// guidance (a generator, a classical corridor, a file, a test fixture) and the planner.
struct Region {
  core::Grid<float> weight;  // per map pixel, >= 0; 0 = never sampled; 0 on every obstacle
  // Start and goal discs of this radius (map pixels) count as inside the region: a generator
  // sees them drawn on its input and never paints them green.
  double disc_radius = 0.0;
  core::RgbImage output;          // a generator's image at the model's size; empty otherwise
  std::optional<ModelView> view;  // how the map was fitted to a model's input
  std::size_t bridge_px = 0;      // pixels added by connect_region
  // A car's heading-aware region: per map pixel, a weight per heading bin (pixel-major,
  // heading_bins each, bin k centred on k 360 / heading_bins degrees); empty otherwise.
  int heading_bins = 0;
  std::vector<float> heading_weight;
  double guidance_s = 0.0;  // making it: input, inference, mapping back, shaping
};

// Where guidance comes from. region() may run on a worker thread while a planner runs.
class RegionSource {
 public:
  virtual ~RegionSource() = default;
  // The raw region, before shaping. Throws core::InputError for a map it cannot take.
  virtual Region region(const core::OccupancyGrid& map, const planner::Problem& problem) = 0;
  // Seeds the source's randomness (a generator's dropout noise) so a region can be repeated.
  virtual void seed(std::uint64_t /*seed*/) {}
  // The robot the next regions are for (a dataset of cars has one per map). The sources that
  // know cars (a car model, the heading-aware corridor) use it; the others plan for any robot.
  // Throws core::InputError for a robot the source cannot guide.
  virtual void set_vehicle(const planner::Vehicle& /*vehicle*/) {}
  // Called once on a fresh worker thread before it calls region() (overlapped planning).
  virtual void prepare_thread() {}
  // A short name for logs and records (a model's path, "corridor", a file).
  virtual std::string describe() const = 0;
};

// The growth chosen on the validation split for the generator's regions, in model pixels
// (docs/lab/experiments.md): it corrects their habit of missing obstacle corners.
constexpr int kValidatedGrowPx = 2;

// How a raw region becomes the sampled one: grown through free space, then bridged.
struct RegionShaping {
  // Growth through free space (gan::grow_region), in model pixels: a region made on a model view
  // of scale s grows round(grow_px * max(1, s)) map pixels, one without a view grow_px.
  int grow_px = 0;
  // A car's turning room (add_turning_room), after the growth, to a region that is not empty;
  // not for the point robot.
  bool turning_room = false;
  bool connect = false;  // connect_region when the region does not join start and goal
};
// Applies `shaping` in place for `vehicle` (the map's robot, at the map's scale); its time is
// added to region.guidance_s.
void shape_region(Region& region, const core::OccupancyGrid& map, const planner::Problem& problem,
                  const RegionShaping& shaping, const planner::Vehicle& vehicle);

// A car's turning room at its start and goal: the free pixels within kTurningBandPx of the four
// turning circles (left and right of the start pose and of the goal pose, of the car's turning
// radius) get weight 1. A car leaves its start and reaches its goal in their headings along one
// of those arcs, and a car that cannot reverse loops on one to turn round, room that a region
// following the path's planar shape leaves out. Returns the number of pixels added.
inline constexpr double kTurningBandPx = 3.0;
std::size_t add_turning_room(core::Grid<float>& weight, const core::OccupancyGrid& map,
                             const planner::Problem& problem, double turning_radius);

// The region as a map: free where the weight is positive on real free space or inside the start
// and goal discs; everything else is an obstacle.
core::OccupancyGrid region_map(const core::OccupancyGrid& map, const core::Grid<float>& weight,
                               const planner::Problem& problem, double disc_radius);

// When the region (with the discs) does not join the start's pixel to the goal's, adds the
// cheapest bridge through real free space: a 0-1 breadth-first search over 4-connected free
// pixels in which region pixels cost 0 and other free pixels 1. 4-connected, because a chain of
// pixels that touch only at corners cannot be planned through (the collision rule of
// core::OccupancyGrid), so a region joined only diagonally still gets its bridge. The free pixels
// within 2 (Chebyshev) of the bridge's get weight 1: a 5 px channel a tree planner grows through.
// Returns the number of pixels added (0 when already joined).
std::size_t connect_region(core::Grid<float>& weight, const core::OccupancyGrid& map,
                           const planner::Problem& problem, double disc_radius);

// Where a car's headings come from in a region: its own heading histogram (the heading-aware
// corridor's, a heading model's) and the way to the goal where it has none; always the region's
// way to the goal (planner::FlowHeading); or uniform.
enum class RegionHeadings { kOwn, kFlow, kUniform };
constexpr std::array<std::pair<RegionHeadings, std::string_view>, 3> enum_names(RegionHeadings) {
  return {{{RegionHeadings::kOwn, "own"},
           {RegionHeadings::kFlow, "flow"},
           {RegionHeadings::kUniform, "uniform"}}};
}

// The headings a car samples in `region`, with `share` of them from the region, as `headings`
// says: its heading histogram, or the way to the goal through the region's map, which
// `region_map` makes (as region_map() does) and is called for only then, or uniform.
std::unique_ptr<planner::HeadingSampler> region_headings(
    const Region& region, const std::function<core::OccupancyGrid()>& region_map,
    const planner::Problem& problem, RegionHeadings headings, double share);

// The paper's connectivity test: our RRT (step 6) restricted to `region` connects start and goal
// within `iterations`.
// For a car (`vehicle`), the car's own RRT (planner::TreePlanner) inside the region alone, its
// headings from `headings` (uniform when null).
bool connects_in_region(const core::OccupancyGrid& region, const planner::Problem& problem,
                        std::size_t iterations, std::uint64_t seed,
                        const planner::Vehicle& vehicle = {},
                        planner::HeadingSampler* headings = nullptr);

// Start and goal read back from an input image: the centroids of its red and blue discs.
std::optional<planner::Problem> problem_from_image(const core::RgbImage& input);

}  // namespace cganrrt::guided
