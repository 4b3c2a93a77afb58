#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "cganrrt/core/error.hpp"
#include "cganrrt/core/memory.hpp"
#include "plan_robot.hpp"

namespace cganrrt::guided {
namespace detail {
namespace {

// A request's yaw (degrees, in its frame) as the pixel frame's radians.
double resolve_yaw(const std::vector<double>& v, const std::optional<core::WorldFrame>& frame) {
  if (v.size() < 3) return 0.0;
  const double yaw = v[2] * kDegree;
  return frame ? frame->to_pixel_yaw(yaw) : yaw;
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
  robot_of(request.vehicle).check_problem(request, map, resolved);
  return resolved;
}

void warn_unused(const PlanRequest& request, std::vector<std::string>& warnings) {
  robot_of(request.vehicle).warn_unused(request, warnings);
  if (spec_of(request.planner).guidance != GuidanceKind::kCgan && !request.guidance.model.empty()) {
    warnings.push_back("model: only the cgan planners use a model; " +
                       std::string(core::enum_name(request.planner)) + " ignores it");
  }
}

void check_memory_budget(const PlanRequest& request, const core::OccupancyGrid& map,
                         const PlanOutputs& outputs, bool guided) {
  const Robot& robot = robot_of(request.vehicle);
  const std::uint64_t pixels = static_cast<std::uint64_t>(map.width()) * map.height();
  const std::uint64_t nodes = static_cast<std::uint64_t>(iteration_budget(request)) + 2;
  std::uint64_t need = pixels * (core::bytes_per::kMapPixel + outputs.extra_bytes_per_pixel);
  if (!spec_of(request.planner).exact) need += nodes * robot.tree_node_bytes();
  if (guided) {
    need += pixels * (core::bytes_per::kHeatmapPixel + robot.heading_bytes_per_pixel(request));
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
  const detail::Robot& robot = detail::robot_of(request.vehicle);
  robot.check_numbers(request.start, "start");
  robot.check_numbers(request.goal, "goal");
  PlanRequest copy = request;
  core::LimitChecker::check(copy);
  check_guidance(request.guidance);
  if (spec_of(request.planner).exact && !request.guidance.file.empty()) {
    throw core::InputError("guidance " + request.guidance.file +
                           ": the exact planner samples nothing; use the file with rrt, rrtstar "
                           "or informed-rrtstar");
  }
  check_one_source(source_options(spec_of(request.planner).guidance, request.guidance));
  robot.check_request(request);
}

}  // namespace cganrrt::guided
