#include "plan_robot.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <utility>

#include "cganrrt/core/enum.hpp"
#include "cganrrt/core/error.hpp"
#include "cganrrt/core/memory.hpp"
#include "cganrrt/planner/footprint.hpp"
#include "cganrrt/planner/hybrid_astar.hpp"
#include "cganrrt/planner/vehicle_json.hpp"
#include "support.hpp"

namespace cganrrt::guided::detail {
namespace {

bool finite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

std::string given(const std::vector<double>& v) {
  return v.empty() ? std::string("nothing") : "'" + numbers_text(v) + "'";
}

std::string planner_name(const PlanRequest& request) {
  return std::string(core::enum_name(request.planner));
}

class PointRobot final : public Robot {
 public:
  void check_numbers(const std::vector<double>& v, const char* what) const override {
    if (v.size() == 2 && finite(v)) return;
    throw core::InputError(std::string(what) +
                           ": expected x,y, two finite numbers (pixels, x = column; metres in "
                           "the world frame), got " +
                           given(v) +
                           (v.size() == 3 ? " (a yaw needs a car: vehicle.motion dubins or "
                                            "reeds-shepp)"
                                          : ""));
  }

  void check_request(const PlanRequest& request) const override {
    const PlannerSpec& spec = spec_of(request.planner);
    if (spec.guidance == GuidanceKind::kCorridorSe2) {
      throw core::InputError("planner " + planner_name(request) +
                             ": the heading-aware corridor needs a car (vehicle dubins or "
                             "reeds-shepp); the point robot's is the corridor planners'");
    }
    if (spec.search != SearchStage::kNone) {
      throw core::InputError("planner " + planner_name(request) +
                             ": the Hybrid-A* search plans for a car (vehicle dubins or "
                             "reeds-shepp); for the point robot use exact");
    }
  }

  void warn_unused(const PlanRequest& request, std::vector<std::string>& warnings) const override {
    const planner::Vehicle car;
    std::vector<std::string> unused;
    if (request.vehicle.turning_radius != car.turning_radius) {
      unused.emplace_back("vehicle.turning_radius");
    }
    if (request.vehicle.robot_radius != car.robot_radius)
      unused.emplace_back("vehicle.robot_radius");
    if (request.tree.goal_yaw_tolerance != 0) unused.emplace_back("config.goal_yaw_tolerance");
    if (request.reference) unused.emplace_back("reference");
    if (unused.empty()) return;
    std::string names = unused.front();
    for (std::size_t i = 1; i < unused.size(); ++i) names += ", " + unused[i];
    warnings.push_back(names + ": for a car only; the point robot ignores " +
                       (unused.size() > 1 ? "them" : "it") + " (set vehicle.motion for a car)");
  }

  void check_problem(const PlanRequest& request, const core::OccupancyGrid& /*map*/,
                     ResolvedProblem& resolved) const override {
    const planner::Problem& p = resolved.problem;
    if (core::distance(p.start.point(), p.goal.point()) < 1e-9) {
      throw core::InputError("start and goal are the same point (" + numbers_text(request.start) +
                             "); there is nothing to plan");
    }
  }

  void check_reachable(const PlanRequest& /*request*/,
                       const ResolvedProblem& /*resolved*/) const override {}

  std::int64_t default_iterations() const override { return kPointIterations; }
  std::uint64_t tree_node_bytes() const override { return core::bytes_per::kTreeNode; }
  std::uint64_t heading_bytes_per_pixel(const PlanRequest& /*request*/) const override { return 0; }

  bool optimum_is_exact() const override { return true; }

  void set_reference(PlanReport& report, const core::OccupancyGrid& /*map*/,
                     std::shared_ptr<const planner::ClearanceField> /*clearance*/) const override {
    if (report.optimum.exists && !report.optimum.over_budget) {
      report.reference_cost = report.optimum.length;
      report.reference_source = "the exact optimum";
    }
  }

  void explain_unsolved(PlanReport& /*report*/, bool /*interrupted*/) const override {}

