#pragma once

#include <optional>
#include <string>

#include "cganrrt/core/config.hpp"
#include "cganrrt/core/occupancy.hpp"
#include "cganrrt/core/rng.hpp"
#include "cganrrt/planner/optimum.hpp"
#include "cganrrt/planner/tree_planner.hpp"

namespace cganrrt::datagen {

// How start and goal are drawn on a map.
struct ProblemConfig {
  double min_distance = 100.0;  // straight-line distance between start and goal (px)
  int clearance = 5;            // every pixel within this radius of start and goal is free
  int max_attempts = 200;       // draws per map before giving up on it
  template <class A>
  void serialize(A& a) {
    a.visit("min_distance", min_distance, core::non_negative());
    a.visit("clearance", clearance, core::non_negative());
    a.visit("max_attempts", max_attempts, core::positive());
  }
};

struct SampledProblem {
  planner::Problem problem;
  planner::OptimalPath optimum;
};

// Random start and goal at pixel centres with the configured distance and clearance, connected
// (checked with the exact optimum, which is returned too). nullopt when no draw succeeded.
std::optional<SampledProblem> sample_problem(const core::OccupancyGrid& map,
                                             const ProblemConfig& config, core::Rng& rng);

// True when every pixel whose centre lies within `radius` of p is free.
bool has_clearance(const core::OccupancyGrid& map, core::Point2 p, int radius);

}  // namespace cganrrt::datagen
