#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <thread>

#include "cganrrt/core/error.hpp"
#include "cganrrt/planner/sampler.hpp"
#include "support/ascii_map.hpp"

namespace cganrrt::planner {
namespace {

const SampleContext kCtx{{0, 0}, {1, 1}, 0, std::numeric_limits<double>::infinity()};

TEST(AliasTable, FrequenciesFollowWeights) {
  const std::vector<double> w{1, 0, 3, 6};
  const AliasTable table(w);
  core::Rng rng(2);
  std::vector<int> counts(4, 0);
  constexpr int kDraws = 200000;
  for (int i = 0; i < kDraws; ++i) ++counts[table.sample(rng)];
  EXPECT_EQ(counts[1], 0);
  EXPECT_NEAR(counts[0] / double(kDraws), 0.1, 0.005);
  EXPECT_NEAR(counts[2] / double(kDraws), 0.3, 0.005);
  EXPECT_NEAR(counts[3] / double(kDraws), 0.6, 0.005);
}

TEST(AliasTable, RejectsBadWeights) {
  EXPECT_THROW(AliasTable({0, 0}), core::InputError);
  EXPECT_THROW(AliasTable({1, -1}), core::InputError);
  EXPECT_THROW(AliasTable({1, std::nan("")}), core::InputError);
}

// Always the same point: tells which sampler a draw came from.
class PointSampler final : public Sampler {
 public:
  explicit PointSampler(core::Point2 p) : p_(p) {}
  core::Point2 sample(const SampleContext&, core::Rng&) override { return p_; }

 private:
  core::Point2 p_;
};

TEST(HandoverSampler, DrawsFromTheFirstUntilAnotherThreadHandsOver) {
  HandoverSampler sampler(std::make_shared<PointSampler>(core::Point2{1, 1}));
  core::Rng rng(1);
  SampleContext ctx = kCtx;
  for (ctx.iteration = 1; ctx.iteration <= 10; ++ctx.iteration) {
    EXPECT_EQ(sampler.sample(ctx, rng), (core::Point2{1, 1}));
  }
  EXPECT_EQ(sampler.handover_iteration(), 0u);
  std::atomic<bool> done{false};
  std::thread worker([&] {
    sampler.hand_over(std::make_shared<PointSampler>(core::Point2{2, 2}));
    done = true;
  });
  // Draws while the other thread hands over: first-sampler points, then only the new one.
  bool switched = false;
  for (; !switched || !done; ++ctx.iteration) {
    const core::Point2 p = sampler.sample(ctx, rng);
    if (switched) {
      EXPECT_EQ(p, (core::Point2{2, 2}));
    }
    if (p == core::Point2{2, 2} && !switched) {
      switched = true;
      EXPECT_EQ(sampler.handover_iteration(), ctx.iteration);
    }
  }
  worker.join();
  const std::size_t at = sampler.handover_iteration();
  EXPECT_GT(at, 10u);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(sampler.sample(ctx, rng), (core::Point2{2, 2}));
  EXPECT_EQ(sampler.handover_iteration(), at);
  EXPECT_THROW(sampler.hand_over(std::make_shared<PointSampler>(core::Point2{3, 3})), core::Error);
}

TEST(BoxSampler, WholeBoxObstaclesIncluded) {
  const auto m = testing::fixture_single_wall();
  BoxSampler sampler(m.map);
  core::Rng rng(4);
  int in_obstacle = 0;
  constexpr int kDraws = 20000;
  for (int i = 0; i < kDraws; ++i) {
    const core::Point2 p = sampler.sample(kCtx, rng);
    ASSERT_GE(p.x, 0.0);
    ASSERT_LT(p.x, m.map.width());
    ASSERT_GE(p.y, 0.0);
    ASSERT_LT(p.y, m.map.height());
    in_obstacle += m.map.occupied(static_cast<int>(p.x), static_cast<int>(p.y));
  }
  // The share of draws in obstacles is the share of obstacle pixels.
  const double share =
      1.0 - static_cast<double>(m.map.free_cell_count()) / (m.map.width() * m.map.height());
  EXPECT_NEAR(in_obstacle / double(kDraws), share, 0.02);
  EXPECT_GT(in_obstacle, 0);
}

TEST(UniformSampler, OnlyFreePixelsAndCoversThem) {
  const auto m = testing::fixture_single_wall();
  UniformSampler sampler(m.map);
  core::Rng rng(3);
  core::Grid<int> hits(m.map.width(), m.map.height(), 0);
  for (int i = 0; i < 20000; ++i) {
    const core::Point2 p = sampler.sample(kCtx, rng);
    ASSERT_TRUE(m.map.point_free(p));
    ++hits(static_cast<int>(p.x), static_cast<int>(p.y));
  }
  for (int y = 0; y < m.map.height(); ++y) {
    for (int x = 0; x < m.map.width(); ++x) EXPECT_EQ(hits(x, y) > 0, !m.map.occupied(x, y));
  }
}

TEST(HeatmapSampler, SamplesInsideWeightedPixels) {
  core::Grid<float> w(8, 8, 0.0f);
  w(2, 3) = 1.0f;
  w(6, 6) = 3.0f;
  HeatmapSampler sampler(w);
  core::Rng rng(4);
  int at66 = 0;
  for (int i = 0; i < 10000; ++i) {
    const core::Point2 p = sampler.sample(kCtx, rng);
    const int x = static_cast<int>(p.x);
    const int y = static_cast<int>(p.y);
    ASSERT_TRUE((x == 2 && y == 3) || (x == 6 && y == 6));
    at66 += x == 6;
  }
  EXPECT_NEAR(at66 / 10000.0, 0.75, 0.02);
  EXPECT_FALSE(HeatmapSampler::has_mass(core::Grid<float>(4, 4, 0.0f)));
  EXPECT_THROW(HeatmapSampler(core::Grid<float>(4, 4, 0.0f)), core::InputError);
}

TEST(MixtureSampler, KeepsItsShares) {
  core::Grid<float> left(10, 10, 0.0f);
  core::Grid<float> right(10, 10, 0.0f);
  left(0, 0) = 1.0f;
  right(9, 9) = 1.0f;
  MixtureSampler mix({{0.25, std::make_shared<HeatmapSampler>(left)},
                      {0.75, std::make_shared<HeatmapSampler>(right)}});
  core::Rng rng(5);
  int right_hits = 0;
  for (int i = 0; i < 20000; ++i) right_hits += mix.sample(kCtx, rng).x > 5;
  EXPECT_NEAR(right_hits / 20000.0, 0.75, 0.015);
}

}  // namespace
}  // namespace cganrrt::planner