  nlohmann::json pose_json(const planner::Pose2& p) const override {
    return planner::pose_json(p, false);
  }
  void add_report_fields(const PlanReport& /*report*/, nlohmann::json& /*j*/) const override {}
};

// A car's start or goal pose must leave room for its footprint.
void check_footprint(const planner::FootprintChecker& checker, const core::Point2& p,
                     const std::vector<double>& given, const char* what,
                     const std::string& map_name) {
  if (checker.point_free(p)) return;
  std::ostringstream out;
  out << what << " " << numbers_text(given) << ": the car's footprint (a disc of radius "
      << checker.robot_radius() << " px) touches an obstacle of " << map_name
      << ": the clearance there is " << checker.clearance().at(p)
      << " px; move it or lower vehicle.robot_radius";
  throw core::InputError(out.str());
}

// " for a car that cannot reverse (...)" for a Dubins car, the end of a warning that its motion
// may be why a problem is unsolvable.
std::string dubins_hint(const planner::Vehicle& vehicle) {
  return vehicle.kind == planner::VehicleKind::kDubins
             ? " for a car that cannot reverse (try vehicle.motion reeds-shepp)"
             : "";
}

class CarRobot final : public Robot {
 public:
  void check_numbers(const std::vector<double>& v, const char* what) const override {
    if (v.size() == 3 && finite(v)) return;
    throw core::InputError(std::string(what) +
                           ": a car needs x,y,yaw, three finite numbers (yaw in degrees from +x "
                           "toward +y in pixels, counterclockwise in the world frame), got " +
                           given(v));
  }

  void check_request(const PlanRequest& request) const override {
    if (spec_of(request.planner).exact) {
      throw core::InputError(
          "planner exact: the exact optimum is the point robot's; a car has none (use rrt, "
          "rrtstar, informed-rrtstar or a guided planner)");
    }
    if (request.stop_within) {
      throw core::InputError(
          "stop_within: a car has no exact optimum to measure against; use iterations or "
          "time_limit");
    }
  }

  void warn_unused(const PlanRequest& /*request*/,
                   std::vector<std::string>& /*warnings*/) const override {}

  void check_problem(const PlanRequest& request, const core::OccupancyGrid& map,
                     ResolvedProblem& resolved) const override {
    const planner::Vehicle& vehicle = request.vehicle;
    const planner::Problem& problem = resolved.problem;
    const int side = std::max(map.width(), map.height());
    if (vehicle.turning_radius > side) {
      std::ostringstream out;
      out << "vehicle.turning_radius: " << vehicle.turning_radius << " px is too large for the "
          << map.width() << "x" << map.height() << " map " << request.map
          << " (a car that turns no tighter cannot turn on it); at most " << side << " px";
      throw core::InputError(out.str());
    }
    resolved.clearance = std::make_shared<const planner::ClearanceField>(map);
    const planner::FootprintChecker checker(resolved.clearance, vehicle.robot_radius);
    check_footprint(checker, problem.start.point(), request.start, "start", request.map);
    check_footprint(checker, problem.goal.point(), request.goal, "goal", request.map);
    // A car may turn on the spot: the same point with another heading is a problem of its own.
    if (core::distance(problem.start.point(), problem.goal.point()) < 1e-9 &&
        std::fabs(planner::wrap_angle(problem.goal.yaw - problem.start.yaw)) < 1e-9) {
      throw core::InputError("start and goal are the same pose (" + numbers_text(request.start) +
                             "); there is nothing to plan");
    }
  }

  void check_reachable(const PlanRequest& request, const ResolvedProblem& resolved) const override {
    const planner::Vehicle& vehicle = request.vehicle;
    if (planner::footprint_may_join(
            planner::footprint_cells(*resolved.clearance, vehicle.robot_radius, 2),
            resolved.problem.start.point(), resolved.problem.goal.point())) {
      return;
    }
    std::ostringstream out;
    out << request.map << ": no way as wide as the car's footprint (a disc of radius "
        << vehicle.robot_radius << " px) joins the start " << numbers_text(request.start)
        << " and the goal " << numbers_text(request.goal)
        << ": a gap between them is narrower than it; lower vehicle.robot_radius or move them";
    throw core::InputError(out.str());
  }

