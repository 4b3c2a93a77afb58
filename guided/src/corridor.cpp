#include "cganrrt/guided/corridor.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "cganrrt/core/distances.hpp"
#include "cganrrt/core/error.hpp"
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
  const auto [sx, sy] = detail::pixel_of(map, problem.start);
  const auto [gx, gy] = detail::pixel_of(map, problem.goal);
  const core::Grid<std::uint8_t> cells =
      core::near_optimal_cells(map, {sx, sy}, {gx, gy}, options_.slack);
  Region r;
  r.weight = core::Grid<float>(map.width(), map.height(), 0.0f);
  std::transform(cells.cells().begin(), cells.cells().end(), r.weight.cells().begin(),
                 [](std::uint8_t c) { return static_cast<float>(c); });
  r.guidance_s = detail::seconds_since(t0);
  return r;
}

}  // namespace cganrrt::guided
