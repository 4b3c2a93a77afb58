#include "cganrrt/datagen/problem.hpp"

#include <vector>

namespace cganrrt::datagen {

bool has_clearance(const core::OccupancyGrid& map, core::Point2 p, int radius) {
  const int cx = static_cast<int>(p.x);
  const int cy = static_cast<int>(p.y);
  for (int y = cy - radius; y <= cy + radius; ++y) {
    for (int x = cx - radius; x <= cx + radius; ++x) {
      const double dx = x + 0.5 - p.x;
      const double dy = y + 0.5 - p.y;
      if (dx * dx + dy * dy <= static_cast<double>(radius) * radius && map.occupied(x, y)) {
        return false;
      }
    }
  }
  return true;
}

std::optional<SampledProblem> sample_problem(const core::OccupancyGrid& map,
                                             const ProblemConfig& config, core::Rng& rng) {
  std::vector<core::Point2> candidates;
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      const core::Point2 p{x + 0.5, y + 0.5};
      if (!map.occupied(x, y) && has_clearance(map, p, config.clearance)) candidates.push_back(p);
    }
  }
  if (candidates.size() < 2) return std::nullopt;
  const double min_d2 = config.min_distance * config.min_distance;
  for (int attempt = 0; attempt < config.max_attempts; ++attempt) {
    const core::Point2 s = candidates[rng.below(candidates.size())];
    const core::Point2 g = candidates[rng.below(candidates.size())];
    if (core::squared_distance(s, g) < min_d2) continue;
    // A budget so that no map can stall a run: a pair whose optimum takes longer is redrawn.
    planner::OptimumBudget budget;
    budget.seconds = 30.0;
    planner::OptimalPath optimum = planner::shortest_path(map, s, g, budget);
    if (!optimum.exists || optimum.over_budget) continue;
    return SampledProblem{{s, g}, std::move(optimum)};
  }
  return std::nullopt;
}

}  // namespace cganrrt::datagen
