// The car's validity check: the clearance field against brute force over every obstacle square,
// and the footprint check along steering curves against dense sampling (every 0.01 px of arc) on
// 1,000 random motions on a map of each family: it never calls a colliding motion free.
#include "cganrrt/planner/footprint.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "cganrrt/core/enum.hpp"
#include "cganrrt/core/rng.hpp"
#include "cganrrt/datagen/families.hpp"
#include "support/ascii_map.hpp"

namespace cganrrt::planner {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Brute force: the distance to the nearest occupied square or to the outside of the map.
double brute_clearance(const core::OccupancyGrid& map, core::Point2 p) {
  if (!(p.x > 0 && p.y > 0 && p.x < map.width() && p.y < map.height())) return 0.0;
  double best = std::min({p.x, map.width() - p.x, p.y, map.height() - p.y});
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      if (!map.occupied(x, y)) continue;
      const double dx = std::max({x - p.x, 0.0, p.x - (x + 1)});
      const double dy = std::max({y - p.y, 0.0, p.y - (y + 1)});
      best = std::min(best, std::hypot(dx, dy));
    }
  }
  return best;
}

TEST(ClearanceField, ExactAgainstBruteForceOnRandomMaps) {
  core::Rng rng(9);
  for (int trial = 0; trial < 20; ++trial) {
    core::OccupancyGrid map(24 + static_cast<int>(rng.below(10)),
                            20 + static_cast<int>(rng.below(10)));
    const double density = 0.02 + 0.2 * rng.uniform();
    for (int y = 0; y < map.height(); ++y) {
      for (int x = 0; x < map.width(); ++x) map.set_occupied(x, y, rng.uniform() < density);
    }
    map.update_clearance();
    const ClearanceField field(map);
    for (int vy = 0; vy <= map.height(); vy += 3) {
      for (int vx = 0; vx <= map.width(); vx += 3) {
        EXPECT_NEAR(field.at_vertex(vx, vy), brute_clearance(map, {double(vx), double(vy)}), 1e-5);
      }
    }
    for (int i = 0; i < 300; ++i) {
      const core::Point2 p{map.width() * rng.uniform(), map.height() * rng.uniform()};
      const double exact = brute_clearance(map, p);
      EXPECT_NEAR(field.at(p), exact, 1e-9) << "trial " << trial << " point " << p.x << "," << p.y;
      EXPECT_LE(field.lower_bound(p), exact + 1e-9);
      EXPECT_GE(field.lower_bound(p), exact - 1.5);
    }
  }
}

TEST(FootprintChecker, APoseIsFreeWhenTheDiscClearsEveryObstacle) {
  const auto m = testing::ascii_map({
      "..........",
      "..........",
      ".....#....",
      "..........",
      "..........",
  });
  const FootprintChecker disc(m.map, 1.5);
  EXPECT_TRUE(disc.point_free({2.0, 2.5}));
  EXPECT_FALSE(disc.point_free({4.0, 2.5}));  // 1 px from the square
  EXPECT_FALSE(disc.point_free({1.0, 2.5}));  // 1 px from the map's edge
  EXPECT_TRUE(disc.point_free({3.4, 2.5}));   // 1.6 px from it
  EXPECT_FALSE(disc.point_free({5.5, 2.5}));  // inside it
  EXPECT_THROW(FootprintChecker(m.map, -1), core::Error);
}

Pose2 random_free_pose(const FootprintChecker& checker, const core::OccupancyGrid& map,
                       core::Rng& rng) {
  for (;;) {
    const Pose2 p{map.width() * rng.uniform(), map.height() * rng.uniform(),
                  (2 * rng.uniform() - 1) * kPi};
    if (checker.pose_free(p)) return p;
  }
}

class FootprintAlongCurves : public ::testing::TestWithParam<datagen::Family> {};

TEST_P(FootprintAlongCurves, NeverMissesACollisionThatDenseSamplingFinds) {
  core::Rng rng(21 + static_cast<int>(GetParam()));
  const core::OccupancyGrid map =
      datagen::generate_map(GetParam(), datagen::FamiliesConfig{}, 128, rng);
  const double robot_radius = 2.5;
  const FootprintChecker checker(map, robot_radius);
  int misses = 0;
  int stricter = 0;
  int colliding = 0;
  for (int i = 0; i < 1000; ++i) {
    const Motion motion = i % 2 == 0 ? Motion::kDubins : Motion::kReedsShepp;
    const CarSteering steering(motion, 6 + 20 * rng.uniform());
    const Pose2 a = random_free_pose(checker, map, rng);
    const Pose2 b = random_free_pose(checker, map, rng);
    const Curve c = steering.shortest(a, b);
    const double length = std::min(c.length, 10 + 40 * rng.uniform());
    const bool free = checker.curve_free(steering, a, c, length);
    bool dense_free = true;
    for (double s = 0; s <= length && dense_free; s += 0.01) {
      dense_free = checker.clearance().at(steering.pose_at(a, c, s).point()) > robot_radius;
    }
    dense_free =
        dense_free && checker.clearance().at(steering.pose_at(a, c, length).point()) > robot_radius;
    misses += free && !dense_free;
    stricter += !free && dense_free;
    colliding += !dense_free;
  }
  EXPECT_EQ(misses, 0);
  // The check may refuse a motion that grazes an obstacle within its skin (1e-3 px) between
  // dense samples, nothing more.
  EXPECT_LE(stricter, 5);
  // The test is not vacuous: many motions collide, many do not.
  EXPECT_GT(colliding, 100);
  EXPECT_LT(colliding, 950);
  std::printf("%s: %d of 1000 motions collide; the check refused %d free by dense sampling\n",
              std::string(core::enum_name(GetParam())).c_str(), colliding, stricter);
}

INSTANTIATE_TEST_SUITE_P(Families, FootprintAlongCurves,
                         ::testing::Values(datagen::Family::kRectangles, datagen::Family::kWalls,
                                           datagen::Family::kMaze, datagen::Family::kBugtraps,
                                           datagen::Family::kBlobs, datagen::Family::kRooms,
                                           datagen::Family::kCaves),
                         [](const auto& family) {
                           return std::string(core::enum_name(family.param));
                         });

}  // namespace
}  // namespace cganrrt::planner
