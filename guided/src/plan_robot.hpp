#pragma once

// What guided::plan does differently for the point robot and for a car (not installed), behind
// one interface that the plan steps call without asking which robot they serve: a pose's numbers,
// the options and problems each can plan, the reference cost, the warnings that explain an
// unsolved run and the report's poses. robot_of() picks the implementation from the vehicle.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "plan_steps.hpp"

namespace cganrrt::guided::detail {

class Robot {
 public:
  virtual ~Robot() = default;

  // Refuses a request's start or goal (`what`) whose numbers are not one pose of this robot:
  // x,y for the point robot, x,y,yaw for a car.
  virtual void check_numbers(const std::vector<double>& numbers, const char* what) const = 0;
  // Refuses a planner or an option this robot cannot use.
  virtual void check_request(const PlanRequest& request) const = 0;
  // The options of `request` that do nothing for this robot, said once.
  virtual void warn_unused(const PlanRequest& request,
                           std::vector<std::string>& warnings) const = 0;
  // Checks a resolved problem on its map (a car's turning radius, its footprint at start and
  // goal, start and goal apart) and keeps what the run reuses (a car's clearance field).
  virtual void check_problem(const PlanRequest& request, const core::OccupancyGrid& map,
                             ResolvedProblem& resolved) const = 0;
  // After the 2-D optimum proved the goal reachable: refuses a goal that only a point reaches.
  virtual void check_reachable(const PlanRequest& request,
                               const ResolvedProblem& resolved) const = 0;
  // The iteration budget of a request that names none (kPointIterations, kCarIterations).
  virtual std::int64_t default_iterations() const = 0;
  // The bytes of one tree node, and of the region's headings per map pixel.
  virtual std::uint64_t tree_node_bytes() const = 0;
  virtual std::uint64_t heading_bytes_per_pixel(const PlanRequest& request) const = 0;
  // Whether the 2-D exact optimum is this robot's optimum (a car's is only a lower bound).
  virtual bool optimum_is_exact() const = 0;
  // The report's reference cost and its source (PlanReport::reference_cost).
  virtual void set_reference(PlanReport& report, const core::OccupancyGrid& map,
                             std::shared_ptr<const planner::ClearanceField> clearance) const = 0;
  // The warnings that explain a run which ended without a path.
  virtual void explain_unsolved(PlanReport& report, bool interrupted) const = 0;
  // A pose as the report writes it, and the report's fields of this robot alone.
  virtual nlohmann::json pose_json(const planner::Pose2& pose) const = 0;
  virtual void add_report_fields(const PlanReport& report, nlohmann::json& j) const = 0;
};

// The robot of `vehicle`: the point robot or a car.
const Robot& robot_of(const planner::Vehicle& vehicle);

// The request's iteration budget: its own, or its robot's default.
inline std::int64_t iteration_budget(const PlanRequest& request) {
  return request.iterations ? *request.iterations : robot_of(request.vehicle).default_iterations();
}

}  // namespace cganrrt::guided::detail
