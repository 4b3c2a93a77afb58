#pragma once

#include <cstddef>
#include <limits>
#include <string>

#include "cganrrt/core/geometry.hpp"
#include "cganrrt/core/occupancy.hpp"

namespace cganrrt::planner {

struct OptimalPath {
  bool exists = false;
  core::Path path;  // start first, goal last
  double length = std::numeric_limits<double>::infinity();
  std::size_t corners = 0;   // convex obstacle corners: the vertices a shortest path may bend at
  std::size_t expanded = 0;  // search nodes expanded
  bool over_budget = false;  // gave up (see OptimumBudget): a path exists but its length is unknown
  // The search that found it: "mesh" (Polyanya over a mesh of free rectangles), or "visibility
  // graph" where the exact segment test refused the mesh's path (never seen in the tests).
  std::string method;
};

// The time a planning call (cganrrt plan, cganrrt.plan in Python) gives the exact optimum by
// default before it goes on without it.
constexpr double kPlanOptimumSeconds = 10.0;
// The bytes of one entry of the search's open list (a bound for either search).
constexpr std::size_t kOptimumOpenEntryBytes = 64;

// The search stops and reports over_budget when it runs longer or its open list grows larger than
// this (the mesh search's lists stay far below it on every MovingAI map; the visibility graph's
// grows with the square of the number of corners).
struct OptimumBudget {
  double seconds = std::numeric_limits<double>::infinity();
  std::size_t max_open = 16'000'000;  // kOptimumOpenEntryBytes each: about 1 GiB
};

// Exact reachability by a flood fill over free pixels (4-neighbours: under the collision rules two
// free pixels touching only at a corner do not connect): O(width x height), no budget needed.
bool reachable(const core::OccupancyGrid& map, core::Point2 start, core::Point2 goal);

// The exact shortest collision-free path under core::OccupancyGrid's collision rules: Polyanya
// (Cui, Harabor and Grastien, IJCAI 2017), an optimal any-angle search over a navigation mesh,
// on a mesh of the free space made of rectangles (maximal runs of free pixels merged down the
// rows). It expands intervals of mesh edges seen from a root, the start or an obstacle corner, so
// its cost follows the map's open areas and corners near the path rather than all corners.
// Start and goal must be free points (see OccupancyGrid::point_free); otherwise no path exists.
// Unreachable goals are found by reachable() first, so `exists` is exact even over budget.
OptimalPath shortest_path(const core::OccupancyGrid& map, core::Point2 start, core::Point2 goal,
                          const OptimumBudget& budget = {});

// The same answer by A* over the visibility graph of the convex obstacle corners (shortest paths
// bend only there) plus start and goal, with only tangent edges, each checked when popped:
// O(corners) work per expansion. The reference the mesh search is tested and timed against.
OptimalPath visibility_graph_path(const core::OccupancyGrid& map, core::Point2 start,
                                  core::Point2 goal, const OptimumBudget& budget = {});

}  // namespace cganrrt::planner
