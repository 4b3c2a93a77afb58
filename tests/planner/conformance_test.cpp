// Every planner x state space x sampler: the point robot on the small fixture maps, both cars on
// small car maps. Paths pass the independent check (the point's exact cell test; a car's dense
// footprint check, tests/car/path_check_test), end exactly at the goal and are never shorter than
// a lower bound (the exact optimum; a car's curve ignoring obstacles); RRT* costs never increase;
// the same seed grows the same tree; an unreachable goal ends by its budget with a status. Cars
// also get RRT*'s convergence on an empty map and their neighbour queries against brute force.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <set>
#include <string>
#include <tuple>

#include "cganrrt/core/enum.hpp"
#include "cganrrt/core/rng.hpp"
#include "cganrrt/planner/optimum.hpp"
#include "cganrrt/planner/path_check.hpp"
#include "cganrrt/planner/space_tree.hpp"
#include "cganrrt/planner/tree_planner.hpp"
#include "support/ascii_map.hpp"
#include "support/car_maps.hpp"

namespace cganrrt::planner {
namespace {

constexpr double kPi = 3.14159265358979323846;
// RRT*'s iterations in ComesWithinFivePercentOfTheShortestCurveOnAnEmptyMap.
constexpr std::size_t kCarConvergence = 10000;

enum class SamplerKind { kUniform, kHeatmap, kMixture, kInformed };

std::shared_ptr<Sampler> make_sampler(SamplerKind kind, const core::OccupancyGrid& map) {
  // The heatmap favours a band around the middle rows five to one over the rest of the free
  // space: a guide that is partly wrong.
  core::Grid<float> heat(map.width(), map.height(), 0.0f);
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      if (!map.occupied(x, y)) heat(x, y) = std::abs(y - map.height() / 2) <= 2 ? 5.0f : 1.0f;
    }
  }
  switch (kind) {
    case SamplerKind::kUniform:
      return std::make_unique<UniformSampler>(map);
    case SamplerKind::kHeatmap:
      return std::make_unique<HeatmapSampler>(heat);
    case SamplerKind::kMixture:
      return std::make_unique<MixtureSampler>(
          std::vector<MixtureSampler::Component>{{0.5, std::make_shared<HeatmapSampler>(heat)},
                                                 {0.5, std::make_shared<UniformSampler>(map)}});
    case SamplerKind::kInformed: {
      Guidance g;
      g.informed = true;
      return make_sampler(map, g);
    }
  }
  return nullptr;
}

// A problem on a map of one space's test set.
struct World {
  std::string name;
  core::OccupancyGrid map;
  Problem problem;
};

World world_of(std::string name, const testing::AsciiMap& m) {
  return {std::move(name), m.map, {m.start, m.goal}};
}
World car_world(std::string name, core::OccupancyGrid map, Pose2 start, Pose2 goal) {
  return {std::move(name), std::move(map), {start, goal}};
}

Vehicle vehicle_of(VehicleKind kind) {
  return kind == VehicleKind::kHolonomic ? Vehicle{} : testing::car(kind);
}

core::OccupancyGrid open_map(int width, int height) {
  core::OccupancyGrid map(width, height);
  map.update_clearance();
  return map;
}

// The worlds every planner solves.
std::vector<World> solvable(VehicleKind kind) {
  if (kind == VehicleKind::kHolonomic) {
    return {world_of("empty", testing::fixture_empty()),
            world_of("single_wall", testing::fixture_single_wall()),
            world_of("narrow_passage", testing::fixture_narrow_passage()),
            world_of("bugtrap", testing::fixture_bugtrap())};
  }
  return {car_world("two_walls", testing::two_walls_map(), {10, 50, -kPi / 2}, {70, 10, 0}),
          car_world("open_turn_back", open_map(80, 60), {20, 30, 0}, {60, 20, kPi})};
}
// The world whose walls a planner improves its path around.
World winding(VehicleKind kind) {
  return kind == VehicleKind::kHolonomic ? world_of("bugtrap", testing::fixture_bugtrap())
                                         : solvable(kind)[0];
}
// A goal that no path reaches.
World unreachable(VehicleKind kind) {
  if (kind == VehicleKind::kHolonomic) {
    return world_of("enclosed_goal", testing::fixture_enclosed_goal());
  }
  core::OccupancyGrid map(60, 40);
  map.fill_rect(30, 0, 34, 40, true);
  map.update_clearance();
  return car_world("wall", std::move(map), {10, 20, 0}, {50, 20, 0});
}
// A start, then a goal, in collision.
std::pair<World, World> invalid_endpoints(VehicleKind kind) {
  if (kind == VehicleKind::kHolonomic) {
    auto g = testing::fixture_empty();
    g.goal = {100, 100};
    return {world_of("start_in_obstacle", testing::fixture_start_in_obstacle()),
            world_of("goal_outside", g)};
  }
  return {car_world("start_on_wall", testing::two_walls_map(), {24, 10, 0}, {70, 10, 0}),
          car_world("goal_on_edge", testing::two_walls_map(), {10, 10, 0}, {79, 30, 0})};
}

