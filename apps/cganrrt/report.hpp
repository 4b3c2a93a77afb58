#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

#include "cganrrt/core/geometry.hpp"
#include "cganrrt/planner/tree_planner.hpp"

namespace cganrrt::apps {

nlohmann::json to_json(const core::Path& path);
nlohmann::json to_json(const planner::Milestone& m);
// Every recorded field of a run (status, path, length, iterations, nodes, time_s,
// first_solution, improvements).
nlohmann::json to_json(const planner::PlanResult& r);

// Creates an output directory (and its parents) and checks that `first_file` can be written in
// it, so a command fails before its work rather than after. Throws core::InputError.
std::filesystem::path prepare_output_dir(const std::string& dir, const std::string& first_file);

// Writes pretty JSON atomically.
void write_json(const std::string& path, const nlohmann::json& j);

}  // namespace cganrrt::apps
