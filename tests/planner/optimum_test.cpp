#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "cganrrt/core/rng.hpp"
#include "cganrrt/planner/optimum.hpp"
#include "support/ascii_map.hpp"
#include "support/brute_force.hpp"

namespace cganrrt::planner {
namespace {

using testing::brute_force_length;

// A w x h map whose every pixel is an obstacle with probability `density`, drawn row by row.
core::OccupancyGrid random_map(core::Rng& rng, int w, int h, double density) {
  core::OccupancyGrid map(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) map.set_occupied(x, y, rng.uniform() < density);
  }
  return map;
}

// A path found is the brute force's length, as long as its own polyline, free, from s to g, and
// the mesh search's.
void expect_optimal(const OptimalPath& p, const core::OccupancyGrid& map, core::Point2 s,
                    core::Point2 g, double expected, int trial) {
  EXPECT_NEAR(p.length, expected, 1e-9) << "trial " << trial;
  EXPECT_NEAR(core::path_length(p.path), p.length, 1e-9) << "trial " << trial;
  EXPECT_TRUE(map.path_free(p.path)) << "trial " << trial;
  EXPECT_EQ(p.path.front(), s) << "trial " << trial;
  EXPECT_EQ(p.path.back(), g) << "trial " << trial;
  EXPECT_EQ(p.method, "mesh") << "trial " << trial;
}

TEST(Optimum, StraightLineOnEmptyMap) {
  const auto m = testing::fixture_empty();
  const OptimalPath p = shortest_path(m.map, m.start, m.goal);
  ASSERT_TRUE(p.exists);
  EXPECT_DOUBLE_EQ(p.length, core::distance(m.start, m.goal));
  EXPECT_EQ(p.path.size(), 2u);
}

TEST(Optimum, AroundASingleWallByHand) {
  const auto m = testing::fixture_single_wall();
  const OptimalPath p = shortest_path(m.map, m.start, m.goal);
  ASSERT_TRUE(p.exists);
  EXPECT_NEAR(p.length, 2 * std::sqrt(36.5) + 1, 1e-12);
  ASSERT_EQ(p.path.size(), 4u);
  EXPECT_EQ(p.path[1], (core::Point2{8, 1}));
  EXPECT_EQ(p.path[2], (core::Point2{9, 1}));
  EXPECT_TRUE(m.map.path_free(p.path));
}

TEST(Optimum, NoPathIntoAnEnclosure) {
  const auto m = testing::fixture_enclosed_goal();
  EXPECT_FALSE(shortest_path(m.map, m.start, m.goal).exists);
  const auto bad = testing::fixture_start_in_obstacle();
  EXPECT_FALSE(shortest_path(bad.map, bad.start, bad.goal).exists);
}

TEST(Optimum, DiagonalNeighboursBlockThePassage) {
  const auto m = testing::ascii_map({
      "S.#..",
      "..#.G",
      "..#..",
      "...##",
  });
  // The goal's region opens only at vertex (3,3), where (2,2) and (3,3) touch diagonally.
  EXPECT_FALSE(shortest_path(m.map, m.start, m.goal).exists);
}

TEST(Optimum, MatchesBruteForceOnRandomMaps) {
  core::Rng rng(21);
  int with_path = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int w = 10 + static_cast<int>(rng.below(6));
    const int h = 10 + static_cast<int>(rng.below(6));
    core::OccupancyGrid map = random_map(rng, w, h, 0.22);
    const auto centre = [&](int n) { return static_cast<double>(rng.below(n)) + 0.5; };
    const core::Point2 s{centre(w), centre(h)};
    const core::Point2 g{centre(w), centre(h)};
    map.set_occupied(static_cast<int>(s.x), static_cast<int>(s.y), false);
    map.set_occupied(static_cast<int>(g.x), static_cast<int>(g.y), false);
    const OptimalPath p = shortest_path(map, s, g);
    const double expected = brute_force_length(map, s, g);
    ASSERT_EQ(p.exists, std::isfinite(expected)) << "trial " << trial;
    if (!p.exists) continue;
    ++with_path;
    expect_optimal(p, map, s, g, expected, trial);
  }
  EXPECT_GT(with_path, 20);
}