// Why a solved result is not a valid path of `world`'s problem (empty when it is), and its lower
// bound: the exact optimum, or a car's shortest curve ignoring obstacles.
std::string check_path(VehicleKind kind, const World& w, const PlanResult& r) {
  if (r.path.size() < 2) return "fewer than two points";
  if (kind == VehicleKind::kHolonomic) {
    if (r.path.front().point() != w.problem.start.point() ||
        r.path.back().point() != w.problem.goal.point())
      return "endpoints";
    if (!w.map.path_free(r.points())) return "in collision";
    if (std::fabs(core::path_length(r.points()) - r.length) > 1e-9) return "length";
    return "";
  }
  const Vehicle v = vehicle_of(kind);
  const CarSteering steering(v.motion(), v.turning_radius);
  double sum = 0;
  for (const Curve& c : r.curves) sum += c.length;
  if (std::fabs(sum - r.length) > 1e-9) return "length";
  return check_car_path(dense_path(steering, r, 0.05), ClearanceField(w.map), v, w.problem.start,
                        w.problem.goal, 0.05 + 1e-9);
}
double lower_bound(VehicleKind kind, const World& w) {
  if (kind == VehicleKind::kHolonomic) {
    return shortest_path(w.map, w.problem.start.point(), w.problem.goal.point()).length;
  }
  const Vehicle v = vehicle_of(kind);
  return CarSteering(v.motion(), v.turning_radius).distance(w.problem.start, w.problem.goal);
}

using Param = std::tuple<VehicleKind, Connection, SamplerKind>;

std::string param_name(const ::testing::TestParamInfo<Param>& param) {
  const char* samplers[] = {"uniform", "heatmap", "mixture", "informed"};
  std::string n = std::string(core::enum_name(std::get<0>(param.param))) + "_" +
                  std::string(core::enum_name(std::get<1>(param.param))) + "_" +
                  samplers[static_cast<int>(std::get<2>(param.param))];
  std::replace(n.begin(), n.end(), '-', '_');
  return n;
}

class Conformance : public ::testing::TestWithParam<Param> {
 protected:
  VehicleKind kind() const { return std::get<0>(GetParam()); }
  bool car() const { return kind() != VehicleKind::kHolonomic; }
  PlannerConfig config() const {
    PlannerConfig c;
    c.connection = std::get<1>(GetParam());
    if (!car()) {
      c.step_size = 2.0;
      c.goal_radius = 1.5;
    }
    return c;
  }
  // The budget and seeds that solve every solvable world (a car's runs cost more).
  std::size_t budget() const { return car() ? 12000 : 6000; }
  std::uint64_t seeds() const { return car() ? 2 : 3; }
  PlanResult run(const World& w, std::uint64_t seed, const Termination& stop) {
    planner_ = std::make_unique<TreePlanner>(w.map, vehicle_of(kind()), config());
    auto sampler = make_sampler(std::get<2>(GetParam()), w.map);
    core::Rng rng(seed);
    return planner_->solve(w.problem, *sampler, rng, stop);
  }
  std::unique_ptr<TreePlanner> planner_;
};

TEST_P(Conformance, SolvesWithPathsThatPassTheIndependentCheckNeverBelowTheBound) {
  for (const World& w : solvable(kind())) {
    const double bound = lower_bound(kind(), w);
    ASSERT_TRUE(std::isfinite(bound)) << w.name;
    for (std::uint64_t seed = 1; seed <= seeds(); ++seed) {
      const PlanResult r = run(w, seed, iterations(budget()));
      ASSERT_EQ(r.status, PlanStatus::kSolved) << w.name << " seed " << seed;
      EXPECT_EQ(check_path(kind(), w, r), "") << w.name << " seed " << seed;
      EXPECT_GE(r.length, bound - 1e-9) << w.name;
      ASSERT_TRUE(r.first_solution.has_value());
      EXPECT_LE(r.first_solution->iteration, r.iterations);
      EXPECT_EQ(r.iterations, budget());
    }
  }
}

