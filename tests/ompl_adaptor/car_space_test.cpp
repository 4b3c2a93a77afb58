// A car inside OMPL: the space's state and motion checks are our footprint checks along the curves
// OMPL drives, and OMPL's RRT* on it plans paths that pass our independent dense check.
#include "cganrrt/ompl_adaptor/car_space.hpp"

#include <gtest/gtest.h>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>
#include <memory>
#include <vector>

#include "cganrrt/core/error.hpp"
#include "cganrrt/core/rng.hpp"
#include "cganrrt/planner/path_check.hpp"
#include "support/car_maps.hpp"

namespace cganrrt {
namespace {

namespace ob = ::ompl::base;
namespace og = ::ompl::geometric;
using planner::Pose2;
using planner::VehicleKind;

constexpr double kPi = 3.14159265358979323846;

class CarSpace : public ::testing::TestWithParam<VehicleKind> {};

TEST_P(CarSpace, StatesAndMotionsAreTheFootprintChecks) {
  const core::OccupancyGrid map = testing::two_walls_map();
  const planner::Vehicle v = testing::car(GetParam());
  const auto si = ompl_adaptor::make_car_space_information(map, v);
  const planner::FootprintChecker footprint(map, v.robot_radius);
  const planner::CarSteering steering(v.motion(), v.turning_radius);
  core::Rng rng(4);
  const auto pose = [&] {
    return Pose2{rng.uniform() * map.width(), rng.uniform() * map.height(),
                 (2 * rng.uniform() - 1) * kPi};
  };
  ob::ScopedState<> a(si->getStateSpace());
  ob::ScopedState<> b(si->getStateSpace());
  int states[2] = {0, 0};
  int motions[2] = {0, 0};
  for (int i = 0; i < 400; ++i) {
    const Pose2 p = pose();
    ompl_adaptor::set_pose(a.get(), p);
    ASSERT_EQ(si->isValid(a.get()), footprint.pose_free(p));
    ++states[footprint.pose_free(p)];
    if (!footprint.pose_free(p)) continue;
    // A neighbour within a step or two of arc, as a planner's motions are.
    const Pose2 q{p.x + 12 * (rng.uniform() - 0.5), p.y + 12 * (rng.uniform() - 0.5), pose().yaw};
    ompl_adaptor::set_pose(b.get(), q);
    if (!si->isValid(b.get())) continue;
    const planner::Curve c = ompl_adaptor::car_curve(*si, v, a.get(), b.get());
    EXPECT_NEAR(c.length, steering.distance(p, q), 1e-6);  // OMPL's word is the shortest curve
    const bool free = footprint.curve_free(steering, p, c, c.length);
    ASSERT_EQ(si->checkMotion(a.get(), b.get()), free);
    ++motions[free];
  }
  // Both answers happen, so the comparisons test something.
  EXPECT_GT(states[0], 20);
  EXPECT_GT(states[1], 20);
  EXPECT_GT(motions[0], 5);
  EXPECT_GT(motions[1], 5);
}

TEST_P(CarSpace, OmplRrtStarPlansPathsThatPassOurCheck) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  ompl::RNG::setSeed(7);
  const core::OccupancyGrid map = testing::two_walls_map();
  const planner::Vehicle v = testing::car(GetParam());
  const auto si = ompl_adaptor::make_car_space_information(map, v);
  const Pose2 start{10, 50, -kPi / 2};
  const Pose2 goal{70, 10, 0};
  ob::ScopedState<> s(si->getStateSpace());
  ob::ScopedState<> g(si->getStateSpace());
  ompl_adaptor::set_pose(s.get(), start);
  ompl_adaptor::set_pose(g.get(), goal);
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(s, g, 1e-3);
  pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
  og::RRTstar rrt(si);
  rrt.setRange(6.0);
  rrt.setProblemDefinition(pdef);
  rrt.setup();
  // The first solution, within a budget of iterations rather than of time, so that a loaded
  // machine gets as far.
  bool found = false;
  pdef->setIntermediateSolutionCallback([&](const ob::Planner*,
                                            const std::vector<const ob::State*>&,
                                            const ob::Cost&) { found = true; });
  const ob::PlannerStatus status = rrt.solve(
      ob::PlannerTerminationCondition([&] { return found || rrt.numIterations() >= 20000; }));
  ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);
  const auto& states = pdef->getSolutionPath()->as<og::PathGeometric>()->getStates();
  planner::PlanResult r;
  for (std::size_t i = 0; i < states.size(); ++i) {
    const Pose2 p = ompl_adaptor::to_pose(states[i]);
    r.path.push_back(p);
    if (i > 0) r.curves.push_back(ompl_adaptor::car_curve(*si, v, states[i - 1], states[i]));
  }
  const Pose2 end = ompl_adaptor::to_pose(states.back());
  EXPECT_LT(si->distance(states.back(), g.get()), 1e-3);
  const planner::CarSteering steering(v.motion(), v.turning_radius);
  EXPECT_EQ(planner::check_car_path(planner::dense_path(steering, r, 0.05),
                                    planner::ClearanceField(map), v, start, end, 0.05 + 1e-9),
            "");
}

INSTANTIATE_TEST_SUITE_P(BothCars, CarSpace,
                         ::testing::Values(VehicleKind::kDubins, VehicleKind::kReedsShepp),
                         [](const auto& info) {
                           return info.param == VehicleKind::kDubins ? "dubins" : "reeds_shepp";
                         });

TEST(CarSpaceOf, ThePointRobotIsRefused) {
  const core::OccupancyGrid map = testing::two_walls_map();
  EXPECT_THROW(ompl_adaptor::make_car_space_information(map, planner::Vehicle{}), core::Error);
}

}  // namespace
}  // namespace cganrrt
