// cganrrt inside OMPL: the space's motion checks are our exact ones, the region samplers draw the
// guidance share from the region and stay inside the informed set, and OMPL's BIT* plans with them.
#include <gtest/gtest.h>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/util/Console.h>

#include <cmath>
#include <memory>
#include <vector>

#include "cganrrt/core/rng.hpp"
#include "cganrrt/ompl_adaptor/ompl_adaptor.hpp"
#include "cganrrt/planner/tree_planner.hpp"
#include "support/ascii_map.hpp"

namespace cganrrt {
namespace {

namespace ob = ::ompl::base;
namespace og = ::ompl::geometric;
using ompl_adaptor::set_point;
using ompl_adaptor::to_point;

testing::AsciiMap wall_map() {
  return testing::ascii_map({
      "....................",
      ".S..................",
      "....................",
      "....................",
      "########.###########",
      "....................",
      "....................",
      "....................",
      "..................G.",
      "....................",
  });
}

// A region of one block of pixels: [x0, x1) x [y0, y1).
core::Grid<float> block(const core::OccupancyGrid& map, int x0, int y0, int x1, int y1) {
  core::Grid<float> w(map.width(), map.height(), 0.0f);
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) w(x, y) = 1.0f;
  }
  return w;
}

bool in_block(core::Point2 p, int x0, int y0, int x1, int y1) {
  return p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1;
}

ob::ProblemDefinitionPtr problem(const ob::SpaceInformationPtr& si, core::Point2 start,
                                 core::Point2 goal, const ob::OptimizationObjectivePtr& objective) {
  ob::ScopedState<> s(si->getStateSpace());
  ob::ScopedState<> g(si->getStateSpace());
  s[0] = start.x;
  s[1] = start.y;
  g[0] = goal.x;
  g[1] = goal.y;
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(s, g);
  pdef->setOptimizationObjective(objective);
  return pdef;
}

TEST(OmplAdaptor, MotionChecksAreTheExactSegmentChecks) {
  const auto m = wall_map();
  const auto si = ompl_adaptor::make_space_information(m.map);
  core::Rng rng(3);
  ob::State* a = si->allocState();
  ob::State* b = si->allocState();
  int blocked = 0;
  for (int i = 0; i < 2000; ++i) {
    const core::Point2 p{rng.uniform() * 20, rng.uniform() * 10};
    const core::Point2 q{rng.uniform() * 20, rng.uniform() * 10};
    set_point(a, p);
    set_point(b, q);
    const bool exact = m.map.segment_free(p, q);
    blocked += exact ? 0 : 1;
    ASSERT_EQ(si->checkMotion(a, b), exact) << p.x << "," << p.y << " -> " << q.x << "," << q.y;
    ASSERT_EQ(si->isValid(a), m.map.point_free(p));
  }
  EXPECT_GT(blocked, 200);  // the wall is crossed often: both answers are exercised
  si->freeState(a);
  si->freeState(b);
}

TEST(OmplAdaptor, StateSamplerDrawsTheShareFromTheRegion) {
  const auto m = wall_map();
  const auto si = ompl_adaptor::make_space_information(m.map);
  ::ompl::RNG::setSeed(5);
  const core::Grid<float> w = block(m.map, 2, 6, 4, 8);  // 4 of 200 pixels
  for (const double share : {0.0, 0.3, 1.0}) {
    const auto sampler =
        ompl_adaptor::region_sampler_allocator(w, share)(si->getStateSpace().get());
    ob::State* s = si->allocState();
    const int n = 20000;
    int inside = 0;
    for (int i = 0; i < n; ++i) {
      sampler->sampleUniform(s);
      inside += in_block(to_point(s), 2, 6, 4, 8) ? 1 : 0;
    }
    si->freeState(s);
    // Region draws land inside; uniform draws land inside with the block's area share.
    const double p = share + (1 - share) * 4.0 / 200.0;
    EXPECT_NEAR(inside / double(n), p, 4 * std::sqrt(p * (1 - p) / n) + 1e-9) << share;
  }
}

TEST(OmplAdaptor, OnACarsSpaceRegionDrawsArePosesWithAnyYaw) {
  const auto m = wall_map();
  for (const bool reverse : {false, true}) {
    ob::StateSpacePtr space =
        reverse ? ob::StateSpacePtr(std::make_shared<ob::ReedsSheppStateSpace>(4.0))
                : ob::StateSpacePtr(std::make_shared<ob::DubinsStateSpace>(4.0));
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0.0);
    bounds.setHigh(0, m.map.width());
    bounds.setHigh(1, m.map.height());
    space->as<ob::SE2StateSpace>()->setBounds(bounds);
    ::ompl::RNG::setSeed(6);
    const core::Grid<float> w = block(m.map, 2, 6, 4, 8);
    const auto sampler = ompl_adaptor::region_sampler_allocator(w, 1.0)(space.get());
    ob::State* s = space->allocState();
    double min_yaw = 10;
    double max_yaw = -10;
    for (int i = 0; i < 2000; ++i) {
      sampler->sampleUniform(s);
      const auto* pose = s->as<ob::SE2StateSpace::StateType>();
      ASSERT_TRUE(in_block({pose->getX(), pose->getY()}, 2, 6, 4, 8)) << i;
      min_yaw = std::min(min_yaw, pose->getYaw());
      max_yaw = std::max(max_yaw, pose->getYaw());
    }
    space->freeState(s);
    EXPECT_LT(min_yaw, -3.0);  // yaws over the whole circle
    EXPECT_GT(max_yaw, 3.0);
  }
}

