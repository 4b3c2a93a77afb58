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
};

// The exact shortest collision-free path under core::OccupancyGrid's collision rules. Shortest
// paths among the pixel obstacles bend only at convex obstacle corners (lattice vertices with
// exactly one occupied cell around them), so this is A* over the visibility graph of those corners
// plus start and goal, with only tangent edges and with each edge checked lazily, when popped.
// Start and goal must be free points (see OccupancyGrid::point_free); otherwise no path exists.
OptimalPath shortest_path(const core::OccupancyGrid& map, core::Point2 start, core::Point2 goal);

}  // namespace cganrrt::planner
