#include "cganrrt/guided/corridor.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "cganrrt/core/distances.hpp"
#include "cganrrt/core/error.hpp"
#include "cganrrt/planner/lattice.hpp"
#include "support.hpp"

namespace cganrrt::guided {

CorridorSource::CorridorSource(CorridorOptions options) : options_(options) {
  CGANRRT_CHECK(options.slack >= 0 && std::isfinite(options.slack),
                "corridor slack must be a finite number >= 0, got " << options.slack);
}

std::string CorridorSource::describe() const {
  std::ostringstream out;
  out << "corridor (slack " << options_.slack << ")";
  return out.str();
}

Region CorridorSource::region(const core::OccupancyGrid& map, const planner::Problem& problem) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto [sx, sy] = detail::pixel_of(map, problem.start.point());
  const auto [gx, gy] = detail::pixel_of(map, problem.goal.point());
  const core::Grid<std::uint8_t> cells =
      core::near_optimal_cells(map, {sx, sy}, {gx, gy}, options_.slack);
  Region r;
  r.weight = core::Grid<float>(map.width(), map.height(), 0.0f);
  std::transform(cells.cells().begin(), cells.cells().end(), r.weight.cells().begin(),
                 [](std::uint8_t c) { return static_cast<float>(c); });
  r.guidance_s = detail::seconds_since(t0);
  return r;
}

CorridorSe2Source::CorridorSe2Source(CorridorSe2Options options) : options_(options) {
  if (!options.vehicle.is_car()) {
    throw core::InputError(
        "the corridor-se2 planners need a car (vehicle dubins or reeds-shepp); the point robot's "
        "corridor is the corridor planners'");
  }
  CGANRRT_CHECK(options.slack >= 0 && std::isfinite(options.slack),
                "corridor slack must be a finite number >= 0, got " << options.slack);
}

void CorridorSe2Source::set_vehicle(const planner::Vehicle& vehicle) {
  CorridorSe2Options options = options_;
  options.vehicle = vehicle;
  *this = CorridorSe2Source(options);  // the same checks
}

std::string CorridorSe2Source::describe() const {
  std::ostringstream out;
  out << "corridor-se2 (" << options_.headings << " headings, slack " << options_.slack << ")";
  return out.str();
}

Region CorridorSe2Source::region(const core::OccupancyGrid& map, const planner::Problem& problem) {
  const auto t0 = std::chrono::steady_clock::now();
  const planner::CarLattice lattice(map, options_.vehicle, options_.headings);
  planner::LatticeCorridor c = lattice.corridor(problem.start, problem.goal, options_.slack);
  Region r;
  r.weight = std::move(c.weight);
  r.heading_bins = c.headings;
  r.heading_weight = std::move(c.histogram);
  r.guidance_s = detail::seconds_since(t0);
  return r;
}

}  // namespace cganrrt::guided
