#pragma once

// A car and a pose as JSON, the forms every record uses (manifest.jsonl, plan --json, bench,
// eval's maps.jsonl, run records).
#include <nlohmann/json.hpp>

#include <string>

#include "cganrrt/core/enum.hpp"
#include "cganrrt/planner/tree_planner.hpp"

namespace cganrrt::planner {

// {"motion", "turning_radius", "robot_radius"}.
inline nlohmann::json vehicle_json(const Vehicle& v) {
  return {{"motion", std::string(core::enum_name(v.kind))},
          {"turning_radius", v.turning_radius},
          {"robot_radius", v.robot_radius}};
}

// [x, y], or with its yaw [x, y, yaw] (a car's; degrees from +x toward +y).
inline nlohmann::json pose_json(const Pose2& p, bool with_yaw) {
  if (!with_yaw) return {p.x, p.y};
  return {p.x, p.y, p.yaw / (3.14159265358979323846 / 180)};
}

}  // namespace cganrrt::planner
