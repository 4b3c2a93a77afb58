#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "cganrrt/core/enum.hpp"
#include "json_archive.hpp"
#include "plan_robot.hpp"

namespace cganrrt::guided {
namespace {

nlohmann::json to_json(const core::Path& path) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& p : path) out.push_back({p.x, p.y});
  return out;
}

nlohmann::json to_json(const planner::Milestone& m) {
  return {
      {"time_s", m.time_s}, {"iteration", m.iteration}, {"nodes", m.nodes}, {"length", m.length}};
}

nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nullptr; }

}  // namespace

std::vector<planner::DensePose> PlanReport::dense_path(double spacing) const {
  if (result.curves.empty()) return {};  // straight segments: the path is its own dense path
  const planner::CarSteering steering(request.vehicle.motion(), request.vehicle.turning_radius);
  return planner::dense_path(steering, result, spacing);
}

std::size_t PlanReport::region_px() const {
  if (!region) return 0;
  return static_cast<std::size_t>(std::count_if(
      region->weight.cells().begin(), region->weight.cells().end(), [](float v) { return v > 0; }));
}

std::optional<double> PlanReport::optimal_length() const {
  if (!optimum.exists || optimum.over_budget) return std::nullopt;
  if (!detail::robot_of(request.vehicle).optimum_is_exact()) return std::nullopt;
  return optimum.length;
}

std::vector<std::vector<double>> PlanReport::path_numbers() const {
  const detail::Robot& robot = detail::robot_of(request.vehicle);
  std::vector<std::vector<double>> out;
  out.reserve(result.path.size());
  for (const planner::Pose2& p : result.path) {
    out.push_back(robot.pose_json(p).get<std::vector<double>>());
  }
  return out;
}

std::string PlanReport::to_json() const {
  using nlohmann::json;
  const planner::PlanResult& r = result;
  json improvements = json::array();
  for (const auto& m : r.improvements) improvements.push_back(guided::to_json(m));
  const detail::Robot& robot = detail::robot_of(request.vehicle);
  json j = {{"status", std::string(core::enum_name(r.status))},
            {"path", path_numbers()},
            {"length", finite_or_null(r.length)},
            {"iterations", r.iterations},
            {"nodes", r.nodes},
            {"time_s", r.time_s},
            {"first_solution", r.first_solution ? guided::to_json(*r.first_solution) : json()},
            {"improvements", improvements}};
  const std::optional<double> known = optimal_length();
  j["optimal_length"] = known ? json(*known) : json();
  j["reference_cost"] = reference_cost ? finite_or_null(*reference_cost) : json();
  j["reference_source"] = reference_source;
  j["optimal_path"] = guided::to_json(optimum.path);
  j["optimum_over_budget"] = optimum.over_budget;
  j["optimum_time_s"] = optimum_time_s;
  j["seed"] = request.seed;
  j["planner"] = std::string(core::enum_name(request.planner));
  j["map"] = request.map;
  j["start"] = robot.pose_json(problem.start);
  j["goal"] = robot.pose_json(problem.goal);
  j["termination"] = termination;
  if (r.search) {
    const planner::SearchStats& st = *r.search;
    j["search"] = {{"expansions", st.expansions},
                   {"heuristic_s", st.heuristic_s},
                   {"search_s", st.search_s},
                   {"analytic_tries", st.analytic_tries},
                   {"primitive_length", st.primitive_length}};
  }
  robot.add_report_fields(*this, j);
  j["frame"] = std::string(core::enum_name(request.frame));
  if (frame) {
    json in_metres = json::array();
    for (const planner::Pose2& q : r.path) {
      const core::Point2 w = frame->to_world(q.point());
      in_metres.push_back(robot.pose_json({w.x, w.y, frame->to_world_yaw(q.yaw)}));
    }
    j["path_world"] = in_metres;
    j["length_world"] = r.path.empty() ? json() : json(r.length * frame->resolution);
    j["optimal_length_world"] = known ? json(*known * frame->resolution) : json();
    j["resolution"] = frame->resolution;
    j["origin"] = {frame->origin_x, frame->origin_y, frame->yaw};
  }
  j["config"] = detail::JsonArchive::to_json(request.tree);
  j["goal_bias"] = request.goal_bias;
  j["uniform"] = std::string(core::enum_name(request.uniform));
  const GuidanceOptions& g = request.guidance;
  if (region) {
    j["guidance"] = guidance;
    j["guidance_s"] = region->guidance_s;
    j["inference"] = std::string(core::enum_name(g.inference));
    j["guided_from_iteration"] = guided_from_iteration;
    j["guidance_share"] = g.share;
    j["region_connect"] = g.region_connect ? "on" : "off";
    j["region_bridge_px"] = region->bridge_px;
    j["region_px"] = region_px();
    if (spec_of(request.planner).guidance == GuidanceKind::kCgan) {
      j["inference_s"] = region->guidance_s;   // the generator's share of guidance_s
      j["model_load_s"] = model_load_s;        // loading gen.pt and a warm-up; not in time_s
      j["libtorch_load_s"] = libtorch_load_s;  // opening LibTorch first; not in time_s
      j["model"] = guidance;
      j["samples"] = g.samples;
      j["mirrored_samples"] = g.mirrored_samples;
      j["region_grow"] = g.region_grow;
      j["reduction"] = std::string(core::enum_name(g.reduction));
      j["model_view_mode"] = std::string(core::enum_name(g.model_view));
      if (region->view) {
        const ModelView& v = *region->view;
        j["model_view"] = {{"size", v.size}, {"scale", v.scale}, {"padding", {v.pad_x, v.pad_y}}};
      }
    }
  }
  if (spec_of(request.planner).guidance == GuidanceKind::kCorridor ||
      spec_of(request.planner).guidance == GuidanceKind::kCorridorSe2) {
    j["corridor_slack"] = g.corridor_slack;
  }
  j["warnings"] = warnings;
  j["request"] = detail::JsonArchive::to_json(request);
  return j.dump(2) + "\n";
}

}  // namespace cganrrt::guided
