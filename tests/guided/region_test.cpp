#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <memory>
#include <vector>

#include "cganrrt/core/distances.hpp"
#include "cganrrt/guided/corridor.hpp"
#include "cganrrt/guided/region.hpp"
#include "cganrrt/planner/optimum.hpp"
#include "support/ascii_map.hpp"
#include "support/car_maps.hpp"

namespace cganrrt::guided {
namespace {

// Whether the free pixels of `region` join the pixels of a and b, 4-connected (the oracle: a
// 4-connected chain of free pixels is always plannable through).
bool joined(const core::OccupancyGrid& region, core::Point2 a, core::Point2 b) {
  const int w = region.width();
  std::vector<char> seen(static_cast<std::size_t>(w) * region.height(), 0);
  std::deque<std::pair<int, int>> open{{static_cast<int>(a.x), static_cast<int>(a.y)}};
  const auto target = std::pair<int, int>{static_cast<int>(b.x), static_cast<int>(b.y)};
  while (!open.empty()) {
    const auto [x, y] = open.front();
    open.pop_front();
    if (region.occupied(x, y) || seen[static_cast<std::size_t>(y) * w + x]) continue;
    seen[static_cast<std::size_t>(y) * w + x] = 1;
    if (std::pair<int, int>{x, y} == target) return true;
    open.push_back({x + 1, y});
    open.push_back({x - 1, y});
    open.push_back({x, y + 1});
    open.push_back({x, y - 1});
  }
  return false;
}

std::size_t count_positive(const core::Grid<float>& w) {
  std::size_t n = 0;
  for (const float v : w.cells()) n += v > 0;
  return n;
}

TEST(ConnectsInRegion, ACarDrivesItsOwnMotionInsideTheRegion) {
  // A region that is a room with a dead-end corridor; the start deep in the corridor, facing its
  // closed end, the goal in the room facing away: only a car that reverses gets out.
  const core::OccupancyGrid region = testing::dead_end_map();
  planner::Problem problem{{70, 24}, {15, 24}};
  problem.start.yaw = 0;
  problem.goal.yaw = M_PI;
  EXPECT_TRUE(connects_in_region(region, problem, 5000, 2));
  planner::Vehicle car;
  car.kind = planner::VehicleKind::kReedsShepp;
  EXPECT_TRUE(connects_in_region(region, problem, 8000, 2, car));
  car.kind = planner::VehicleKind::kDubins;
  EXPECT_FALSE(connects_in_region(region, problem, 5000, 2, car));
}

TEST(TurningRoom, AddsTheFreePixelsOnTheFourTurningCirclesOnly) {
  core::OccupancyGrid map(100, 100);
  map.fill_rect(60, 0, 100, 100, true);  // the goal's circles cross into this block
  map.update_clearance();
  const planner::Problem problem{{30, 50, 0.5}, {55, 30, -M_PI / 2}};
  const double radius = 12;
  core::Grid<float> weight(100, 100, 0.0f);
  weight(30, 50) = 0.5f;  // a pixel already in the region keeps its weight
  const std::size_t added = add_turning_room(weight, map, problem, radius);
  // The oracle: each pose's circle centres, radius to its left and to its right.
  std::vector<core::Point2> centres;
  for (const planner::Pose2 p : {problem.start, problem.goal}) {
    for (const double side : {-1.0, 1.0}) {
      centres.push_back({p.x + side * radius * std::cos(p.yaw + M_PI / 2),
                         p.y + side * radius * std::sin(p.yaw + M_PI / 2)});
    }
  }
  std::size_t expected = 0;
  for (int y = 0; y < 100; ++y) {
    for (int x = 0; x < 100; ++x) {
      double off = std::numeric_limits<double>::infinity();
      for (const core::Point2 c : centres) {
        off = std::min(off, std::fabs(core::distance({x + 0.5, y + 0.5}, c) - radius));
      }
      const bool band = off <= kTurningBandPx && !map.occupied(x, y);
      if (x == 30 && y == 50) {
        EXPECT_EQ(weight(x, y), 0.5f);
        continue;
      }
      expected += band;
      EXPECT_EQ(weight(x, y), band ? 1.0f : 0.0f) << x << "," << y << " off the circles by " << off;
    }
  }
  EXPECT_EQ(added, expected);
  EXPECT_GT(added, 4 * 2 * M_PI * radius * kTurningBandPx * 0.7);  // most of four bands: free
}

// A forward-only car starting in a straight region 12 px wide, facing away from its goal: it
// cannot turn round inside the region (the turn needs twice its turning radius, 16 px, plus its
// footprint), and can once the region holds its turning room.
TEST(TurningRoom, LetsAForwardOnlyCarTurnRoundWhereTheRegionIsTooNarrow) {
  core::OccupancyGrid map(160, 100);
  const planner::Problem problem{{30, 50, M_PI}, {130, 50, 0}};
  core::Grid<float> weight(160, 100, 0.0f);
  for (int y = 44; y < 56; ++y) {
    for (int x = 20; x < 140; ++x) weight(x, y) = 1.0f;
  }
  planner::Vehicle car;
  car.kind = planner::VehicleKind::kDubins;
  car.turning_radius = 8;
  car.robot_radius = 1;
  const auto connects = [&](const core::Grid<float>& w) {
    int joined_runs = 0;
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      joined_runs += connects_in_region(region_map(map, w, problem, 3), problem, 20000, seed, car);
    }
    return joined_runs;
  };
  EXPECT_EQ(connects(weight), 0);
  RegionShaping shaping;
  shaping.turning_room = true;
  Region r;
  r.weight = weight;
  shape_region(r, map, problem, shaping, car);
  EXPECT_GT(count_positive(r.weight), count_positive(weight));
  EXPECT_EQ(connects(r.weight), 5);
  // An empty region (a source that found nothing) stays empty, and the point robot has no
  // turning room.
  Region none;
  none.weight = core::Grid<float>(160, 100, 0.0f);
  shape_region(none, map, problem, shaping, car);
  EXPECT_EQ(count_positive(none.weight), 0u);
  Region point;
  point.weight = weight;
  shape_region(point, map, problem, shaping, planner::Vehicle{});
  EXPECT_EQ(count_positive(point.weight), count_positive(weight));
}

// 120 x 80: a corridor 12 px wide that runs right along the top, down the right side and back
// left along the bottom, as a region a car follows.
core::OccupancyGrid u_turn_region() {
  core::OccupancyGrid map(120, 80);
  map.fill_rect(0, 0, 120, 80, true);
  map.fill_rect(5, 8, 110, 20, false);
  map.fill_rect(98, 8, 110, 60, false);
  map.fill_rect(5, 48, 110, 60, false);
  map.update_clearance();
  return map;
}
const planner::Problem kUTurn{{12, 14, 0}, {12, 54, M_PI}};  // in along the top, out the bottom

// Iterations a Reeds-Shepp car's RRT (turning radius 8 px) takes to join start and goal inside
// `region`, half its headings from the region as `headings` says; the budget when it does not.
std::size_t iterations_to_join(const core::OccupancyGrid& region, RegionHeadings headings,
                               std::uint64_t seed) {
  planner::Vehicle car;
  car.kind = planner::VehicleKind::kReedsShepp;
  car.turning_radius = 8;
  car.robot_radius = 1;
  const std::unique_ptr<planner::HeadingSampler> sampler = region_headings(
      Region{}, [&] { return region; }, kUTurn, headings, 0.5);
  planner::PlannerConfig config;
  config.connection = planner::Connection::kRrt;
  planner::TreePlanner rrt(region, car, config);
  planner::UniformSampler uniform(region);
  core::Rng rng(seed);
  return rrt
      .solve(kUTurn, uniform, rng, planner::first_solution() | planner::iterations(20000),
             sampler.get())
      .iterations;
}

TEST(ConnectsInRegion, TheRegionsWayToTheGoalGuidesACarsHeadings) {
  const core::OccupancyGrid region = u_turn_region();
  std::vector<std::size_t> flow;
  std::vector<std::size_t> uniform;
  for (std::uint64_t seed = 1; seed <= 25; ++seed) {
    flow.push_back(iterations_to_join(region, RegionHeadings::kFlow, seed));
    uniform.push_back(iterations_to_join(region, RegionHeadings::kUniform, seed));
  }
  std::sort(flow.begin(), flow.end());
  std::sort(uniform.begin(), uniform.end());
  // The medians: headings along the way join the two ends in fewer iterations.
  EXPECT_LT(static_cast<double>(flow[12]), 0.9 * static_cast<double>(uniform[12]))
      << flow[12] << " against " << uniform[12];
}

TEST(RegionHeadings, OwnTakesTheRegionsHistogramFlowAndUniformIgnoreIt) {
  const core::OccupancyGrid region = u_turn_region();
  Region with_histogram;
  with_histogram.weight = core::Grid<float>(region.width(), region.height(), 1.0f);
  with_histogram.heading_bins = 4;
  with_histogram.heading_weight.assign(region.width() * region.height() * 4, 1.0f);
  int maps_made = 0;  // the region's map is made for the flow alone
  const auto is = [&](const Region& r, RegionHeadings h, const auto* type) {
    const auto make_map = [&] {
      ++maps_made;
      return region;
    };
    const auto sampler = region_headings(r, make_map, kUTurn, h, 0.5);
    return dynamic_cast<decltype(type)>(sampler.get()) != nullptr;
  };
  const auto* histogram = static_cast<const planner::HistogramHeading*>(nullptr);
  const auto* flow = static_cast<const planner::FlowHeading*>(nullptr);
  const auto* uniform = static_cast<const planner::UniformHeading*>(nullptr);
  EXPECT_TRUE(is(with_histogram, RegionHeadings::kOwn, histogram));
  EXPECT_TRUE(is(with_histogram, RegionHeadings::kFlow, flow));
  EXPECT_TRUE(is(with_histogram, RegionHeadings::kUniform, uniform));
  EXPECT_TRUE(is(Region{}, RegionHeadings::kOwn, flow));
  EXPECT_TRUE(is(Region{}, RegionHeadings::kFlow, flow));
  EXPECT_TRUE(is(Region{}, RegionHeadings::kUniform, uniform));
  EXPECT_EQ(maps_made, 3);
}

TEST(ConnectRegion, BridgesABrokenRegionThroughFreeSpaceOnly) {
  for (const auto& fixture : {testing::fixture_single_wall(), testing::fixture_narrow_passage(),
                              testing::fixture_bugtrap(), testing::fixture_empty()}) {
    const planner::Problem problem{fixture.start, fixture.goal};
    // A region that holds the start's column alone.
    core::Grid<float> weight(fixture.map.width(), fixture.map.height(), 0.0f);
    for (int y = 0; y < fixture.map.height(); ++y) {
      const int x = static_cast<int>(fixture.start.x);
      if (!fixture.map.occupied(x, y)) weight(x, y) = 1.0f;
    }
    ASSERT_FALSE(joined(region_map(fixture.map, weight, problem, 0), problem.start.point(),
                        problem.goal.point()));
    const std::size_t before = count_positive(weight);
    const std::size_t added = connect_region(weight, fixture.map, problem, 0);
    EXPECT_GT(added, 0u);
    EXPECT_EQ(count_positive(weight), before + added);
    const core::OccupancyGrid region = region_map(fixture.map, weight, problem, 0);
    EXPECT_TRUE(joined(region, problem.start.point(), problem.goal.point()));
    EXPECT_TRUE(connects_in_region(region, problem, 20000, 1));
    for (int y = 0; y < fixture.map.height(); ++y) {
      for (int x = 0; x < fixture.map.width(); ++x) {
        if (fixture.map.occupied(x, y)) {
          EXPECT_EQ(weight(x, y), 0.0f) << x << "," << y;
        }
      }
    }
    // Joined now: a second call adds nothing.
    EXPECT_EQ(connect_region(weight, fixture.map, problem, 0), 0u);
  }
}

TEST(ConnectRegion, NeverCrossesADiagonalGapAndLeavesUnreachableGoalsAlone) {
  // The only way across is a diagonal slip between two obstacle pixels, which the collision rule
  // forbids.
  const auto m = testing::ascii_map({
      "####S...",
      "...#....",
      "...#....",
      "####....",
      "....####",
      "....#...",
      "G...#...",
  });
  core::Grid<float> weight(m.map.width(), m.map.height(), 0.0f);
  EXPECT_EQ(connect_region(weight, m.map, {m.start, m.goal}, 0), 0u);
  EXPECT_EQ(count_positive(weight), 0u);
  const auto enclosed = testing::fixture_enclosed_goal();
  core::Grid<float> w2(enclosed.map.width(), enclosed.map.height(), 0.0f);
  EXPECT_EQ(connect_region(w2, enclosed.map, {enclosed.start, enclosed.goal}, 0), 0u);
}

TEST(ConnectRegion, DiscsCountAsInside) {
  const auto m = testing::fixture_empty();  // 16 x 8, start and goal in opposite corners
  core::Grid<float> weight(m.map.width(), m.map.height(), 0.0f);
  // Discs so large that they overlap: already joined.
  EXPECT_EQ(connect_region(weight, m.map, {m.start, m.goal}, 9.0), 0u);
  EXPECT_GT(connect_region(weight, m.map, {m.start, m.goal}, 1.0), 0u);
}

// Bellman-Ford over the same 8-connected moves: the oracle of grid_distances.
std::vector<float> brute_distances(const core::OccupancyGrid& map, int x0, int y0) {
  const int w = map.width();
  const int h = map.height();
  std::vector<float> d(static_cast<std::size_t>(w) * h, std::numeric_limits<float>::infinity());
  if (map.occupied(x0, y0)) return d;
  d[static_cast<std::size_t>(y0) * w + x0] = 0;
  for (bool changed = true; changed;) {
    changed = false;
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        if (map.occupied(x, y)) continue;
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            const int nx = x + dx;
            const int ny = y + dy;
            if ((dx == 0 && dy == 0) || map.occupied(nx, ny)) continue;
            if (dx != 0 && dy != 0 && (map.occupied(nx, y) || map.occupied(x, ny))) continue;
            const float step = dx != 0 && dy != 0 ? 1.41421356f : 1.0f;
            float& here = d[static_cast<std::size_t>(y) * w + x];
            const float there = d[static_cast<std::size_t>(ny) * w + nx] + step;
            if (there < here - 1e-6f) {
              here = there;
              changed = true;
            }
          }
        }
      }
    }
  }
  return d;
}

