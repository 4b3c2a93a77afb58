#include "cganrrt/guided/region.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <vector>

#include "cganrrt/core/render.hpp"
#include "cganrrt/gan/metrics.hpp"
#include "support.hpp"

namespace cganrrt::guided {

namespace {
constexpr int kBridgeHalfWidth = 2;
bool in_disc(int x, int y, const planner::Problem& problem, double r) {
  const core::Point2 c{x + 0.5, y + 0.5};
  return core::distance(c, problem.start.point()) <= r ||
         core::distance(c, problem.goal.point()) <= r;
}
}  // namespace

void shape_region(Region& region, const core::OccupancyGrid& map, const planner::Problem& problem,
                  const RegionShaping& shaping, const planner::Vehicle& vehicle) {
  const auto t0 = std::chrono::steady_clock::now();
  if (shaping.grow_px > 0) {
    const double scale = region.view ? std::max(1.0, region.view->scale) : 1.0;
    gan::grow_region(region.weight, map, static_cast<int>(std::lround(shaping.grow_px * scale)));
  }
  // An empty region (a source that found nothing) stays empty: the planner then samples
  // uniformly, rather than from the turning circles alone.
  if (shaping.turning_room && vehicle.is_car() &&
      planner::HeatmapSampler::has_mass(region.weight)) {
    add_turning_room(region.weight, map, problem, vehicle.turning_radius);
  }
  if (shaping.connect) {
    region.bridge_px = connect_region(region.weight, map, problem, region.disc_radius);
  }
  region.guidance_s += detail::seconds_since(t0);
}

std::size_t add_turning_room(core::Grid<float>& weight, const core::OccupancyGrid& map,
                             const planner::Problem& problem, double turning_radius) {
  std::size_t added = 0;
  const double reach = turning_radius + kTurningBandPx;
  for (const planner::Pose2& p : {problem.start, problem.goal}) {
    for (const double side : {-1.0, 1.0}) {  // the centre to the right, then to the left
      const core::Point2 c{p.x - side * turning_radius * std::sin(p.yaw),
                           p.y + side * turning_radius * std::cos(p.yaw)};
      const int x0 = std::max(0, static_cast<int>(std::floor(c.x - reach)));
      const int x1 = std::min(map.width() - 1, static_cast<int>(std::floor(c.x + reach)));
      const int y0 = std::max(0, static_cast<int>(std::floor(c.y - reach)));
      const int y1 = std::min(map.height() - 1, static_cast<int>(std::floor(c.y + reach)));
      for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
          const double off = std::fabs(core::distance({x + 0.5, y + 0.5}, c) - turning_radius);
          if (off > kTurningBandPx || map.occupied(x, y) || weight(x, y) > 0) continue;
          weight(x, y) = 1.0f;
          ++added;
        }
      }
    }
  }
  return added;
}

core::OccupancyGrid region_map(const core::OccupancyGrid& map, const core::Grid<float>& weight,
                               const planner::Problem& problem, double disc_radius) {
  core::OccupancyGrid region(map.width(), map.height());
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      const bool free =
          !map.occupied(x, y) && (weight(x, y) > 0 || in_disc(x, y, problem, disc_radius));
      region.set_occupied(x, y, !free);
    }
  }
  region.update_clearance();
  return region;
}

