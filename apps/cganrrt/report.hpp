#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

#include "cganrrt/core/geometry.hpp"
#include "cganrrt/planner/tree_planner.hpp"

namespace cganrrt::apps {

// Creates an output directory (and its parents) and checks that `first_file` can be written in
// it, so a command fails before its work rather than after. Throws core::InputError.
std::filesystem::path prepare_output_dir(const std::string& dir, const std::string& first_file);

// Writes pretty JSON atomically.
void write_json(const std::string& path, const nlohmann::json& j);

}  // namespace cganrrt::apps