TEST_P(Conformance, CostNeverIncreases) {
  const PlanResult r = run(winding(kind()), 9, iterations(8000));
  ASSERT_TRUE(r.first_solution.has_value());
  double last = r.first_solution->length;
  for (const auto& imp : r.improvements) {
    EXPECT_LT(imp.length, last);
    EXPECT_GE(imp.iteration, r.first_solution->iteration);
    last = imp.length;
  }
  EXPECT_DOUBLE_EQ(last, r.length);
  if (std::get<1>(GetParam()) == Connection::kRrtStar) {
    EXPECT_FALSE(r.improvements.empty());
  }
}

TEST_P(Conformance, SameSeedSameTree) {
  const World w = winding(kind());
  const auto tree_of = [&](std::uint64_t seed) {
    const PlanResult r = run(w, seed, iterations(3000));
    std::vector<std::tuple<double, double, NodeId, double>> nodes;
    const Tree& t = planner_->tree();
    for (NodeId v = 0; v < t.size(); ++v) {
      nodes.emplace_back(t.point(v).x, t.point(v).y, t.parent(v), t.cost(v));
    }
    return std::make_pair(r, nodes);
  };
  const auto [a, tree_a] = tree_of(5);
  const auto [b, tree_b] = tree_of(5);
  const auto [c, tree_c] = tree_of(6);
  EXPECT_EQ(tree_a, tree_b);
  EXPECT_EQ(a.path, b.path);
  EXPECT_EQ(a.length, b.length);
  EXPECT_NE(tree_a, tree_c);
}

TEST_P(Conformance, UnreachableGoalEndsByBudgetWithStatus) {
  const World w = unreachable(kind());
  const PlanResult r = run(w, 1, iterations(2000));
  EXPECT_EQ(r.status, PlanStatus::kTimeout);
  EXPECT_EQ(r.iterations, 2000u);
  EXPECT_TRUE(r.path.empty());
  EXPECT_FALSE(r.first_solution.has_value());
  const PlanResult timed = run(w, 1, seconds(0.05));
  EXPECT_EQ(timed.status, PlanStatus::kTimeout);
}

TEST_P(Conformance, APollThatSaysStopEndsTheRunWhereItIs) {
  std::size_t polls = 0;
  std::size_t nodes = 0;
  const auto poll = [&](const Progress& p) {
    nodes = p.nodes;
    return ++polls == 50;
  };
  const PlanResult r = run(unreachable(kind()), 1, iterations(100000) | polled(poll, 0.0));
  EXPECT_EQ(polls, 50u);
  EXPECT_LT(r.iterations, 100000u);
  EXPECT_GT(nodes, 1u);  // the loop passes its tree's size
  EXPECT_LE(nodes, r.nodes);
}

TEST_P(Conformance, InvalidEndpointsAreStatuses) {
  const auto [bad_start, bad_goal] = invalid_endpoints(kind());
  EXPECT_EQ(run(bad_start, 1, iterations(100)).status, PlanStatus::kInvalidStart);
  EXPECT_EQ(run(bad_goal, 1, iterations(100)).status, PlanStatus::kInvalidGoal);
}

INSTANTIATE_TEST_SUITE_P(
    EveryPlannerSpaceAndSampler, Conformance,
    ::testing::Combine(::testing::Values(VehicleKind::kHolonomic, VehicleKind::kDubins,
                                         VehicleKind::kReedsShepp),
                       ::testing::Values(Connection::kRrt, Connection::kRrtStar),
                       ::testing::Values(SamplerKind::kUniform, SamplerKind::kHeatmap,
                                         SamplerKind::kMixture, SamplerKind::kInformed)),
    param_name);

TEST(TreePlanner, UnboundedTerminationIsRefused) {
  const auto m = testing::fixture_empty();
  TreePlanner planner(m.map, PlannerConfig{});
  UniformSampler sampler(m.map);
  core::Rng rng(1);
  EXPECT_THROW(planner.solve({m.start, m.goal}, sampler, rng, first_solution()), core::Error);
}

