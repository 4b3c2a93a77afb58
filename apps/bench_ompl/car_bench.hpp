#pragma once

// Table I for cars: our SE(2) RRT*, informed RRT*, corridor-RRT* (2-D corridor) and
// corridor-se2-RRT* (heading-aware corridor) against OMPL's RRT* and BIT* on the same Dubins or
// Reeds-Shepp state space, with the same footprint check, on maps of every family of the paper's
// dataset preset; and OMPL's BIT* guided through cganrrt::ompl_adaptor by the 2-D corridor's
// region and by the car model's, with the region's headings.
#include <string>
#include <vector>

#include "cganrrt/planner/hybrid_astar.hpp"
#include "cganrrt/planner/tree_planner.hpp"

namespace cganrrt::bench {

struct CarBenchOptions {
  planner::VehicleKind vehicle = planner::VehicleKind::kReedsShepp;
  std::vector<double> turning_radii{12, 25};
  double robot_radius = 2.0;
  int problems = 4;  // per family
  int seeds = 2;
  int map_size = 256;
  double seconds = 5.0;               // per run
  double reference_seconds = 20;      // the long run that sets each problem's reference cost
  std::uint64_t seed = 1;             // maps and problems
  planner::SearchConfig search;       // the hybrid-astar rows' search
  std::vector<std::string> planners;  // only rows whose name contains one of these (all if empty)
  std::string model;                  // the CGAN region row's gen.pt; empty: the bundled car model
  double guidance_share = 0.5;        // the region rows' share of samples from the region
  std::string json;                   // the records, one per run, and the table
  std::string records;                // the runs as JSON Lines (docs/records.md)
};

// Prints the table and writes the JSON records; returns the exit code.
int run_car_bench(const CarBenchOptions& options);

}  // namespace cganrrt::bench
