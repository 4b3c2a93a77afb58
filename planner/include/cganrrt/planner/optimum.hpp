#pragma once

#include <cstddef>
#include <limits>

#include "cganrrt/core/geometry.hpp"
#include "cganrrt/core/occupancy.hpp"

namespace cganrrt::planner {

struct OptimalPath {
  bool exists = false;
  core::Path path;  // start first, goal last
  double length = std::numeric_limits<double>::infinity();
  std::size_t corners = 0;  // visibility-graph vertices besides start and goal
  std::size_t expanded = 0;
  bool over_budget = false;  // gave up (see OptimumBudget): a path exists but its length is unknown
};

// The visibility graph grows with the number of obstacle corners (a 1024 x 1024 map of random
// pixel noise has ~180k); the search stops and reports over_budget when it runs longer or its
// open list grows larger than this.
// The time a planning call (cganrrt plan, cganrrt.plan in Python) gives the exact optimum by
// default before it goes on without it.
constexpr double kPlanOptimumSeconds = 10.0;

struct OptimumBudget {
  double seconds = std::numeric_limits<double>::infinity();
  std::size_t max_open = 40'000'000;  // 24 bytes each: about 1 GiB
};

// Exact reachability by a flood fill over free pixels (4-neighbours: under the collision rules two
// free pixels touching only at a corner do not connect): O(width x height), no budget needed.
bool reachable(const core::OccupancyGrid& map, core::Point2 start, core::Point2 goal);

// The exact shortest collision-free path under core::OccupancyGrid's collision rules. Shortest
// paths among the pixel obstacles bend only at convex obstacle corners (lattice vertices with
// exactly one occupied cell around them), so this is A* over the visibility graph of those corners
// plus start and goal, with only tangent edges and with each edge checked lazily, when popped.
// Start and goal must be free points (see OccupancyGrid::point_free); otherwise no path exists.
// Unreachable goals are found by reachable() first, so `exists` is exact even over budget.
OptimalPath shortest_path(const core::OccupancyGrid& map, core::Point2 start, core::Point2 goal,
                          const OptimumBudget& budget = {});

}  // namespace cganrrt::planner
