#pragma once

#include <string>
#include <vector>

#include "cganrrt/guided/region.hpp"

namespace cganrrt::guided {

struct CorridorOptions {
  // Region = pixels with d_s + d_g <= (1 + slack) min(d_s + d_g). 0.02 was chosen on validation
  // maps (docs/gan.md): the exact optimal path still lies inside on every one of them, since the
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

}  // namespace cganrrt::guided
