// Every planner x sampler on the small fixture maps: paths are collision-free and end exactly at
// the goal, RRT* costs never increase, the same seed gives the same result, an unreachable goal
// ends by its budget with a status, and no run ever beats the exact optimum.
#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <string>
#include <tuple>

#include "cganrrt/core/enum.hpp"
#include "cganrrt/core/rng.hpp"
#include "cganrrt/planner/optimum.hpp"
#include "cganrrt/planner/tree_planner.hpp"
#include "support/ascii_map.hpp"

namespace cganrrt::planner {
namespace {

enum class SamplerKind { kUniform, kHeatmap, kMixture };

std::unique_ptr<Sampler> make_sampler(SamplerKind kind, const core::OccupancyGrid& map) {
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
  }
  return nullptr;
}

struct Fixture {
  std::string name;
  std::function<testing::AsciiMap()> make;
};

const std::vector<Fixture>& fixtures() {
  static const std::vector<Fixture> f{{"empty", testing::fixture_empty},
                                      {"single_wall", testing::fixture_single_wall},
                                      {"narrow_passage", testing::fixture_narrow_passage},
                                      {"bugtrap", testing::fixture_bugtrap}};
  return f;
}

using Param = std::tuple<Connection, SamplerKind>;

std::string param_name(const ::testing::TestParamInfo<Param>& param) {
  const char* samplers[] = {"uniform", "heatmap", "mixture"};
  return std::string(core::enum_name(std::get<0>(param.param))) + "_" +
         samplers[static_cast<int>(std::get<1>(param.param))];
}

class Conformance : public ::testing::TestWithParam<Param> {
 protected:
  PlannerConfig config() const {
    PlannerConfig c;
    c.connection = std::get<0>(GetParam());
    c.step_size = 2.0;
    c.goal_radius = 1.5;
    return c;
  }
  PlanResult run(const testing::AsciiMap& m, std::uint64_t seed, const Termination& stop) const {
    TreePlanner planner(m.map, config());
    auto sampler = make_sampler(std::get<1>(GetParam()), m.map);
    core::Rng rng(seed);
    return planner.solve({m.start, m.goal}, *sampler, rng, stop);
  }
};

TEST_P(Conformance, SolvesWithValidPathsNeverBelowOptimum) {
  for (const auto& f : fixtures()) {
    const auto m = f.make();
    const OptimalPath optimum = shortest_path(m.map, m.start, m.goal);
    ASSERT_TRUE(optimum.exists) << f.name;
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      const PlanResult r = run(m, seed, iterations(6000));
      ASSERT_EQ(r.status, PlanStatus::kSolved) << f.name << " seed " << seed;
      ASSERT_GE(r.path.size(), 2u);
      EXPECT_EQ(r.path.front(), m.start);
      EXPECT_EQ(r.path.back(), m.goal);
      EXPECT_TRUE(m.map.path_free(r.path)) << f.name;
      EXPECT_NEAR(core::path_length(r.path), r.length, 1e-9);
      EXPECT_GE(r.length, optimum.length - 1e-9) << f.name;
      ASSERT_TRUE(r.first_solution.has_value());
      EXPECT_LE(r.first_solution->iteration, r.iterations);
      EXPECT_EQ(r.iterations, 6000u);
    }
  }
}

TEST_P(Conformance, CostNeverIncreases) {
  const auto m = testing::fixture_bugtrap();
  const PlanResult r = run(m, 9, iterations(8000));
  ASSERT_TRUE(r.first_solution.has_value());
  double last = r.first_solution->length;
  for (const auto& imp : r.improvements) {
    EXPECT_LT(imp.length, last);
    EXPECT_GE(imp.iteration, r.first_solution->iteration);
    last = imp.length;
  }
  EXPECT_DOUBLE_EQ(last, r.length);
  if (std::get<0>(GetParam()) == Connection::kRrtStar) {
    EXPECT_FALSE(r.improvements.empty());
  }
}

TEST_P(Conformance, SameSeedSameResult) {
  const auto m = testing::fixture_narrow_passage();
  const PlanResult a = run(m, 5, iterations(3000));
  const PlanResult b = run(m, 5, iterations(3000));
  const PlanResult c = run(m, 6, iterations(3000));
  ASSERT_EQ(a.path.size(), b.path.size());
  for (std::size_t i = 0; i < a.path.size(); ++i) EXPECT_EQ(a.path[i], b.path[i]);
  EXPECT_EQ(a.nodes, b.nodes);
  EXPECT_EQ(a.length, b.length);
  EXPECT_NE(a.length, c.length);
}

TEST_P(Conformance, UnreachableGoalEndsByBudgetWithStatus) {
  const auto m = testing::fixture_enclosed_goal();
  const PlanResult r = run(m, 1, iterations(2000));
  EXPECT_EQ(r.status, PlanStatus::kTimeout);
  EXPECT_EQ(r.iterations, 2000u);
  EXPECT_TRUE(r.path.empty());
  EXPECT_FALSE(r.first_solution.has_value());
  const PlanResult timed = run(m, 1, seconds(0.05));
  EXPECT_EQ(timed.status, PlanStatus::kTimeout);
}

TEST_P(Conformance, APollThatSaysStopEndsTheRunWhereItIs) {
  const auto m = testing::fixture_enclosed_goal();
  std::size_t polls = 0;
  std::size_t nodes = 0;
  const auto poll = [&](const Progress& p) {
    nodes = p.nodes;
    return ++polls == 50;
  };
  const PlanResult r = run(m, 1, iterations(100000) | polled(poll, 0.0));
  EXPECT_EQ(polls, 50u);
  EXPECT_LT(r.iterations, 100000u);
  EXPECT_GT(nodes, 1u);  // the loop passes its tree's size
  EXPECT_LE(nodes, r.nodes);
}

TEST_P(Conformance, InvalidEndpointsAreStatuses) {
  const auto m = testing::fixture_start_in_obstacle();
  EXPECT_EQ(run(m, 1, iterations(100)).status, PlanStatus::kInvalidStart);
  auto g = testing::fixture_empty();
  g.goal = {100, 100};
  EXPECT_EQ(run(g, 1, iterations(100)).status, PlanStatus::kInvalidGoal);
}

INSTANTIATE_TEST_SUITE_P(
    AllPlannersAndSamplers, Conformance,
    ::testing::Combine(::testing::Values(Connection::kRrt, Connection::kRrtStar),
                       ::testing::Values(SamplerKind::kUniform, SamplerKind::kHeatmap,
                                         SamplerKind::kMixture)),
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
      EXPECT_TRUE(map.path_free(r.path));
    }
  }
}

}  // namespace
}  // namespace cganrrt::planner