TEST(Corridor, GridDistancesMatchBruteForce) {
  for (const auto& f : {testing::fixture_bugtrap(), testing::fixture_narrow_passage(),
                        testing::fixture_enclosed_goal()}) {
    const int x = static_cast<int>(f.start.x);
    const int y = static_cast<int>(f.start.y);
    const std::vector<float> fast = core::grid_distances(f.map, x, y);
    const std::vector<float> slow = brute_distances(f.map, x, y);
    ASSERT_EQ(fast.size(), slow.size());
    for (std::size_t i = 0; i < fast.size(); ++i) {
      if (std::isinf(slow[i])) {
        EXPECT_TRUE(std::isinf(fast[i])) << i;
      } else {
        EXPECT_NEAR(fast[i], slow[i], 1e-4) << i;
      }
    }
  }
}

TEST(Corridor, HoldsTheOptimalPathAndJoinsStartAndGoal) {
  for (const auto& f : {testing::fixture_bugtrap(), testing::fixture_narrow_passage(),
                        testing::fixture_single_wall()}) {
    const planner::Problem problem{f.start, f.goal};
    CorridorSource corridor(CorridorOptions{0.1});
    const Region r = corridor.region(f.map, problem);
    const core::OccupancyGrid region = region_map(f.map, r.weight, problem, 0);
    EXPECT_TRUE(joined(region, problem.start.point(), problem.goal.point()));
    // Narrower than the free space (it is a corridor, not everything).
    EXPECT_LT(count_positive(r.weight), f.map.free_cell_count());
    // The exact optimal path's vertices lie in the region or touch it.
    const planner::OptimalPath optimum = planner::shortest_path(f.map, f.start, f.goal);
    ASSERT_TRUE(optimum.exists);
    for (const core::Point2 p : optimum.path) {
      bool near = false;
      for (const double dx : {-0.5, 0.0, 0.5}) {
        for (const double dy : {-0.5, 0.0, 0.5}) {
          near = near || !region.occupied(static_cast<int>(std::floor(p.x + dx)),
                                          static_cast<int>(std::floor(p.y + dy)));
        }
      }
      EXPECT_TRUE(near) << p.x << "," << p.y;
    }
  }
}

TEST(Corridor, AnUnreachableGoalGivesAnEmptyRegion) {
  const auto f = testing::fixture_enclosed_goal();
  CorridorSource corridor;
  EXPECT_EQ(count_positive(corridor.region(f.map, {f.start, f.goal}).weight), 0u);
}

}  // namespace
}  // namespace cganrrt::guided
