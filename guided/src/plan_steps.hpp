#pragma once

// The steps of guided::plan, apart (not installed): the request's checks and its problem on the
// map (plan_checks.cpp), the run in named steps (plan_request.cpp), the report's JSON
// (plan_report.cpp), and what differs for the point robot and a car (plan_robot.hpp).
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cganrrt/guided/plan_request.hpp"

namespace cganrrt::guided::detail {

inline constexpr double kDegree = 3.14159265358979323846 / 180;

// "8,32" for the numbers a user gave.
std::string numbers_text(const std::vector<double>& v);

// A request's start and goal on the map, in pixels, with a car's yaws.
planner::Problem resolve_problem(const PlanRequest& request, const core::OccupancyGrid& map,
                                 const std::optional<core::WorldFrame>& frame);

// A request's problem on its map, checked: on the map, in free space, and for a car a turning
// radius that fits the map and a footprint free at start and goal. A car's clearance field is
// built once here for those checks, the planner and the reference search.
struct ResolvedProblem {
  planner::Problem problem;
  std::shared_ptr<const planner::ClearanceField> clearance;  // a car's; null for the point robot
};
ResolvedProblem resolve(const PlanRequest& request, const core::OccupancyGrid& map,
                        const std::optional<core::WorldFrame>& frame);

// The options of `request` that do nothing for it, said once rather than ignored silently.
void warn_unused(const PlanRequest& request, std::vector<std::string>& warnings);

// Refuses a run that would not fit in memory (core::check_memory), before the planner grows its
// tree into the out-of-memory killer. `guided`: the run keeps a region.
void check_memory_budget(const PlanRequest& request, const core::OccupancyGrid& map,
                         const PlanOutputs& outputs, bool guided);

}  // namespace cganrrt::guided::detail
