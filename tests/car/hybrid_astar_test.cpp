// Hybrid-A* on small maps: every path passes the independent dense check and ends exactly at the
// goal pose; its heuristic never exceeds the cost an exhaustive (uniform-cost) search finds; a
// Reeds-Shepp car reverses out of a dead end that a Dubins car's search exhausts; a goal that no
// footprint-sized way reaches is found unreachable before any expansion; penalties and a region
// change the path.
#include "cganrrt/planner/hybrid_astar.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "cganrrt/core/enum.hpp"
#include "cganrrt/core/error.hpp"
#include "cganrrt/core/rng.hpp"
#include "cganrrt/planner/path_check.hpp"
#include "support/car_maps.hpp"

namespace cganrrt::planner {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kSpacing = 0.05;

using testing::car;
using testing::two_walls_map;

// 64 x 64 with a few blocks.
core::OccupancyGrid blocks_map() {
  core::OccupancyGrid map(64, 64);
  map.fill_rect(14, 10, 22, 30, true);
  map.fill_rect(36, 30, 50, 38, true);
  map.fill_rect(20, 44, 30, 56, true);
  map.update_clearance();
  return map;
}

std::string check(const HybridAStar& search, const PlanResult& r, const Vehicle& v,
                  const Pose2& start, const Pose2& goal) {
  return check_car_path(dense_path(search.steering(), r, kSpacing), search.checker().clearance(), v,
                        start, goal, kSpacing + 1e-9);
}

// A free pose drawn uniformly.
Pose2 free_pose(const HybridAStar& search, const core::OccupancyGrid& map, core::Rng& rng) {
  for (;;) {
    const Pose2 p{rng.uniform() * map.width(), rng.uniform() * map.height(),
                  (2 * rng.uniform() - 1) * kPi};
    if (search.checker().pose_free(p)) return p;
  }
}

class HybridAStarPaths : public ::testing::TestWithParam<VehicleKind> {};

TEST_P(HybridAStarPaths, EveryPathPassesTheDenseCheckAndEndsAtTheGoalPose) {
  const core::OccupancyGrid map = two_walls_map();
  const Vehicle v = car(GetParam());
  const Pose2 start{10, 50, -kPi / 2};
  const Pose2 goal{70, 10, 0};
  HybridAStar s(map, v, SearchConfig{});
  const PlanResult r = s.solve(start, goal, iterations(200000));
  ASSERT_EQ(r.status, PlanStatus::kSolved);
  EXPECT_EQ(check(s, r, v, start, goal), "");
  // The length is the curves' and at least the obstacle-free curve's.
  double length = 0;
  for (const Curve& c : r.curves) length += c.length;
  EXPECT_NEAR(r.length, length, 1e-9);
  EXPECT_GE(r.length, s.steering().distance(start, goal) - 1e-9);
  ASSERT_TRUE(r.first_solution.has_value());
  EXPECT_NEAR(r.first_solution->length, r.length, 1e-9);
  EXPECT_GT(r.iterations, 0u);
  EXPECT_GT(s.stats().analytic_tries, 0u);
}

TEST_P(HybridAStarPaths, RandomProblemsGiveValidPathsAndTheSameResultTwice) {
  const core::OccupancyGrid map = blocks_map();
  const Vehicle v = car(GetParam(), 8, 1.5);
  HybridAStar s(map, v, SearchConfig{});
  core::Rng rng(7);
  int solved = 0;
  for (int i = 0; i < 12; ++i) {
    const Pose2 start = free_pose(s, map, rng);
    const Pose2 goal = free_pose(s, map, rng);
    const PlanResult r = s.solve(start, goal, iterations(100000));
    if (r.status != PlanStatus::kSolved) {
      EXPECT_TRUE(r.status == PlanStatus::kExhausted || r.status == PlanStatus::kTimeout)
          << core::enum_name(r.status);
      continue;
    }
    ++solved;
    EXPECT_EQ(check(s, r, v, start, goal), "") << "problem " << i;
    // A necessary condition: the footprint cells join what the search joined.
    EXPECT_TRUE(footprint_may_join(footprint_cells(s.checker().clearance(), v.robot_radius, 2),
                                   start.point(), goal.point()));
    const PlanResult again = s.solve(start, goal, iterations(100000));
    EXPECT_EQ(again.length, r.length);
    EXPECT_EQ(again.iterations, r.iterations);
  }
  EXPECT_GE(solved, GetParam() == VehicleKind::kReedsShepp ? 12 : 6);
}

INSTANTIATE_TEST_SUITE_P(Cars, HybridAStarPaths,
                         ::testing::Values(VehicleKind::kDubins, VehicleKind::kReedsShepp),
                         [](const auto& case_info) {
                           std::string n(core::enum_name(case_info.param));
                           for (char& ch : n) ch = ch == '-' ? '_' : ch;
                           return n;
                         });

// The oracle: a uniform-cost search (weight 0) to optimality, exhaustive over the search's own
// model. The heuristic at the start must not exceed the cost it finds.
TEST(HybridAStarHeuristic, IsAdmissibleAgainstAnExhaustiveSearch) {
  for (const VehicleKind kind : {VehicleKind::kReedsShepp, VehicleKind::kDubins}) {
    const core::OccupancyGrid map = blocks_map();
    const Vehicle v = car(kind, 6, 1.5);
    SearchConfig exhaustive;
    exhaustive.heading_bins = 24;
    exhaustive.goal = SearchGoal::kOptimal;
    exhaustive.heuristic_weight = 0;
    HybridAStar oracle(map, v, exhaustive);
    core::Rng rng(11);
    int compared = 0;
    double tightest = 0;
    for (int i = 0; i < 10; ++i) {
      const Pose2 start = free_pose(oracle, map, rng);
      const Pose2 goal = free_pose(oracle, map, rng);
      const PlanResult r = oracle.solve(start, goal, iterations(2000000));
      if (r.status != PlanStatus::kSolved) continue;
      ++compared;
      const double h = oracle.heuristic(start);
      EXPECT_LE(h, r.length + 1e-9) << core::enum_name(kind) << " problem " << i;
      tightest = std::max(tightest, h / r.length);
    }
    EXPECT_GE(compared, 6) << core::enum_name(kind);
    EXPECT_GT(tightest, 0.5) << "the heuristic says nothing";
  }
}

TEST(HybridAStarHeuristic, SeesWallsThatTheSteeringDistanceDoesNot) {
  const core::OccupancyGrid map = two_walls_map();
  const Vehicle v = car(VehicleKind::kReedsShepp);
  HybridAStar s(map, v, SearchConfig{});
  const Pose2 start{10, 10, 0};
  const Pose2 goal{40, 10, 0};
  ASSERT_EQ(s.solve(start, goal, iterations(200000)).status, PlanStatus::kSolved);
  // Around the first wall's free end at y = 38: far more than the 30 px between them.
  EXPECT_GT(s.heuristic(start), 55.0);
  EXPECT_LT(s.steering().distance(start, goal), 31.0);
}

Pose2 deep_in_dead_end() { return {70, 24, 0}; }
Pose2 room_goal() { return {15, 24, kPi}; }

TEST(HybridAStarDeadEnd, ReedsSheppReversesOutAndDubinsExhausts) {
  const core::OccupancyGrid map = testing::dead_end_map();
  const Vehicle rs = car(VehicleKind::kReedsShepp);
  HybridAStar search(map, rs, SearchConfig{});
  const PlanResult r = search.solve(deep_in_dead_end(), room_goal(), iterations(200000));
  ASSERT_EQ(r.status, PlanStatus::kSolved);
  const auto dense = dense_path(search.steering(), r, kSpacing);
  EXPECT_EQ(check_car_path(dense, search.checker().clearance(), rs, deep_in_dead_end(), room_goal(),
                           kSpacing + 1e-9),
            "");
  int reversing = 0;
  for (const DensePose& d : dense) reversing += d.gear < 0;
  EXPECT_GT(reversing * kSpacing, 20.0);

  HybridAStar dubins(map, car(VehicleKind::kDubins), SearchConfig{});
  const PlanResult d = dubins.solve(deep_in_dead_end(), room_goal(), iterations(200000));
  EXPECT_EQ(d.status, PlanStatus::kExhausted);
  EXPECT_LT(d.iterations, 200000u);
}

TEST(HybridAStarUnreachable, AGapNarrowerThanTheFootprintIsFoundBeforeSearching) {
  core::OccupancyGrid map(60, 40);
  map.fill_rect(28, 0, 32, 40, true);
  map.fill_rect(28, 18, 32, 21, false);  // a 3 px gap: a disc of radius 2 cannot pass
  map.update_clearance();
  HybridAStar s(map, car(VehicleKind::kReedsShepp), SearchConfig{});
  const PlanResult r = s.solve({10, 20, 0}, {50, 20, 0}, iterations(200000));
  EXPECT_EQ(r.status, PlanStatus::kUnreachable);
  EXPECT_EQ(r.iterations, 0u);
  const ClearanceField field(map);
  EXPECT_FALSE(footprint_may_join(footprint_cells(field, 2, 2), {10, 20}, {50, 20}));
  EXPECT_TRUE(footprint_may_join(footprint_cells(field, 1, 2), {10, 20}, {50, 20}));
  EXPECT_TRUE(footprint_may_join(footprint_cells(field, 1, 1), {10, 20}, {50, 20}));
  // A smaller footprint passes it.
  HybridAStar thin(map, car(VehicleKind::kReedsShepp, 10, 1), SearchConfig{});
  EXPECT_EQ(thin.solve({10, 20, 0}, {50, 20, 0}, iterations(200000)).status, PlanStatus::kSolved);
}

TEST(HybridAStarBudget, EndsByItsBudgetWithAStatus) {
  const core::OccupancyGrid map = testing::dead_end_map();
  HybridAStar s(map, car(VehicleKind::kReedsShepp), SearchConfig{});
  const PlanResult r = s.solve(deep_in_dead_end(), room_goal(), iterations(5));
  EXPECT_EQ(r.status, PlanStatus::kTimeout);
  EXPECT_EQ(r.iterations, 5u);
  EXPECT_EQ(s.solve({200, 24, 0}, room_goal(), iterations(5)).status, PlanStatus::kInvalidStart);
  EXPECT_EQ(s.solve(room_goal(), {85, 24, 0}, iterations(5)).status, PlanStatus::kInvalidGoal);
}

// A goal 20 px behind the car: the shortest way backs straight there; with reversing five times
// dearer and a gear change costing 20 px, the search turns round forward instead.
TEST(HybridAStarPenalties, AReversePenaltyReversesLess) {
  const core::OccupancyGrid map(80, 60);
  const Vehicle v = car(VehicleKind::kReedsShepp);
  const Pose2 start{40, 30, 0};
  const Pose2 goal{20, 30, 0};
  const auto reverse_px = [&](double penalty) {
    SearchConfig c;
    c.reverse_penalty = penalty;
    c.gear_change_penalty = penalty > 1 ? 20 : 0;
    HybridAStar s(map, v, c);
    const PlanResult r = s.solve(start, goal, iterations(200000));
    EXPECT_EQ(r.status, PlanStatus::kSolved);
    EXPECT_EQ(check(s, r, v, start, goal), "");
    double reverse = 0;
    for (const Curve& curve : r.curves) {
      for (std::size_t i = 0; i < curve.count; ++i) {
        reverse += std::max(0.0, -curve.segments[i].length);
      }
    }
    return reverse;
  };
  const double free_reverse = reverse_px(1.0);
  const double penalised = reverse_px(5.0);
  EXPECT_GT(free_reverse, 19.0);
  EXPECT_LT(penalised, 5.0);
}

// A 100 x 64 map with a block in its middle: a short way round above it, a longer one below.
core::OccupancyGrid block_map() {
  core::OccupancyGrid map(100, 64);
  map.fill_rect(35, 22, 65, 46, true);
  map.update_clearance();
  return map;
}

double mean_y(const PlanResult& r) {
  double sum = 0;
  for (const Pose2& p : r.path) sum += p.y;
  return sum / static_cast<double>(r.path.size());
}

// A block with a short way round above it and a longer one below: the search takes the short
// way, and with a region that holds only the long way (and the two ends) it takes the region's,
// within region_weight of the short way's length; a region of another size is refused.
TEST(HybridAStarRegion, ARegionTurnsTheSearchOntoItsWay) {
  const core::OccupancyGrid map = block_map();
  const Vehicle v = car(VehicleKind::kReedsShepp);
  const Pose2 start{10, 30, 0};
  const Pose2 goal{90, 30, 0};
  core::Grid<float> below(map.width(), map.height(), 0.0f);
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) below(x, y) = (y >= 46 || x < 20 || x >= 80) ? 1.f : 0.f;
  }
  SearchConfig c;
  c.region_weight = 3.0;
  HybridAStar s(map, v, c);
  const PlanResult plain = s.solve(start, goal, iterations(200000));
  ASSERT_EQ(plain.status, PlanStatus::kSolved);
  EXPECT_LT(mean_y(plain), 26.0);  // above the block
  const PlanResult guided = s.solve(start, goal, iterations(200000), &below);
  ASSERT_EQ(guided.status, PlanStatus::kSolved);
  EXPECT_EQ(check(s, guided, v, start, goal), "");
  EXPECT_GT(mean_y(guided), 40.0);  // below it
  EXPECT_GT(guided.length, plain.length);
  EXPECT_LE(guided.length, c.region_weight * plain.length);
  const core::Grid<float> small(50, 32, 1.0f);
  EXPECT_THROW(s.solve(start, goal, iterations(10), &small), core::Error);
}

