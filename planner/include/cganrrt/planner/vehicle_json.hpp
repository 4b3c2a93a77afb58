#pragma once

// A car as JSON, the form every record uses (manifest.jsonl, plan --json, bench, eval's
// maps.jsonl): {"motion", "turning_radius", "robot_radius"}.
#include <nlohmann/json.hpp>

#include <string>

#include "cganrrt/core/enum.hpp"
#include "cganrrt/planner/tree_planner.hpp"

namespace cganrrt::planner {

inline nlohmann::json vehicle_json(const Vehicle& v) {
  return {{"motion", std::string(core::enum_name(v.kind))},
          {"turning_radius", v.turning_radius},
          {"robot_radius", v.robot_radius}};
}

}  // namespace cganrrt::planner