  // A car's node also keeps its heading, the curve from its parent and its heading bin (about
  // three times the bytes).
  std::int64_t default_iterations() const override { return kCarIterations; }
  std::uint64_t tree_node_bytes() const override { return 3 * core::bytes_per::kTreeNode; }
  std::uint64_t heading_bytes_per_pixel(const PlanRequest& request) const override {
    return request.guidance.headings == RegionHeadings::kUniform
               ? 0
               : core::bytes_per::kFlowHeadingPixel;
  }

  bool optimum_is_exact() const override { return false; }

  void set_reference(PlanReport& report, const core::OccupancyGrid& map,
                     std::shared_ptr<const planner::ClearanceField> clearance) const override {
    const PlanRequest& request = report.request;
    if (!request.reference) {
      report.reference_source = "none (a car has no exact optimum; request the reference search)";
      return;
    }
    const auto t0 = std::chrono::steady_clock::now();
    planner::HybridAStar search(map, request.vehicle, planner::reference_search(request.vehicle),
                                std::move(clearance));
    const planner::Problem& p = report.problem;
    const planner::PlanResult r =
        search.solve(p.start, p.goal, planner::seconds(request.optimum_time_limit));
    report.reference_s = seconds_since(t0);
    const bool proven = r.search && r.search->proven;
    report.reference_source =
        std::string("the reference search's ") +
        (proven ? "shortest path" : "best path within optimum_time_limit (not proven shortest)") +
        " (" + std::to_string(planner::reference_search(request.vehicle).heading_bins) +
        " headings, half-length primitives): a drivable path, so at least the optimum";
    if (r.status == planner::PlanStatus::kSolved) report.reference_cost = r.length;
  }

  void explain_unsolved(PlanReport& report, bool interrupted) const override {
    const planner::Vehicle& vehicle = report.request.vehicle;
    if (report.result.status == planner::PlanStatus::kExhausted) {
      report.warnings.push_back(
          "the search expanded every pose its motions reach without reaching the goal: the "
          "turning radius may make the problem unsolvable" +
          dubins_hint(vehicle) + ", or more heading bins may solve it");
    } else if (!report.solved() && !interrupted) {
      std::ostringstream out;
      out << "the car found no path within the budget, though a point robot can reach the goal"
          << (report.optimum.over_budget
                  ? std::string()
                  : " (its shortest path is " + std::to_string(report.optimum.length) + " px)")
          << ": the turning radius or the footprint may make the problem unsolvable"
          << dubins_hint(vehicle) << ", or a larger budget may solve it";
      report.warnings.push_back(out.str());
    }
  }

  nlohmann::json pose_json(const planner::Pose2& p) const override {
    return planner::pose_json(p, true);
  }

  void add_report_fields(const PlanReport& report, nlohmann::json& j) const override {
    using nlohmann::json;
    j["vehicle"] = planner::vehicle_json(report.request.vehicle);
    json dense = json::array();
    for (const planner::DensePose& d : report.dense_path()) {
      json pose = pose_json(d.pose);
      pose.push_back(d.gear);
      dense.push_back(pose);
    }
    j["path_dense"] = dense;
    const planner::OptimalPath& optimum = report.optimum;
    j["lower_bound_2d"] = optimum.exists && !optimum.over_budget ? json(optimum.length) : json();
    if (report.request.reference) j["reference_s"] = report.reference_s;
    if (report.region) j["turning_room"] = report.request.guidance.turning_room ? "on" : "off";
  }
};

}  // namespace

const Robot& robot_of(const planner::Vehicle& vehicle) {
  static const PointRobot point;
  static const CarRobot car;
  if (vehicle.is_car()) return car;
  return point;
}

}  // namespace cganrrt::guided::detail