// The same block, with a region that holds both ways but headings that point west above it and
// east below it: heading east, the search takes the way below, where its headings are the
// region's; the headings' size is checked.
TEST(HybridAStarRegion, TheRegionsHeadingsTurnTheSearchOntoTheirWay) {
  const core::OccupancyGrid map = block_map();
  const Vehicle v = car(VehicleKind::kReedsShepp);
  const Pose2 start{10, 30, 0};
  const Pose2 goal{90, 30, 0};
  const core::Grid<float> region(map.width(), map.height(), 1.0f);
  constexpr int kBins = 8;
  std::vector<float> headings(region.size() * kBins, 0.0f);
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 20; x < 80; ++x) {
      headings[(static_cast<std::size_t>(y) * map.width() + x) * kBins + (y < 22 ? 4 : 0)] = 1.f;
    }
  }
  SearchConfig c;
  c.region_weight = 3.0;
  HybridAStar s(map, v, c);
  SearchGuidance g;
  g.region = &region;
  const PlanResult pixels = s.solve(start, goal, iterations(200000), g);
  ASSERT_EQ(pixels.status, PlanStatus::kSolved);
  EXPECT_LT(mean_y(pixels), 26.0);  // the whole map is the region: the short way, above
  g.heading_bins = kBins;
  g.heading_weight = &headings;
  const PlanResult guided = s.solve(start, goal, iterations(200000), g);
  ASSERT_EQ(guided.status, PlanStatus::kSolved);
  EXPECT_EQ(check(s, guided, v, start, goal), "");
  EXPECT_GT(mean_y(guided), 40.0);  // below the block, heading east
  EXPECT_LE(guided.length, c.region_weight * pixels.length);
  const std::vector<float> short_headings(region.size(), 1.0f);
  g.heading_weight = &short_headings;
  EXPECT_THROW(s.solve(start, goal, iterations(10), g), core::Error);
}

TEST(HybridAStarConfig, RefusesBadValues) {
  const core::OccupancyGrid map = two_walls_map();
  SearchConfig c;
  c.reverse_penalty = 0.5;
  EXPECT_THROW(HybridAStar(map, car(VehicleKind::kReedsShepp), c), core::Error);
  EXPECT_THROW(HybridAStar(map, Vehicle{}, SearchConfig{}), core::Error);
  c = SearchConfig{};
  c.heading_bins = 4;
  EXPECT_THROW(HybridAStar(map, car(VehicleKind::kDubins), c), core::Error);
  c = SearchConfig{};
  c.region_weight = -1;
  EXPECT_THROW(HybridAStar(map, car(VehicleKind::kDubins), c), core::Error);
}

}  // namespace
}  // namespace cganrrt::planner
