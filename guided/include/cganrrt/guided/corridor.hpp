#pragma once

#include <string>
#include <vector>

#include "cganrrt/guided/region.hpp"
#include "cganrrt/planner/lattice.hpp"
#include "cganrrt/planner/tree_planner.hpp"

namespace cganrrt::guided {

struct CorridorOptions {
  // Region = pixels with d_s + d_g <= (1 + slack) min(d_s + d_g). 0.02 was chosen on validation
  // maps (docs/lab/experiments.md): the exact optimal path lies 99.7% inside on average, as the
  // grid's 8-connected distances hug it within a pixel or two, and larger slacks only add nodes.
  double slack = 0.02;
};

// The classical baseline for learned guidance: the near-optimal corridor between start and goal
// from exact grid distances (two Dijkstra searches), in the spirit of TransPath's focal map
// d* / (d_s + d_g). It always joins start and goal when they are connected at all.
class CorridorSource final : public RegionSource {
 public:
  explicit CorridorSource(CorridorOptions options = {});
  Region region(const core::OccupancyGrid& map, const planner::Problem& problem) override;
  std::string describe() const override;

 private:
  CorridorOptions options_;
};

struct CorridorSe2Options {
  planner::Vehicle vehicle;  // a car
  int headings = planner::CarLattice::kDefaultHeadings;
  double slack = CorridorOptions{}.slack;
};

// The heading-aware corridor of a car (planner::CarLattice): the lattice states within the slack
// of the best lattice path, two Dijkstra searches over x, y and heading, projected to pixels with
// a heading histogram each, which a car planner samples its headings from. Seconds on a 256 px
// map, where the 2-D corridor takes milliseconds; it knows where a car can turn, which the 2-D
// corridor does not.
class CorridorSe2Source final : public RegionSource {
 public:
  // Throws core::InputError for a vehicle that is not a car.
  explicit CorridorSe2Source(CorridorSe2Options options);
  Region region(const core::OccupancyGrid& map, const planner::Problem& problem) override;
  void set_vehicle(const planner::Vehicle& vehicle) override;
  std::string describe() const override;

 private:
  CorridorSe2Options options_;
};

}  // namespace cganrrt::guided