// The mesh search against the brute force with start and goal anywhere: pixel centres, edges,
// lattice vertices and arbitrary points, on maps from nearly empty to dense, and the visibility
// graph's search (the fallback) giving the same lengths.
TEST(Optimum, MeshSearchMatchesBruteForceAnywhere) {
  core::Rng rng(57);
  int with_path = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int w = 6 + static_cast<int>(rng.below(12));
    const int h = 6 + static_cast<int>(rng.below(12));
    const double density = 0.05 + 0.4 * rng.uniform();
    core::OccupancyGrid map = random_map(rng, w, h, density);
    if (trial % 3 == 0)
      map.fill_rect(w / 3, 1, w / 3 + 1 + static_cast<int>(rng.below(3)), h - 1, true);
    map.update_clearance();
    const auto coord = [&](int n) {
      switch (rng.below(3)) {
        case 0:
          return 0.5 * static_cast<double>(1 + rng.below(2 * n - 1));  // centre, edge, vertex
        case 1:
          return static_cast<double>(1 + rng.below(n - 1));  // a lattice line
        default:
          return 0.01 + (n - 0.02) * rng.uniform();  // anywhere
      }
    };
    const core::Point2 s{coord(w), coord(h)};
    const core::Point2 g{coord(w), coord(h)};
    if (!map.point_free(s) || !map.point_free(g) || s == g) continue;
    const OptimalPath p = shortest_path(map, s, g);
    const double expected = brute_force_length(map, s, g);
    ASSERT_EQ(p.exists, std::isfinite(expected)) << "trial " << trial;
    if (!p.exists) continue;
    ++with_path;
    expect_optimal(p, map, s, g, expected, trial);
    EXPECT_NEAR(visibility_graph_path(map, s, g).length, expected, 1e-9) << "trial " << trial;
  }
  EXPECT_GT(with_path, 150);
}

// Start and goal on pixel edges and corners too: the flood fill that decides reachability must
// agree with the exact brute force there as well.
TEST(Optimum, ReachabilityMatchesBruteForceOnEdgesAndCorners) {
  core::Rng rng(33);
  int tried = 0;
  for (int trial = 0; trial < 200 && tried < 60; ++trial) {
    const int w = 8 + static_cast<int>(rng.below(5));
    const int h = 8 + static_cast<int>(rng.below(5));
    core::OccupancyGrid map = random_map(rng, w, h, 0.3);
    const auto coord = [&](int n) { return 0.5 * static_cast<double>(1 + rng.below(2 * n - 1)); };
    const core::Point2 s{coord(w), coord(h)};
    const core::Point2 g{coord(w), coord(h)};
    if (!map.point_free(s) || !map.point_free(g) || s == g) continue;
    ++tried;
    const double expected = brute_force_length(map, s, g);
    EXPECT_EQ(reachable(map, s, g), std::isfinite(expected)) << "trial " << trial;
  }
  EXPECT_GE(tried, 60);
}

TEST(Optimum, GivesUpOverBudgetButKnowsThePathExists) {
  const auto m = testing::ascii_map({
      "S.......",
      ".##.###.",
      ".#...#..",
      ".#.#.#.#",
      "...#...G",
  });
  OptimumBudget none;
  none.seconds = 0;
  const OptimalPath p = shortest_path(m.map, m.start, m.goal, none);
  EXPECT_TRUE(p.exists);
  EXPECT_TRUE(p.over_budget);
  EXPECT_TRUE(p.path.empty());
  OptimumBudget tiny_queue;
  tiny_queue.max_open = 1;
  EXPECT_TRUE(shortest_path(m.map, m.start, m.goal, tiny_queue).over_budget);
  const OptimalPath full = shortest_path(m.map, m.start, m.goal);
  EXPECT_TRUE(full.exists);
  EXPECT_FALSE(full.over_budget);
}

}  // namespace
}  // namespace cganrrt::planner
