#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "cganrrt/core/error.hpp"
#include "cganrrt/core/memory.hpp"
#include "plan_steps.hpp"

namespace cganrrt::guided {
namespace detail {
namespace {

void check_point_numbers(const std::vector<double>& v, const char* what, bool car) {
  const bool finite = std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
  const std::string got = v.empty() ? std::string("nothing") : "'" + numbers_text(v) + "'";
  if (car && (v.size() != 3 || !finite)) {
    throw core::InputError(std::string(what) +
                           ": a car needs x,y,yaw, three finite numbers (yaw in degrees from +x "
                           "toward +y in pixels, counterclockwise in the world frame), got " +
                           got);
  }
  if (!car && (v.size() != 2 || !finite)) {
    throw core::InputError(std::string(what) +
                           ": expected x,y, two finite numbers (pixels, x = column; metres in "
                           "the world frame), got " +
                           got +
                           (v.size() == 3 ? " (a yaw needs a car: vehicle.motion dubins or "
                                            "reeds-shepp)"
                                          : ""));
  }
}

// A request's yaw (degrees, in its frame) as the pixel frame's radians.
double resolve_yaw(const std::vector<double>& v, const std::optional<core::WorldFrame>& frame) {
  if (v.size() < 3) return 0.0;
  const double yaw = v[2] * kDegree;
  return frame ? frame->to_pixel_yaw(yaw) : yaw;
}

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

// A request's point on the map, in pixels, checked to lie on it in free space.
core::Point2 resolve_point(const std::vector<double>& v, const char* what,
                           const core::OccupancyGrid& map, const std::string& map_name,
                           const std::optional<core::WorldFrame>& frame) {
  const core::Point2 p{v[0], v[1]};
  if (!frame) {
    core::check_point_on_map(map, p, what, map_name);
    return p;
  }
  const core::Point2 px = frame->to_pixel(p);
  core::check_point_on_map(
      map, px, std::string(what) + " " + numbers_text(v) + " m in the map frame, pixel", map_name);
  return px;
}

}  // namespace

planner::Problem resolve_problem(const PlanRequest& request, const core::OccupancyGrid& map,
                                 const std::optional<core::WorldFrame>& frame) {
  planner::Problem problem{resolve_point(request.start, "start", map, request.map, frame),
                           resolve_point(request.goal, "goal", map, request.map, frame)};
  problem.start.yaw = resolve_yaw(request.start, frame);
  problem.goal.yaw = resolve_yaw(request.goal, frame);
  return problem;
}

ResolvedProblem resolve(const PlanRequest& request, const core::OccupancyGrid& map,
                        const std::optional<core::WorldFrame>& frame) {
  ResolvedProblem resolved{resolve_problem(request, map, frame), nullptr};
  const planner::Problem& problem = resolved.problem;
  const planner::Vehicle& vehicle = request.vehicle;
  const std::string& map_name = request.map;
  if (vehicle.is_car()) {
    const int side = std::max(map.width(), map.height());
    if (vehicle.turning_radius > side) {
      std::ostringstream out;
      out << "vehicle.turning_radius: " << vehicle.turning_radius << " px is too large for the "
          << map.width() << "x" << map.height() << " map " << map_name
          << " (a car that turns no tighter cannot turn on it); at most " << side << " px";
      throw core::InputError(out.str());
    }
    resolved.clearance = std::make_shared<const planner::ClearanceField>(map);
    const planner::FootprintChecker checker(resolved.clearance, vehicle.robot_radius);
    check_footprint(checker, problem.start.point(), request.start, "start", map_name);
    check_footprint(checker, problem.goal.point(), request.goal, "goal", map_name);
  }
  // A car may turn on the spot: the same point with another heading is a problem of its own.
  if (core::distance(problem.start.point(), problem.goal.point()) < 1e-9 &&
      (!vehicle.is_car() ||
       std::fabs(planner::wrap_angle(problem.goal.yaw - problem.start.yaw)) < 1e-9)) {
    throw core::InputError("start and goal are the same " +
                           std::string(vehicle.is_car() ? "pose" : "point") + " (" +
                           numbers_text(request.start) + "); there is nothing to plan");
  }
  return resolved;
}

void warn_unused(const PlanRequest& request, std::vector<std::string>& warnings) {
  if (!request.vehicle.is_car()) {
    const planner::Vehicle car;
    std::vector<std::string> unused;
    if (request.vehicle.turning_radius != car.turning_radius) {
      unused.emplace_back("vehicle.turning_radius");
    }
    if (request.vehicle.robot_radius != car.robot_radius)
      unused.emplace_back("vehicle.robot_radius");
    if (request.tree.goal_yaw_tolerance != 0) unused.emplace_back("config.goal_yaw_tolerance");
    if (request.reference) unused.emplace_back("reference");
    if (!unused.empty()) {
      std::string names = unused.front();
      for (std::size_t i = 1; i < unused.size(); ++i) names += ", " + unused[i];
      warnings.push_back(names + ": for a car only; the point robot ignores " +
                         (unused.size() > 1 ? "them" : "it") + " (set vehicle.motion for a car)");
    }
  }
  if (spec_of(request.planner).guidance != GuidanceKind::kCgan && !request.guidance.model.empty()) {
    warnings.push_back("model: only the cgan planners use a model; " +
                       std::string(core::enum_name(request.planner)) + " ignores it");
  }
}

void check_memory_budget(const PlanRequest& request, const core::OccupancyGrid& map,
                         const PlanOutputs& outputs, bool guided) {
  const planner::Vehicle& vehicle = request.vehicle;
  const std::uint64_t pixels = static_cast<std::uint64_t>(map.width()) * map.height();
  const std::uint64_t nodes = static_cast<std::uint64_t>(request.iteration_budget()) + 2;
  std::uint64_t need = pixels * (core::bytes_per::kMapPixel + outputs.extra_bytes_per_pixel);
  // A car's node also keeps its heading, the curve from its parent and its heading bin
  // (about three times the bytes).
  if (!spec_of(request.planner).exact) {
    need += nodes * core::bytes_per::kTreeNode * (vehicle.is_car() ? 3 : 1);
  }
  if (guided) {
    need += pixels * (core::bytes_per::kHeatmapPixel +
                      (vehicle.is_car() && request.guidance.headings == RegionHeadings::kFlow
                           ? core::bytes_per::kFlowHeadingPixel
                           : 0));
  }
  core::check_memory(
      need,
      std::to_string(pixels) + " map pixels and up to " + std::to_string(nodes) + " tree nodes",
      "lower iterations, the picture's scale or the map size");
}

std::string numbers_text(const std::vector<double>& v) {
  std::ostringstream out;
  for (std::size_t i = 0; i < v.size(); ++i) out << (i ? "," : "") << v[i];
  return out.str();
}

}  // namespace detail

void check_guidance(const GuidanceOptions& options) {
  GuidanceOptions copy = options;
  core::LimitChecker::check(copy);
  if (options.mirrored_samples && options.samples < 2) {
    throw core::InputError("mirrored_samples: needs samples > 1 (one sample has nothing to merge)");
  }
}

void check_request(const PlanRequest& request) {
  const bool car = request.vehicle.is_car();
  detail::check_point_numbers(request.start, "start", car);
  detail::check_point_numbers(request.goal, "goal", car);
  PlanRequest copy = request;
  core::LimitChecker::check(copy);
  check_guidance(request.guidance);
  if (spec_of(request.planner).exact && !request.guidance.file.empty()) {
    throw core::InputError("guidance " + request.guidance.file +
                           ": the exact planner samples nothing; use the file with rrt, rrtstar "
                           "or informed-rrtstar");
  }
  check_one_source(source_options(spec_of(request.planner).guidance, request.guidance));
  if (car && spec_of(request.planner).exact) {
    throw core::InputError(
        "planner exact: the exact optimum is the point robot's; a car has none (use rrt, "
        "rrtstar, informed-rrtstar or a guided planner)");
  }
  if (!car && spec_of(request.planner).guidance == GuidanceKind::kCorridorSe2) {
    throw core::InputError("planner " + std::string(core::enum_name(request.planner)) +
                           ": the heading-aware corridor needs a car (vehicle dubins or "
                           "reeds-shepp); the point robot's is the corridor planners'");
  }
  if (!car && spec_of(request.planner).search != SearchStage::kNone) {
    throw core::InputError("planner " + std::string(core::enum_name(request.planner)) +
                           ": the Hybrid-A* search plans for a car (vehicle dubins or "
                           "reeds-shepp); for the point robot use exact");
  }
  if (spec_of(request.planner).search == SearchStage::kOnly && !request.guidance.file.empty()) {
    throw core::InputError("guidance " + request.guidance.file +
                           ": hybrid-astar samples nothing; use the file with "
                           "hybrid-astar-rrtstar, whose refining tree samples from it");
  }
  if (car && request.stop_within) {
    throw core::InputError(
        "stop_within: a car has no exact optimum to measure against; use iterations or "
        "time_limit");
  }
}

}  // namespace cganrrt::guided
