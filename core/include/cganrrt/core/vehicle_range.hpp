#pragma once

#include <string>
#include <vector>

#include "cganrrt/core/config.hpp"

namespace cganrrt::core {

// A range of cars: their motions (names of planner::VehicleKind), the turning radii they are
// drawn from and their disc footprint, in pixels. A car dataset draws each map's car from it
// (datagen's `vehicle` section) and a car model serves it (gen.pt's `model.vehicle`).
struct VehicleRange {
  std::vector<std::string> motions;
  double turning_radius_min = 8.0;
  double turning_radius_max = 32.0;
  double robot_radius = 2.0;
  template <class A>
  void serialize(A& a) {
    a.visit("motions", motions);
    a.visit("turning_radius_min", turning_radius_min, positive());
    a.visit("turning_radius_max", turning_radius_max, positive());
    a.visit("robot_radius", robot_radius, non_negative());
  }
};

}  // namespace cganrrt::core
