// The heading-aware lattice: its best path against the exact curves on an empty map, the dead end
// that only a reversing car leaves, and a corridor that holds start, goal and their headings.
#include "cganrrt/planner/lattice.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "cganrrt/core/rng.hpp"
#include "support/car_maps.hpp"

namespace cganrrt::planner {
namespace {

constexpr double kPi = 3.14159265358979323846;

Vehicle car(VehicleKind kind, double radius) {
  Vehicle v;
  v.kind = kind;
  v.turning_radius = radius;
  v.robot_radius = 1.5;
  return v;
}

TEST(CarLattice, ItsBestPathIsNearTheExactCurveOnAnEmptyMap) {
  core::OccupancyGrid map(96, 96);
  map.update_clearance();
  core::Rng rng(4);
  for (const VehicleKind kind : {VehicleKind::kDubins, VehicleKind::kReedsShepp}) {
    const Vehicle v = car(kind, 10);
    const CarLattice lattice(map, v, 72);
    const CarSteering steering(v.motion(), v.turning_radius);
    for (int i = 0; i < 4; ++i) {
      // Poses on pixel centres with headings on bins, away from the border.
      const auto pose = [&] {
        return Pose2{30.5 + static_cast<int>(rng.below(36)), 30.5 + static_cast<int>(rng.below(36)),
                     static_cast<int>(rng.below(72)) * 2 * kPi / 72};
      };
      const Pose2 a = pose();
      const Pose2 b = pose();
      const double exact = steering.distance(a, b);
      const double best = lattice.corridor(a, b, 0.0).best_cost;
      ASSERT_TRUE(std::isfinite(best));
      EXPECT_GT(best, 0.8 * exact - 3) << "pair " << i;
      EXPECT_LT(best, 1.3 * exact + 6) << "pair " << i;
    }
  }
}

TEST(CarLattice, OnlyAReversingCarLeavesADeadEnd) {
  const core::OccupancyGrid map = testing::dead_end_map();
  const Pose2 start{70.5, 24.5, 0};
  const Pose2 goal{15.5, 24.5, kPi};
  EXPECT_FALSE(std::isfinite(
      CarLattice(map, car(VehicleKind::kDubins, 10), 72).corridor(start, goal, 0.02).best_cost));
  const LatticeCorridor c =
      CarLattice(map, car(VehicleKind::kReedsShepp, 10), 72).corridor(start, goal, 0.02);
  EXPECT_TRUE(std::isfinite(c.best_cost));
  EXPECT_GT(c.best_cost, 55.0);  // at least the straight distance
}

TEST(CarLattice, TheCorridorHoldsStartAndGoalWithTheirHeadings) {
  core::OccupancyGrid map(80, 60);
  map.fill_rect(30, 0, 34, 40, true);
  map.update_clearance();
  const Vehicle v = car(VehicleKind::kReedsShepp, 8);
  const CarLattice lattice(map, v, 72);
  const Pose2 start{10.5, 50.5, 0};
  const Pose2 goal{60.5, 10.5, kPi / 2};
  const LatticeCorridor c = lattice.corridor(start, goal, 0.05);
  ASSERT_TRUE(std::isfinite(c.best_cost));
  EXPECT_GT(c.weight(10, 50), 0);
  EXPECT_GT(c.weight(60, 10), 0);
  EXPECT_GT(c.histogram[lattice.state_of(start)], 0);
  EXPECT_GT(c.histogram[lattice.state_of(goal)], 0);
  EXPECT_EQ(c.weight(32, 10), 0);  // never on the wall
  // A corridor, not the whole map: it has to pass below the wall's end.
  double area = 0;
  for (float w : c.weight.cells()) area += w;
  EXPECT_LT(area, 0.6 * 80 * 60);
  EXPECT_GT(area, 50);
}

}  // namespace
}  // namespace cganrrt::planner
