// The car path check fails what a car cannot drive: each kind of fault on its own, beside the
// same path without it, which passes.
#include "cganrrt/planner/path_check.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "support/car_maps.hpp"

namespace cganrrt::planner {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kStep = 0.05;

using testing::car;  // turning radius 10 px, footprint radius 2 px

// A left arc of `radius` from (20, 30) heading +x, through `angle` radians, every kStep of arc,
// driven in `gear`.
std::vector<DensePose> arc(double radius, double angle, int gear = 1) {
  std::vector<DensePose> out;
  const int n = static_cast<int>(std::ceil(radius * angle / kStep));
  for (int k = 0; k <= n; ++k) {
    const double t = angle * k / n;  // turned so far
    const double yaw = gear > 0 ? t : -t;
    const double s = gear > 0 ? 1 : -1;
    out.push_back({{20 + s * radius * std::sin(t), 30 + radius * (1 - std::cos(t)), yaw}, gear});
  }
  return out;
}

std::string check(const std::vector<DensePose>& path, const core::OccupancyGrid& map,
                  VehicleKind kind = VehicleKind::kReedsShepp) {
  const ClearanceField clearance(map);
  return check_car_path(path, clearance, car(kind), path.front().pose, path.back().pose,
                        kStep + 1e-9);
}

TEST(CarPathCheck, AnArcOfTheTurningRadiusPassesAndATighterOneFails) {
  const core::OccupancyGrid map(80, 80);
  EXPECT_EQ(check(arc(10, kPi / 2), map), "");
  EXPECT_EQ(check(arc(25, kPi / 4), map), "");
  EXPECT_NE(check(arc(9.9, kPi / 2), map).find("turns on a radius of 9.9"), std::string::npos);
}

TEST(CarPathCheck, ReverseIsForReedsSheppOnlyAndItsGearMustBeTrue) {
  const core::OccupancyGrid map(80, 80);
  const std::vector<DensePose> back = arc(10, kPi / 4, -1);
  EXPECT_EQ(check(back, map), "");
  EXPECT_NE(check(back, map, VehicleKind::kDubins).find("drives forward only"), std::string::npos);
  std::vector<DensePose> lying = back;
  for (DensePose& d : lying) d.gear = 1;
  EXPECT_NE(check(lying, map).find("says gear 1 but moves -1"), std::string::npos);
}

TEST(CarPathCheck, SidewaysStepsLongStepsAndObstaclesFail) {
  core::OccupancyGrid map(80, 80);
  std::vector<DensePose> path = arc(10, kPi / 2);
  std::vector<DensePose> sideways = path;
  for (DensePose& d : sideways) d.pose.yaw += 0.3;
  EXPECT_NE(check(sideways, map).find("sideways"), std::string::npos);
  std::vector<DensePose> sparse;
  for (std::size_t i = 0; i < path.size(); i += 3) sparse.push_back(path[i]);
  sparse.push_back(path.back());
  EXPECT_NE(check(sparse, map).find("px long"), std::string::npos);
  map.fill_rect(29, 38, 31, 40, true);  // under the arc's end at (30, 40)
  map.update_clearance();
  EXPECT_NE(check(path, map).find("has clearance"), std::string::npos);
}

TEST(CarPathCheck, APathMustJoinTheRequestedPoses) {
  const core::OccupancyGrid map(80, 80);
  const std::vector<DensePose> path = arc(10, kPi / 2);
  const ClearanceField clearance(map);
  const Vehicle v = car(VehicleKind::kReedsShepp);
  const Pose2 start = path.front().pose;
  const Pose2 goal = path.back().pose;
  EXPECT_EQ(check_car_path(path, clearance, v, start, goal, kStep + 1e-9), "");
  EXPECT_EQ(check_car_path(path, clearance, v, {start.x + 1, start.y, start.yaw}, goal, 1),
            "does not start at the start pose");
  EXPECT_EQ(check_car_path(path, clearance, v, start, {goal.x, goal.y, goal.yaw + 0.1}, 1),
            "does not end at the goal pose");
  EXPECT_EQ(check_car_path({path.front()}, clearance, v, start, goal, 1), "fewer than two poses");
}

}  // namespace
}  // namespace cganrrt::planner