TEST(TreePlanner, NeverBelowOptimumOnRandomMaps) {
  core::Rng maps(77);
  for (int trial = 0; trial < 25; ++trial) {
    core::OccupancyGrid map(48, 48);
    for (int k = 0; k < 8; ++k) {
      const int x = static_cast<int>(maps.below(44));
      const int y = static_cast<int>(maps.below(44));
      map.fill_rect(x, y, x + 2 + static_cast<int>(maps.below(10)),
                    y + 2 + static_cast<int>(maps.below(10)), true);
    }
    const core::Point2 s{2.5, 2.5};
    const core::Point2 g{45.5, 45.5};
    map.fill_rect(0, 0, 5, 5, false);
    map.fill_rect(43, 43, 48, 48, false);
    const OptimalPath optimum = shortest_path(map, s, g);
    if (!optimum.exists) continue;
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      PlannerConfig c;
      c.step_size = 3.0;
      TreePlanner planner(map, c);
      UniformSampler sampler(map);
      core::Rng rng(seed);
      const PlanResult r = planner.solve({s, g}, sampler, rng, iterations(20000));
      ASSERT_EQ(r.status, PlanStatus::kSolved);
      EXPECT_GE(r.length, optimum.length - 1e-9) << "trial " << trial << " seed " << seed;
      EXPECT_LT(r.length, optimum.length * 1.15) << "RRT* should get close";
      EXPECT_TRUE(map.path_free(r.points()));
    }
  }
}

// RRT* converges in a car's space: on an empty map its path is never shorter than the shortest
// curve and comes within 5% of it.
TEST(CarRrtStar, ComesWithinFivePercentOfTheShortestCurveOnAnEmptyMap) {
  for (const VehicleKind kind : {VehicleKind::kDubins, VehicleKind::kReedsShepp}) {
    const World w = car_world("open", open_map(60, 50), {12, 25, 0}, {40, 40, kPi / 2});
    const double bound = lower_bound(kind, w);
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
      TreePlanner planner(w.map, vehicle_of(kind), PlannerConfig{});
      UniformSampler sampler(w.map);
      core::Rng rng(seed);
      const PlanResult r = planner.solve(w.problem, sampler, rng, iterations(kCarConvergence));
      ASSERT_EQ(r.status, PlanStatus::kSolved);
      EXPECT_GE(r.length, bound - 1e-9) << core::enum_name(kind);
      EXPECT_LE(r.length, 1.05 * bound) << core::enum_name(kind) << " seed " << seed;
    }
  }
}

// A car tree's queries against brute force over every node: the neighbours are exactly the nodes
// whose bound is within the radius (the heading bins prune none of them), the bound is below the
// curve both ways, and nearest() is the shortest curve among the planar nearest candidates.
TEST(CarTree, NeighbourAndNearestQueriesMatchBruteForce) {
  for (const VehicleKind kind : {VehicleKind::kDubins, VehicleKind::kReedsShepp}) {
    const Vehicle v = vehicle_of(kind);
    const CarSpace space(CarSteering(v.motion(), v.turning_radius));
    CarTree tree(space, 100, 80);
    core::Rng rng(3);
    const auto pose = [&] {
      return Pose2{rng.uniform() * 100, rng.uniform() * 80, (2 * rng.uniform() - 1) * kPi};
    };
    tree.reset(pose());
    for (int i = 0; i < 1500; ++i) tree.add(pose(), 0, 0.0, Curve{});
    for (int query = 0; query < 60; ++query) {
      const Pose2 q = pose();
      for (const double radius : {3.0, 8.0, 20.0, 45.0}) {
        std::set<NodeId> got;
        tree.for_each_near(q, radius, [&](NodeId n, double bound) {
          got.insert(n);
          EXPECT_DOUBLE_EQ(bound, space.bound(tree.state(n), q));
        });
        std::set<NodeId> expected;
        for (NodeId n = 0; n < tree.tree().size(); ++n) {
          if (space.bound(tree.state(n), q) <= radius) expected.insert(n);
        }
        ASSERT_EQ(got, expected) << core::enum_name(kind) << " radius " << radius;
      }
      std::vector<std::pair<double, NodeId>> planar;
      double below = 0;
      for (NodeId n = 0; n < tree.tree().size(); ++n) {
        const Pose2 s = tree.state(n);
        planar.emplace_back(core::squared_distance(s.point(), q.point()), n);
        const double bound = space.bound(s, q);
        below = std::max({below, bound - space.edge(s, q).length, bound - space.edge(q, s).length});
      }
      EXPECT_LE(below, 1e-9) << "the bound exceeds a curve";
      std::sort(planar.begin(), planar.end());
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < CarTree::kNearestCandidates; ++i) {
        best = std::min(best, space.edge(tree.state(planar[i].second), q).length);
      }
      Curve to_q;
      const NodeId n = tree.nearest(q, to_q);
      EXPECT_DOUBLE_EQ(to_q.length, best);
      EXPECT_DOUBLE_EQ(space.edge(tree.state(n), q).length, to_q.length);
    }
  }
}

}  // namespace
}  // namespace cganrrt::planner
