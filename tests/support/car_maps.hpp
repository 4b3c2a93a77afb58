#pragma once

// Maps and cars the car tests share.
#include "cganrrt/core/occupancy.hpp"
#include "cganrrt/planner/tree_planner.hpp"

namespace cganrrt::testing {

// A car of `kind` with a turning radius and a disc footprint of these radii (px).
inline planner::Vehicle car(planner::VehicleKind kind, double radius = 10, double robot = 2) {
  planner::Vehicle v;
  v.kind = kind;
  v.turning_radius = radius;
  v.robot_radius = robot;
  return v;
}

// 80 x 60 with two walls to weave around.
inline core::OccupancyGrid two_walls_map() {
  core::OccupancyGrid map(80, 60);
  map.fill_rect(25, 0, 29, 38, true);
  map.fill_rect(52, 22, 56, 60, true);
  map.update_clearance();
  return map;
}

// 96 x 48: an open room on the left and, on the right, a dead-end corridor 8 px wide (rows
// 20-27, closed at x = 80). A car deep in it facing the closed end gets out only by reversing.
inline core::OccupancyGrid dead_end_map() {
  core::OccupancyGrid map(96, 48);
  map.fill_rect(40, 0, 96, 20, true);
  map.fill_rect(40, 28, 96, 48, true);
  map.fill_rect(80, 20, 96, 28, true);
  map.update_clearance();
  return map;
}

}  // namespace cganrrt::testing
