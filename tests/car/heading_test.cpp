// Where a car's headings come from in a region without a heading histogram: the region's way to
// the goal (FlowHeading), checked against the directions a shortest path must take on an L of
// free space, and its draws: jittered, or any heading where there is no way.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <utility>

#include "cganrrt/core/error.hpp"
#include "cganrrt/core/rng.hpp"
#include "cganrrt/planner/tree_planner.hpp"

namespace cganrrt::planner {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kGrid = kPi / 8;  // an 8-connected grid's directions are 22.5 degrees apart
constexpr double kFloat = 1e-4;    // the distances are floats of up to about 100

// 60 x 60: a band along the top (rows 10-19, x < 50) that turns down the right (x 40-49) to the
// bottom, and a free pocket (x 5-9, y 40-44) that joins nothing.
core::OccupancyGrid l_map() {
  core::OccupancyGrid map(60, 60);
  map.fill_rect(0, 0, 60, 60, true);
  map.fill_rect(0, 10, 50, 20, false);
  map.fill_rect(40, 10, 50, 60, false);
  map.fill_rect(5, 40, 10, 45, false);
  map.update_clearance();
  return map;
}

const core::Point2 kGoal{45.5, 55.5};

// The smallest angle between two headings.
double apart(double a, double b) { return std::abs(std::remainder(a - b, 2 * kPi)); }

TEST(FlowHeading, PointsAlongTheRegionTowardTheGoal) {
  const core::OccupancyGrid map = l_map();
  const FlowHeading flow(map, kGoal, {});
  int checked = 0;
  for (int y = 10; y < 20; ++y) {
    for (int x = 0; x < 30; ++x) {  // the top band, far from the corner: right, toward +y at most
      const std::optional<double> way = flow.way(x, y);
      ASSERT_TRUE(way) << x << "," << y;
      EXPECT_GE(*way, -kFloat) << x << "," << y;
      EXPECT_LE(*way, kGrid + kFloat) << x << "," << y;
      ++checked;
    }
  }
  for (int y = 26; y < 50; ++y) {
    for (int x = 40; x < 50; ++x) {  // the right leg, below the corner: down
      const std::optional<double> way = flow.way(x, y);
      ASSERT_TRUE(way) << x << "," << y;
      EXPECT_LE(apart(*way, kPi / 2), kGrid + kFloat) << x << "," << y;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 30 * 10 + 24 * 10);
  EXPECT_NEAR(*flow.way(45, 30), kPi / 2, kFloat);  // the goal's own column: straight down
  EXPECT_FALSE(flow.way(45, 55));                   // the goal's pixel has no way
  EXPECT_FALSE(flow.way(20, 30));                   // an obstacle
  EXPECT_FALSE(flow.way(7, 42));                    // free, but it cannot reach the goal
  EXPECT_FALSE(flow.way(-1, 15));                   // off the map
}

// Share of 2,000 draws at `at` within `tolerance` of `heading`.
double share_near(FlowHeading& flow, core::Point2 at, double heading, double tolerance) {
  core::Rng rng(5);
  const SampleContext ctx{{0, 0}, kGoal, 0, 0};
  constexpr int kDraws = 2000;
  int near = 0;
  for (int i = 0; i < kDraws; ++i) near += apart(flow.sample(at, ctx, rng), heading) <= tolerance;
  return static_cast<double>(near) / kDraws;
}

TEST(FlowHeading, DrawsTheWayJitteredOrAnyHeading) {
  const core::OccupancyGrid map = l_map();
  const core::Point2 leg{45.5, 30.5};  // the way is straight down here
  FlowHeadingOptions o;
  o.share = 1;
  o.jitter = 0.1;
  FlowHeading all(map, kGoal, o);
  EXPECT_EQ(share_near(all, leg, kPi / 2, 0.1 + 1e-9), 1.0);
  EXPECT_LT(share_near(all, leg, kPi / 2, 0.05), 0.7);  // jittered, not all on the way
  // Any heading where there is no way, and for the share not drawn from it: uniform puts
  // 0.1 / pi of its draws within 0.1 of a heading.
  EXPECT_NEAR(share_near(all, {7.5, 42.5}, kPi / 2, 0.1), 0.1 / kPi, 0.02);
  o.share = 0.5;
  FlowHeading half(map, kGoal, o);
  EXPECT_NEAR(share_near(half, leg, kPi / 2, 0.1 + 1e-9), 0.5 + 0.5 * 0.1 / kPi, 0.05);
}

TEST(FlowHeading, RefusesOptionsOutOfRange) {
  const core::OccupancyGrid map = l_map();
  for (const auto& [share, jitter] :
       {std::pair{1.5, 0.5}, std::pair{-0.1, 0.5}, std::pair{0.5, -0.1}, std::pair{0.5, 4.0}}) {
    FlowHeadingOptions o;
    o.share = share;
    o.jitter = jitter;
    EXPECT_THROW(FlowHeading(map, kGoal, o), core::Error) << share << " " << jitter;
  }
}

}  // namespace
}  // namespace cganrrt::planner