namespace cganrrt::planner {
namespace {

TEST(InformedSampler, DrawsInsideTheEllipseOnceSolved) {
  const core::OccupancyGrid map(64, 64);
  InformedSampler sampler(std::make_shared<UniformSampler>(map), map);
  core::Rng rng(8);
  SampleContext ctx{{10.5, 32.5}, {50.5, 32.5}, 0, std::numeric_limits<double>::infinity()};
  bool outside_before = false;
  for (int i = 0; i < 2000; ++i) {
    const core::Point2 p = sampler.sample(ctx, rng);
    outside_before = outside_before || std::abs(p.y - 32.5) > 20;
  }
  EXPECT_TRUE(outside_before);  // uniform before the first solution
  ctx.best_cost = 44.0;
  int near_axis = 0;
  for (int i = 0; i < 5000; ++i) {
    const core::Point2 p = sampler.sample(ctx, rng);
    ASSERT_LE(core::distance(p, ctx.start) + core::distance(p, ctx.goal), 44.0 + 1e-9);
    ASSERT_TRUE(map.point_free(p));
    near_axis += std::abs(p.y - 32.5) < 4.6;
  }
  // The ellipse's half minor axis is sqrt(44^2 - 40^2) / 2 = 9.2: about half its area lies
  // within 4.6 px of the axis.
  EXPECT_GT(near_axis, 2500);
}

TEST(MakeSampler, EmptyHeatmapFallsBackToUniform) {
  const core::OccupancyGrid map(16, 16);
  const core::Grid<float> empty(16, 16, 0.0f);
  Guidance g;
  g.heatmap = &empty;
  const auto sampler = make_sampler(map, g);
  core::Rng rng(1);
  const SampleContext ctx{{1, 1}, {2, 2}, 0, std::numeric_limits<double>::infinity()};
  double max_x = 0;
  for (int i = 0; i < 1000; ++i) max_x = std::max(max_x, sampler->sample(ctx, rng).x);
  EXPECT_GT(max_x, 14.0);
}

TEST(MakeSampler, GoalBiasDrawsTheGoalAtItsShare) {
  const core::OccupancyGrid map(16, 16);
  Guidance g;
  g.goal_bias = 0.2;
  const auto sampler = make_sampler(map, g);
  core::Rng rng(3);
  const SampleContext ctx{{1, 1}, {7.25, 9.5}, 0, std::numeric_limits<double>::infinity()};
  int goals = 0;
  for (int i = 0; i < 10000; ++i) goals += sampler->sample(ctx, rng) == ctx.goal;
  // Binomial(10000, 0.2): standard deviation 40.
  EXPECT_NEAR(goals, 2000, 200);
  g.goal_bias = 1.0;
  EXPECT_THROW(make_sampler(map, g), core::Error);
  g.goal_bias = -0.1;
  EXPECT_THROW(make_sampler(map, g), core::Error);
}

TEST(MakeSampler, GoalBiasStopsOnceASolutionExists) {
  // As in OMPL's RRT*: once the goal is in the tree, drawing it again adds nothing.
  const core::OccupancyGrid map(16, 16);
  Guidance g;
  g.goal_bias = 0.5;
  const auto sampler = make_sampler(map, g);
  core::Rng rng(4);
  const SampleContext solved{{1, 1}, {7.25, 9.5}, 10, 12.0};
  for (int i = 0; i < 1000; ++i) ASSERT_NE(sampler->sample(solved, rng), solved.goal);
}

}  // namespace
}  // namespace cganrrt::planner
