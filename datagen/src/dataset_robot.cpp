#include "dataset_robot.hpp"

#include <cmath>

#include "cganrrt/core/enum.hpp"
#include "cganrrt/core/error.hpp"
#include "cganrrt/core/render.hpp"
#include "cganrrt/planner/state_space.hpp"
#include "cganrrt/planner/vehicle_json.hpp"

namespace cganrrt::datagen::detail {

namespace {

// A car problem whose first this many truth runs all fail is drawn again: a start or goal pose
// the car cannot leave or reach (facing a wall closer than its turning circle) within the budget.
constexpr int kCarProbeRuns = 3;

class PointRobot final : public DatasetRobot {
 public:
  void validate(const DatagenConfig& config, const ConfigFail& fail) const override {
    if (config.ground_truth.source != TruthSource::kRrt) {
      fail("ground_truth.source", std::string(core::enum_name(config.ground_truth.source)) +
                                      " draws the car lattice's corridor; it needs a car "
                                      "(vehicle.motions dubins or reeds-shepp)");
    }
  }
  planner::Vehicle draw(const VehicleConfig&, planner::Problem&, core::Rng&) const override {
    return {};
  }
  bool gives_up(int, bool) const override { return false; }
  bool redraws_without_truth() const override { return false; }
  core::Path truth_path(const planner::TreePlanner&,
                        const planner::PlanResult& result) const override {
    return result.points();
  }
  std::string_view redraw_hint() const override { return ""; }
  void draw_problem(core::RgbImage& image, const planner::Problem& problem,
                    const RenderConfig& render) const override {
    core::draw_problem(image, problem.start.point(), problem.goal.point(), render.disc_radius);
  }
  void add_manifest_fields(const Sample&, nlohmann::json&) const override {}
};

class CarRobot final : public DatasetRobot {
 public:
  void validate(const DatagenConfig& config, const ConfigFail& fail) const override {
    const VehicleConfig& v = config.vehicle;
    if (v.turning_radius_max * 2 > config.size) {
      fail("vehicle.turning_radius_max",
           "a car that turns no tighter than " + std::to_string(v.turning_radius_max) +
               " px cannot turn around on a " + std::to_string(config.size) +
               " px map; at most size / 2");
    }
    if (v.robot_radius + 1 > config.problem.clearance) {
      fail("vehicle.robot_radius",
           "must be at most problem.clearance - 1, so that the footprint is free at start and "
           "goal");
    }
  }
  // A motion of `config.motions` and a turning radius in its range, then the two headings.
  planner::Vehicle draw(const VehicleConfig& config, planner::Problem& problem,
                        core::Rng& rng) const override {
    planner::Vehicle v;
    const std::string& motion = config.motions[rng.below(config.motions.size())];
    const auto kind = core::parse_enum<planner::VehicleKind>(motion);
    CGANRRT_CHECK(kind.has_value(), "unknown vehicle motion '" << motion << "'");
    v.kind = *kind;
    v.turning_radius = rng.uniform(config.turning_radius_min, config.turning_radius_max);
    v.robot_radius = config.robot_radius;
    problem.start.yaw = rng.uniform(0.0, 2 * M_PI);
    problem.goal.yaw = rng.uniform(0.0, 2 * M_PI);
    return v;
  }
  bool gives_up(int runs_made, bool any_solved) const override {
    return runs_made == kCarProbeRuns && !any_solved;
  }
  bool redraws_without_truth() const override { return true; }
  core::Path truth_path(const planner::TreePlanner& rrt,
                        const planner::PlanResult& result) const override {
    core::Path dense;
    for (const planner::DensePose& d : planner::dense_path(rrt.steering(), result, 1.0)) {
      dense.push_back({d.pose.x, d.pose.y});
    }
    return dense;
  }
  std::string_view redraw_hint() const override { return ", or lower the turning radii"; }
  void draw_problem(core::RgbImage& image, const planner::Problem& problem,
                    const RenderConfig& render) const override {
    core::draw_problem(image, problem.start.point(), problem.start.yaw, problem.goal.point(),
                       problem.goal.yaw, render.disc_radius, render.heading_length);
  }
  void add_manifest_fields(const Sample& s, nlohmann::json& line) const override {
    line["vehicle"] = planner::vehicle_json(s.vehicle);
    line["start_yaw"] = s.problem.start.yaw * 180.0 / M_PI;
    line["goal_yaw"] = s.problem.goal.yaw * 180.0 / M_PI;
  }
};

const PointRobot kPoint;
const CarRobot kCar;

}  // namespace

const DatasetRobot& dataset_robot(const VehicleConfig& config) {
  if (config.is_car()) return kCar;
  return kPoint;
}

const DatasetRobot& dataset_robot(const planner::Vehicle& vehicle) {
  if (vehicle.is_car()) return kCar;
  return kPoint;
}

}  // namespace cganrrt::datagen::detail