// A heading sampler for tests: a fixed yaw, recording where it was asked.
class FixedHeading final : public planner::HeadingSampler {
 public:
  explicit FixedHeading(double yaw) : yaw_(yaw) {}
  double sample(core::Point2 at, const planner::SampleContext&, core::Rng&) override {
    asked_at.push_back(at);
    return yaw_;
  }
  std::vector<core::Point2> asked_at;

 private:
  double yaw_;
};

TEST(OmplAdaptor, OnACarsSpaceRegionDrawsTakeTheRegionsHeadingAtTheirPoint) {
  const auto m = wall_map();
  auto space = std::make_shared<ob::ReedsSheppStateSpace>(4.0);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0.0);
  bounds.setHigh(0, m.map.width());
  bounds.setHigh(1, m.map.height());
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([](const ob::State*) { return true; });
  si->setup();
  ::ompl::RNG::setSeed(8);
  const core::Grid<float> w = block(m.map, 2, 6, 4, 8);
  const auto headings = std::make_shared<FixedHeading>(1.25);
  // The state sampler and the objective's informed sampler, every draw from the region.
  const auto sampler = ompl_adaptor::region_sampler_allocator(w, 1.0, headings)(space.get());
  auto objective = std::make_shared<ompl_adaptor::RegionObjective>(si, w, 1.0, headings);
  ob::ScopedState<> start(space);
  ob::ScopedState<> goal(space);
  start[0] = 1.5;
  start[1] = 1.5;
  goal[0] = 18.5;
  goal[1] = 8.5;
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(start, goal);
  pdef->setOptimizationObjective(objective);
  const auto informed = objective->allocInformedStateSampler(pdef, 100);
  ob::State* s = space->allocState();
  for (int i = 0; i < 200; ++i) {
    if (i % 2 == 0) {
      sampler->sampleUniform(s);
    } else {
      ASSERT_TRUE(informed->sampleUniform(s, objective->infiniteCost()));
    }
    const auto* pose = s->as<ob::SE2StateSpace::StateType>();
    ASSERT_TRUE(in_block({pose->getX(), pose->getY()}, 2, 6, 4, 8)) << i;
    ASSERT_EQ(pose->getYaw(), 1.25) << i;
    // Asked at the drawn point.
    ASSERT_EQ(headings->asked_at.size(), static_cast<std::size_t>(i + 1));
    EXPECT_EQ(headings->asked_at.back().x, pose->getX());
    EXPECT_EQ(headings->asked_at.back().y, pose->getY());
  }
  space->freeState(s);
}

TEST(OmplAdaptor, InformedSamplerStaysInTheInformedSet) {
  const auto m = wall_map();
  const auto si = ompl_adaptor::make_space_information(m.map);
  ::ompl::RNG::setSeed(7);
  const core::Point2 start{2.5, 2.5};
  const core::Point2 goal{17.5, 2.5};
  // One region block on the start-goal line (inside any ellipse around it), one far below it.
  core::Grid<float> w = block(m.map, 9, 2, 11, 4);
  for (int y = 8; y < 10; ++y) {
    for (int x = 9; x < 11; ++x) w(x, y) = 1.0f;
  }
  auto objective = std::make_shared<ompl_adaptor::RegionObjective>(si, w, 1.0);
  const auto pdef = problem(si, start, goal, objective);
  const auto sampler = objective->allocInformedStateSampler(pdef, 100);
  ob::State* s = si->allocState();
  const double max_cost = 16.0;  // an ellipse about 15 x 5.6: the lower block is outside it
  int near = 0;
  for (int i = 0; i < 5000; ++i) {
    ASSERT_TRUE(sampler->sampleUniform(s, ob::Cost(max_cost)));
    const core::Point2 p = to_point(s);
    ASSERT_LT(core::distance(start, p) + core::distance(p, goal), max_cost + 1e-9);
    near += in_block(p, 9, 2, 11, 4) ? 1 : 0;
  }
  EXPECT_GT(near, 2000);  // about half the region's mass is inside: those draws are kept
  // Without a bound, the region draws are all kept, the far block's included.
  int far = 0;
  for (int i = 0; i < 5000; ++i) {
    ASSERT_TRUE(sampler->sampleUniform(s, objective->infiniteCost()));
    far += in_block(to_point(s), 9, 8, 11, 10) ? 1 : 0;
  }
  EXPECT_GT(far, 2000);
  si->freeState(s);
}

TEST(OmplAdaptor, BitStarPlansThroughTheDoorWithTheRegion) {
  ::ompl::msg::setLogLevel(::ompl::msg::LOG_NONE);
  const auto m = wall_map();
  const auto si = ompl_adaptor::make_space_information(m.map);
  ::ompl::RNG::setSeed(11);
  const core::Grid<float> w = block(m.map, 7, 3, 11, 6);  // around the door at x = 8
  auto objective = std::make_shared<ompl_adaptor::RegionObjective>(si, w, 0.5);
  const auto pdef = problem(si, m.start, m.goal, objective);
  og::BITstar planner(si);
  planner.setProblemDefinition(pdef);
  planner.setup();
  ASSERT_TRUE(planner.solve(ob::timedPlannerTerminationCondition(1.0)));
  ASSERT_TRUE(pdef->hasExactSolution());
  const auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
  core::Path pts;
  for (unsigned i = 0; i < path->getStateCount(); ++i) pts.push_back(to_point(path->getState(i)));
  ASSERT_GE(pts.size(), 3u);
  EXPECT_EQ(pts.front(), m.start);
  EXPECT_EQ(pts.back(), m.goal);
  EXPECT_TRUE(m.map.path_free(pts));
}

}  // namespace
}  // namespace cganrrt
