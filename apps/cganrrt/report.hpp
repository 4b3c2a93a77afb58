#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "cganrrt/core/geometry.hpp"
#include "cganrrt/planner/tree_planner.hpp"

namespace cganrrt::apps {

// A command's output directory: created (with its parents) and checked, so that `first_file` can
// be written in it, before the command's work rather than after. Throws core::InputError. The
// directories it created are removed again when it goes out of scope with nothing in them (the
// command failed before writing anything), so that a failed command leaves no empty directory.
class OutputDir {
 public:
  OutputDir(const std::string& dir, const std::string& first_file);
  ~OutputDir();
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  std::vector<std::filesystem::path> created_;  // the deepest first
};

// Writes pretty JSON atomically.
void write_json(const std::string& path, const nlohmann::json& j);

}  // namespace cganrrt::apps