std::size_t connect_region(core::Grid<float>& weight, const core::OccupancyGrid& map,
                           const planner::Problem& problem, double disc_radius) {
  const int w = map.width();
  const int h = map.height();
  const auto [sx, sy] = detail::pixel_of(map, problem.start.point());
  const auto [gx, gy] = detail::pixel_of(map, problem.goal.point());
  if (map.occupied(sx, sy) || map.occupied(gx, gy)) return 0;
  // Per pixel: 0 obstacle, 1 free, 2 free and inside the region (or a disc).
  std::vector<std::uint8_t> kind(static_cast<std::size_t>(w) * h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      kind[static_cast<std::size_t>(y) * w + x] =
          map.occupied(x, y)                                        ? 0
          : weight(x, y) > 0 || in_disc(x, y, problem, disc_radius) ? 2
                                                                    : 1;
    }
  }
  const auto inside = [&](int x, int y) { return kind[static_cast<std::size_t>(y) * w + x] == 2; };
  constexpr std::uint32_t kUnseen = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> cost(static_cast<std::size_t>(w) * h, kUnseen);
  std::vector<std::uint32_t> parent(cost.size(), kUnseen);
  std::deque<std::uint32_t> queue;
  const auto index = [w](int x, int y) { return static_cast<std::uint32_t>(y) * w + x; };
  const std::uint32_t source = index(sx, sy);
  const std::uint32_t target = index(gx, gy);
  cost[source] = 0;
  queue.push_back(source);
  constexpr int kDx[4] = {1, -1, 0, 0};
  constexpr int kDy[4] = {0, 0, 1, -1};
  std::vector<std::uint8_t> done(cost.size(), 0);
  while (!queue.empty()) {
    const std::uint32_t i = queue.front();
    queue.pop_front();
    if (done[i]) continue;
    done[i] = 1;
    if (i == target) break;
    const int x = static_cast<int>(i % w);
    const int y = static_cast<int>(i / w);
    for (int k = 0; k < 4; ++k) {
      const int nx = x + kDx[k];
      const int ny = y + kDy[k];
      if (map.occupied(nx, ny)) continue;  // also off the map
      const std::uint32_t j = index(nx, ny);
      const std::uint32_t step = inside(nx, ny) ? 0 : 1;
      if (cost[i] + step >= cost[j]) continue;
      cost[j] = cost[i] + step;
      parent[j] = i;
      if (step == 0) {
        queue.push_front(j);
      } else {
        queue.push_back(j);
      }
    }
  }
  if (cost[target] == kUnseen || cost[target] == 0) return 0;
  // Walk back from the goal, adding the bridge's pixels and the free pixels within 2 of them
  // (a 5 px wide channel: a 1 px one is hard for a tree planner to grow through).
  std::size_t added = 0;
  for (std::uint32_t i = target; i != source && i != kUnseen; i = parent[i]) {
    const int x = static_cast<int>(i % w);
    const int y = static_cast<int>(i / w);
    if (inside(x, y)) continue;
    for (int dy = -kBridgeHalfWidth; dy <= kBridgeHalfWidth; ++dy) {
      for (int dx = -kBridgeHalfWidth; dx <= kBridgeHalfWidth; ++dx) {
        if (map.occupied(x + dx, y + dy) || weight(x + dx, y + dy) > 0) continue;
        weight(x + dx, y + dy) = 1.0f;
        ++added;
      }
    }
  }
  return added;
}

std::unique_ptr<planner::HeadingSampler> region_headings(
    const Region& region, const std::function<core::OccupancyGrid()>& region_map,
    const planner::Problem& problem, RegionHeadings headings, double share) {
  if (region.heading_bins > 0 && headings == RegionHeadings::kOwn) {
    return std::make_unique<planner::HistogramHeading>(region.weight.width(),
                                                       region.weight.height(), region.heading_bins,
                                                       region.heading_weight, share);
  }
  if (headings == RegionHeadings::kUniform) return std::make_unique<planner::UniformHeading>();
  planner::FlowHeadingOptions flow;
  flow.share = share;
  return std::make_unique<planner::FlowHeading>(region_map(), problem.goal.point(), flow);
}

bool connects_in_region(const core::OccupancyGrid& region, const planner::Problem& problem,
                        std::size_t iterations, std::uint64_t seed, const planner::Vehicle& vehicle,
                        planner::HeadingSampler* headings) {
  planner::PlannerConfig config;
  config.connection = planner::Connection::kRrt;
  planner::UniformSampler uniform(region);
  core::Rng rng(seed);
  const planner::Termination stop = planner::first_solution() | planner::iterations(iterations);
  planner::TreePlanner rrt(region, vehicle, config);
  return rrt.solve(problem, uniform, rng, stop, headings).status == planner::PlanStatus::kSolved;
}

std::optional<planner::Problem> problem_from_image(const core::RgbImage& input) {
  const core::ProblemDiscs discs = core::problem_discs(input);
  if (!discs.start || !discs.goal) return std::nullopt;
  return planner::Problem{*discs.start, *discs.goal};
}

}  // namespace cganrrt::guided
