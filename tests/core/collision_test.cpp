#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "cganrrt/core/occupancy.hpp"
#include "cganrrt/core/rng.hpp"
#include "support/ascii_map.hpp"

namespace cganrrt::core {
namespace {

using testing::ascii_map;

OccupancyGrid random_map(int w, int h, double density, Rng& rng) {
  OccupancyGrid map(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) map.set_occupied(x, y, rng.uniform() < density);
  }
  return map;
}

// Independent oracle: dense samples along the segment classified by point_free, plus every lattice
// vertex exactly on the segment (found in integer arithmetic on half-pixel coordinates).
bool oracle_free(const OccupancyGrid& map, Point2 a, Point2 b) {
  constexpr int kSamples = 20000;
  for (int k = 0; k <= kSamples; ++k) {
    const double t = static_cast<double>(k) / kSamples;
    if (!map.point_free(a + t * (b - a))) return false;
  }
  const auto ax = static_cast<std::int64_t>(std::lround(2 * a.x));
  const auto ay = static_cast<std::int64_t>(std::lround(2 * a.y));
  const auto bx = static_cast<std::int64_t>(std::lround(2 * b.x));
  const auto by = static_cast<std::int64_t>(std::lround(2 * b.y));
  for (std::int64_t vy = 0; vy <= map.height(); ++vy) {
    for (std::int64_t vx = 0; vx <= map.width(); ++vx) {
      const std::int64_t px = 2 * vx - ax;
      const std::int64_t py = 2 * vy - ay;
      const std::int64_t dx = bx - ax;
      const std::int64_t dy = by - ay;
      if (px * dy - py * dx != 0) continue;
      const std::int64_t dot = px * dx + py * dy;
      if (dot < 0 || dot > dx * dx + dy * dy) continue;
      if (dx == 0 && dy == 0 && (px != 0 || py != 0)) continue;
      if (map.vertex_blocked(static_cast<int>(vx), static_cast<int>(vy))) return false;
    }
  }
  return true;
}

TEST(Collision, PointRules) {
  const auto m = ascii_map({
      "#..",
      ".#.",
      "...",
  });
  EXPECT_FALSE(m.map.point_free({0.5, 0.5}));
  EXPECT_TRUE(m.map.point_free({1.5, 0.5}));
  EXPECT_FALSE(m.map.point_free({1.0, 1.0}));  // diagonal touch counts as inside
  EXPECT_TRUE(m.map.point_free({0.0, 3.0}));   // the map's corner next to a free pixel
  EXPECT_TRUE(m.map.point_free({1.0, 0.5}));   // edge between an obstacle and free space
  EXPECT_TRUE(m.map.point_free({3.0, 1.5}));   // the map's right border next to a free pixel
  EXPECT_FALSE(m.map.point_free({0.0, 0.5}));  // border next to an obstacle pixel
  EXPECT_FALSE(m.map.point_free({-0.1, 1.5}));
  EXPECT_FALSE(m.map.point_free({1.5, 3.1}));
  EXPECT_FALSE(m.map.point_free({std::nan(""), 1.0}));
  // Cells any distance outside the map are occupied (found by AddressSanitizer: a clearance disc
  // of radius 2 read past the one-cell padding).
  EXPECT_TRUE(m.map.occupied(-1, 1));
  EXPECT_TRUE(m.map.occupied(-5, 1));
  EXPECT_TRUE(m.map.occupied(1, 100));
  EXPECT_TRUE(m.map.occupied(-1000, -1000));
}

TEST(Collision, HandCases) {
  const auto m = ascii_map({
      "......",
      ".##...",
      ".##...",
      "......",
      "...#..",
      "....#.",
  });
  const OccupancyGrid& map = m.map;
  EXPECT_TRUE(map.segment_free({0.5, 0.5}, {5.5, 0.5}));
  EXPECT_FALSE(map.segment_free({0.5, 1.5}, {5.5, 1.5}));
  // Grazing along the top edge of the block is allowed; cutting through its corner is not.
  EXPECT_TRUE(map.segment_free({0.0, 1.0}, {5.0, 1.0}));
  EXPECT_TRUE(map.segment_free({1.0, 0.0}, {1.0, 4.0}));
  EXPECT_FALSE(map.segment_free({1.5, 0.0}, {1.5, 4.0}));
  // The line between the two block columns is inside the union.
  EXPECT_FALSE(map.segment_free({2.0, 0.0}, {2.0, 4.0}));
  // Touching the block's corner from outside is fine; passing just inside it is not.
  EXPECT_TRUE(map.segment_free({0.0, 2.0}, {2.0, 0.0}));   // touches the corner (1,1) only
  EXPECT_FALSE(map.segment_free({0.0, 4.0}, {4.0, 0.0}));  // through the block's centre (2,2)
  EXPECT_FALSE(map.segment_free({0.0, 2.1}, {2.1, 0.0}));  // clips the corner
  EXPECT_TRUE(map.segment_free({3.0, 0.0}, {5.0, 2.0}));
  EXPECT_TRUE(map.segment_free({0.0, 0.0}, {1.0, 1.0}));
  // Diagonal neighbours (3,4) and (4,5) touch at vertex (4,5): passing through it collides.
  EXPECT_FALSE(map.segment_free({3.0, 6.0}, {5.0, 4.0}));
  EXPECT_FALSE(map.segment_free({4.0, 5.0}, {6.0, 5.0}));
  // Endpoints outside the map.
  EXPECT_FALSE(map.segment_free({0.5, 0.5}, {-1.0, 0.5}));
  EXPECT_FALSE(map.segment_free({0.5, 0.5}, {0.5, 7.0}));
}

TEST(Collision, MatchesDenseSamplingOnHalfPixelSegments) {
  Rng rng(7);
  int disagreements = 0;
  int collisions = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const OccupancyGrid map = random_map(24, 20, 0.15 + 0.02 * (trial % 10), rng);
    for (int s = 0; s < 100; ++s) {
      const auto coord = [&](int limit) {
        return static_cast<double>(rng.below(2 * limit + 1)) / 2;
      };
      Point2 a{coord(24), coord(20)};
      Point2 b{coord(24), coord(20)};
      if (s % 3 == 0) b.x = a.x;  // many axis-aligned cases, on and off grid lines
      if (s % 3 == 1) b.y = a.y;
      const bool exact = map.segment_free(a, b);
      const bool oracle = oracle_free(map, a, b);
      collisions += exact ? 0 : 1;
      if (exact != oracle) {
        ++disagreements;
        ADD_FAILURE() << "segment (" << a.x << "," << a.y << ")-(" << b.x << "," << b.y
                      << "): exact " << exact << ", oracle " << oracle;
      }
    }
  }
  EXPECT_EQ(disagreements, 0);
  EXPECT_GT(collisions, 500);  // the test exercises both outcomes
}

