#include "report.hpp"

#include <cmath>

#include "cganrrt/core/enum.hpp"
#include "cganrrt/core/error.hpp"
#include "cganrrt/core/files.hpp"

namespace cganrrt::apps {

nlohmann::json to_json(const core::Path& path) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& p : path) out.push_back({p.x, p.y});
  return out;
}

nlohmann::json to_json(const planner::Milestone& m) {
  return {
      {"time_s", m.time_s}, {"iteration", m.iteration}, {"nodes", m.nodes}, {"length", m.length}};
}

nlohmann::json to_json(const planner::PlanResult& r) {
  nlohmann::json improvements = nlohmann::json::array();
  for (const auto& m : r.improvements) improvements.push_back(to_json(m));
  return {{"status", std::string(core::enum_name(r.status))},
          {"path", to_json(r.path)},
          {"length", std::isfinite(r.length) ? nlohmann::json(r.length) : nlohmann::json()},
          {"iterations", r.iterations},
          {"nodes", r.nodes},
          {"time_s", r.time_s},
          {"first_solution", r.first_solution ? to_json(*r.first_solution) : nlohmann::json()},
          {"improvements", improvements}};
}

std::filesystem::path prepare_output_dir(const std::string& dir, const std::string& first_file) {
  const std::filesystem::path out(dir);
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) throw core::InputError(dir + ": cannot create: " + ec.message());
  core::check_writable((out / first_file).string());
  return out;
}

void write_json(const std::string& path, const nlohmann::json& j) {
  core::write_file_atomic(path, j.dump(2) + "\n");
}

}  // namespace cganrrt::apps
