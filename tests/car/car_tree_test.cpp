// What only a car's tree does (the conformance suite, tests/planner, checks what every space
// does): a goal yaw tolerance, a clearance field shared between planners, and a Reeds-Shepp car
// backing out of a dead end that a Dubins car cannot leave.
#include "cganrrt/planner/tree_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <tuple>

#include "cganrrt/core/enum.hpp"
#include "cganrrt/core/error.hpp"
#include "cganrrt/core/rng.hpp"
#include "cganrrt/planner/path_check.hpp"
#include "support/car_maps.hpp"

namespace cganrrt::planner {
namespace {

constexpr double kPi = 3.14159265358979323846;

using testing::car;
using testing::dead_end_map;
using testing::two_walls_map;

struct Case {
  VehicleKind kind;
  Connection connection;
  bool informed;
};

std::string name_of(const Case& c) {
  std::string n = std::string(core::enum_name(c.kind)) + "_" +
                  std::string(core::enum_name(c.connection)) + (c.informed ? "_informed" : "");
  for (char& ch : n) ch = ch == '-' ? '_' : ch;
  return n;
}

std::shared_ptr<Sampler> sampler_for(const core::OccupancyGrid& map, bool informed) {
  Guidance g;
  g.informed = informed;
  return make_sampler(map, g);
}

class CarTrees : public ::testing::TestWithParam<Case> {
 protected:
  PlanResult run(const core::OccupancyGrid& map, const Pose2& start, const Pose2& goal,
                 std::uint64_t seed, std::size_t budget, TreePlanner** out = nullptr,
                 double goal_yaw_tolerance = 0.0,
                 std::shared_ptr<const ClearanceField> clearance = nullptr) {
    PlannerConfig config;
    config.connection = GetParam().connection;
    config.goal_yaw_tolerance = goal_yaw_tolerance;
    planner_ = std::make_unique<TreePlanner>(map, car(GetParam().kind), config, clearance);
    const auto sampler = sampler_for(map, GetParam().informed);
    core::Rng rng(seed);
    if (out != nullptr) *out = planner_.get();
    return planner_->solve({start, goal}, *sampler, rng, iterations(budget));
  }
  std::unique_ptr<TreePlanner> planner_;
};

// A goal yaw tolerance widens the goal to a set: the same seed grows the same tree, so the run
// with it solves no later and ends no longer, inside the set (goal_radius 3 px, 10 degrees), and
// without it the path ends exactly at the goal pose.
TEST_P(CarTrees, AGoalYawToleranceEndsInsideTheGoalSetNoLater) {
  const core::OccupancyGrid map = two_walls_map();
  const Pose2 start{10, 50, -kPi / 2};
  const Pose2 goal{70, 10, 0};
  const PlanResult exact = run(map, start, goal, 5, 4000);
  TreePlanner* planner = nullptr;
  const PlanResult loose = run(map, start, goal, 5, 4000, &planner, 10.0);
  ASSERT_EQ(exact.status, PlanStatus::kSolved) << name_of(GetParam());
  ASSERT_EQ(loose.status, PlanStatus::kSolved) << name_of(GetParam());
  EXPECT_LE(loose.first_solution->iteration, exact.first_solution->iteration);
  EXPECT_LE(loose.length, exact.length + 1e-9);
  EXPECT_EQ(exact.path.back().point(), goal.point());
  EXPECT_DOUBLE_EQ(exact.path.back().yaw, goal.yaw);
  EXPECT_LE(core::distance(loose.path.back().point(), goal.point()), 3.0 + 1e-9);
  EXPECT_LE(std::fabs(wrap_angle(loose.path.back().yaw - goal.yaw)), 10 * kPi / 180 + 1e-9);
  const auto dense = dense_path(planner->steering(), loose, 0.05);
  const Pose2 end = loose.path.back();
  EXPECT_EQ(
      check_car_path(dense, planner->clearance(), car(GetParam().kind), start, end, 0.05 + 1e-9),
      "");
}

TEST_P(CarTrees, ASharedClearanceFieldGivesTheSameRun) {
  const core::OccupancyGrid map = two_walls_map();
  const Pose2 start{10, 50, 0};
  const Pose2 goal{70, 10, kPi};
  const PlanResult own = run(map, start, goal, 8, 3000);
  const auto field = std::make_shared<const ClearanceField>(map);
  for (int i = 0; i < 2; ++i) {
    TreePlanner* shared = nullptr;
    const PlanResult r = run(map, start, goal, 8, 3000, &shared, 0.0, field);
    EXPECT_EQ(r.status, own.status);
    EXPECT_EQ(r.nodes, own.nodes);
    EXPECT_EQ(r.length, own.length);
    EXPECT_EQ(&shared->clearance(), field.get());
  }
  const core::OccupancyGrid copy = two_walls_map();
  EXPECT_THROW(run(copy, start, goal, 8, 3000, nullptr, 0.0, field), core::Error);
}

INSTANTIATE_TEST_SUITE_P(
    Every, CarTrees,
    ::testing::Values(Case{VehicleKind::kDubins, Connection::kRrt, false},
                      Case{VehicleKind::kDubins, Connection::kRrtStar, false},
                      Case{VehicleKind::kDubins, Connection::kRrtStar, true},
                      Case{VehicleKind::kReedsShepp, Connection::kRrt, false},
                      Case{VehicleKind::kReedsShepp, Connection::kRrtStar, false},
                      Case{VehicleKind::kReedsShepp, Connection::kRrtStar, true}),
    [](const auto& case_info) { return name_of(case_info.param); });

PlanResult dead_end(VehicleKind kind, std::size_t budget, std::unique_ptr<TreePlanner>& planner,
                    const core::OccupancyGrid& map) {
  PlannerConfig config;
  planner = std::make_unique<TreePlanner>(map, car(kind), config);
  const auto sampler = sampler_for(map, false);
  core::Rng rng(2);
  // Deep in the corridor, facing its closed end; the goal in the room, facing away from it.
  return planner->solve({{70, 24, 0}, {15, 24, kPi}}, *sampler, rng, iterations(budget));
}

TEST(CarDeadEnd, ReedsSheppBacksOutAndDubinsCannotLeave) {
  const core::OccupancyGrid map = dead_end_map();
  std::unique_ptr<TreePlanner> planner;
  const PlanResult rs = dead_end(VehicleKind::kReedsShepp, 8000, planner, map);
  ASSERT_EQ(rs.status, PlanStatus::kSolved);
  const auto dense = dense_path(planner->steering(), rs, 0.05);
  EXPECT_EQ(check_car_path(dense, planner->clearance(), car(VehicleKind::kReedsShepp), {70, 24, 0},
                           {15, 24, kPi}, 0.05 + 1e-9),
            "");
  int reversing = 0;
  for (const DensePose& d : dense) reversing += d.gear < 0;
  EXPECT_GT(reversing * 0.05, 20.0);  // it backs out of the corridor: over 20 px in reverse
  const PlanResult dubins = dead_end(VehicleKind::kDubins, 5000, planner, map);
  EXPECT_EQ(dubins.status, PlanStatus::kTimeout);
  EXPECT_EQ(dubins.iterations, 5000u);
}

}  // namespace
}  // namespace cganrrt::planner
