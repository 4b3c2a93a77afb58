// A car from a program of its own, through the planner library alone: RRT* for a Reeds-Shepp car
// on a map, its path as poses and as stretches in one gear, checked against the footprint.
//   car_plan MAP X,Y,YAW_DEG X,Y,YAW_DEG
#include <cstdio>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "cganrrt/core/enum.hpp"
#include "cganrrt/core/map_io.hpp"
#include "cganrrt/core/rng.hpp"
#include "cganrrt/planner/path_check.hpp"
#include "cganrrt/planner/sampler.hpp"
#include "cganrrt/planner/state_space.hpp"
#include "cganrrt/planner/termination.hpp"
#include "cganrrt/planner/tree_planner.hpp"

namespace {

constexpr double kDegree = 3.14159265358979323846 / 180;

cganrrt::planner::Pose2 parse_pose(const std::string& text) {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
  if (std::sscanf(text.c_str(), "%lf,%lf,%lf", &x, &y, &yaw) != 3) {
    throw std::invalid_argument("expected X,Y,YAW_DEG, got '" + text + "'");
  }
  return {x, y, yaw * kDegree};
}

}  // namespace

int main(int argc, char** argv) {
  using namespace cganrrt;
  if (argc != 4) {
    std::fprintf(stderr, "usage: %s MAP X,Y,YAW_DEG X,Y,YAW_DEG\n", argv[0]);
    return 2;
  }
  try {
    const core::OccupancyGrid map = core::load_map(argv[1]);
    const planner::Problem problem{parse_pose(argv[2]), parse_pose(argv[3])};

    planner::Vehicle car;
    car.kind = planner::VehicleKind::kReedsShepp;
    car.turning_radius = 12;  // px
    car.robot_radius = 2;     // px: the disc footprint
    planner::PlannerConfig config;
    config.connection = planner::Connection::kRrtStar;
    planner::TreePlanner rrtstar(map, car, config);

    const auto sampler = planner::make_sampler(map, planner::Guidance{});  // uniform
    core::Rng rng(1);
    const planner::PlanResult result =
        rrtstar.solve(problem, *sampler, rng, planner::iterations(20000) | planner::seconds(5));
    if (result.status != planner::PlanStatus::kSolved) {
      std::printf("status %s\n", std::string(core::enum_name(result.status)).c_str());
      return 1;
    }
    // The path every 0.1 px of arc, each pose with its gear; the stretches between changes of
    // gear, as a controller follows them; and the footprint check of the whole path.
    const std::vector<planner::DensePose> dense =
        planner::dense_path(rrtstar.steering(), result, 0.1);
    const std::vector<planner::GearRun> runs = planner::gear_runs(dense, 0.5);
    const std::string fault =
        planner::check_car_path(dense, rrtstar.clearance(), car, problem.start, problem.goal, 0.1);
    std::printf("status solved length %.3f poses %zu gear_runs %zu path_check %s\n", result.length,
                result.path.size(), runs.size(), fault.empty() ? "ok" : fault.c_str());
    const planner::Pose2& end = result.path.back();
    std::printf("end %.3f,%.3f,%.3f\n", end.x, end.y, end.yaw / kDegree);
    return fault.empty() ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
