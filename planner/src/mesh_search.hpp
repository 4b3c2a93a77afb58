#pragma once

// The exact any-angle search behind planner::shortest_path: Polyanya (Cui, Harabor and Grastien,
// "Compromise-free Pathfinding on a Navigation Mesh", IJCAI 2017) over a mesh of the map's free
// space made of rectangles.
#include <optional>

#include "cganrrt/planner/optimum.hpp"

namespace cganrrt::planner::detail {

// The shortest path from start to goal, both free points with the goal reachable (see
// planner::reachable); nullopt when the search ran past `budget`. `expanded` counts search nodes.
std::optional<OptimalPath> mesh_shortest_path(const core::OccupancyGrid& map, core::Point2 start,
                                              core::Point2 goal, const OptimumBudget& budget);

}  // namespace cganrrt::planner::detail