TEST(Collision, NeverMissesASampledCollisionOnRandomSegments) {
  Rng rng(11);
  int free_count = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const OccupancyGrid map = random_map(32, 32, 0.1, rng);
    for (int s = 0; s < 200; ++s) {
      const Point2 a{rng.uniform(0, 32), rng.uniform(0, 32)};
      const Point2 b{a.x + rng.uniform(-8, 8), a.y + rng.uniform(-8, 8)};
      if (b.x < 0 || b.y < 0 || b.x > 32 || b.y > 32) continue;
      bool sampled_free = true;
      for (int k = 0; k <= 2000 && sampled_free; ++k) {
        sampled_free = map.point_free(a + (k / 2000.0) * (b - a));
      }
      const bool exact = map.segment_free(a, b);
      if (!sampled_free) {
        EXPECT_FALSE(exact);
      }
      free_count += exact;
    }
  }
  EXPECT_GT(free_count, 100);
}

TEST(Collision, ClearanceFastPathGivesTheSameAnswers) {
  Rng rng(13);
  int fast_hits = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const OccupancyGrid edited = random_map(64, 48, 0.002 + 0.01 * trial, rng);
    OccupancyGrid fast = edited;
    fast.update_clearance();
    ASSERT_FALSE(edited.has_clearance());
    ASSERT_TRUE(fast.has_clearance());
    for (int s = 0; s < 2000; ++s) {
      const Point2 a{rng.uniform(0, 64), rng.uniform(0, 48)};
      const double len = rng.uniform(0, 20);
      const double angle = rng.uniform(0, 6.283185307179586);
      const Point2 b{std::clamp(a.x + len * std::cos(angle), 0.0, 64.0),
                     std::clamp(a.y + len * std::sin(angle), 0.0, 48.0)};
      const bool expected = edited.segment_free(a, b);
      ASSERT_EQ(fast.segment_free(a, b), expected) << trial << " " << s;
      fast_hits += expected;
    }
  }
  EXPECT_GT(fast_hits, 10000);
}

TEST(Collision, SymmetricInDirection) {
  Rng rng(3);
  const OccupancyGrid map = random_map(20, 20, 0.2, rng);
  for (int s = 0; s < 2000; ++s) {
    const auto half = [&] { return static_cast<double>(rng.below(41)) / 2.0; };
    const Point2 a{half(), half()};
    const Point2 b{half(), half()};
    EXPECT_EQ(map.segment_free(a, b), map.segment_free(b, a));
  }
}

}  // namespace
}  // namespace cganrrt::core
