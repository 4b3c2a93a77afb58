#include "cganrrt/datagen/dataset_reader.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>

#include "cganrrt/core/enum.hpp"
#include "cganrrt/core/error.hpp"
#include "cganrrt/core/image.hpp"
#include "cganrrt/core/map_io.hpp"
#include "cganrrt/planner/optimum.hpp"

namespace cganrrt::datagen {
namespace fs = std::filesystem;

DatasetEntry parse_manifest_entry(const std::string& line, const std::string& dir,
                                  const std::string& where) {
  const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
  const auto bad = [&](const std::string& why) { return core::InputError(where + ": " + why); };
  if (j.is_discarded() || !j.is_object()) throw bad("not a JSON object");
  DatasetEntry e;
  try {
    e.split = j.at("split").get<std::string>();
    e.index = j.at("index").get<std::size_t>();
    e.family = j.at("family").get<std::string>();
    const fs::path file = j.at("file").get<std::string>();
    if (file.empty() || file.is_absolute() ||
        std::any_of(file.begin(), file.end(), [](const fs::path& p) { return p == ".."; })) {
      throw bad("file '" + file.string() + "' must be a path inside the dataset directory");
    }
    e.file = (fs::path(dir) / file).string();
    const auto point = [&](const char* key) {
      const auto& p = j.at(key);
      if (!p.is_array() || p.size() != 2) throw bad(std::string(key) + ": expected [x, y]");
      return core::Point2{p.at(0).get<double>(), p.at(1).get<double>()};
    };
    e.problem = {point("start"), point("goal")};
    e.optimal_length = j.at("optimal_length").get<double>();
    if (j.contains("bytes")) e.bytes = j.at("bytes").get<std::int64_t>();
    if (j.contains("vehicle")) {
      const auto& v = j.at("vehicle");
      const auto kind = core::parse_enum<planner::VehicleKind>(v.at("motion").get<std::string>());
      if (!kind)
        throw bad("vehicle.motion: expected one of " + core::enum_choices<planner::VehicleKind>());
      e.vehicle.kind = *kind;
      e.vehicle.turning_radius = v.at("turning_radius").get<double>();
      e.vehicle.robot_radius = v.at("robot_radius").get<double>();
      e.problem.start.yaw = j.at("start_yaw").get<double>() * M_PI / 180.0;
      e.problem.goal.yaw = j.at("goal_yaw").get<double>() * M_PI / 180.0;
      if (!(e.vehicle.turning_radius > 0) || !(e.vehicle.robot_radius >= 0) ||
          !std::isfinite(e.vehicle.turning_radius) || !std::isfinite(e.vehicle.robot_radius) ||
          !std::isfinite(e.problem.start.yaw) || !std::isfinite(e.problem.goal.yaw)) {
        throw bad("vehicle radii and yaws must be finite, the turning radius > 0");
      }
    }
  } catch (const nlohmann::json::exception& ex) {
    throw bad(std::string("missing or wrong field: ") + ex.what());
  }
  for (const double v : {e.problem.start.x, e.problem.start.y, e.problem.goal.x, e.problem.goal.y,
                         e.optimal_length}) {
    if (!std::isfinite(v) || v < 0)
      throw bad("start, goal and optimal_length must be finite, >= 0");
  }
  return e;
}

std::vector<DatasetEntry> read_dataset(const std::string& dir,
                                       const std::vector<std::string>& splits, int limit) {
  const fs::path manifest = fs::path(dir) / "manifest.jsonl";
  std::ifstream in(manifest);
  if (!in) {
    throw core::InputError(manifest.string() +
                           ": cannot open; is this a finished dataset (cganrrt datagen --out " +
                           dir + ")?");
  }
  std::map<std::string, int> taken;
  std::vector<DatasetEntry> out;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    DatasetEntry e =
        parse_manifest_entry(line, dir, manifest.string() + ": line " + std::to_string(line_no));
    if (std::find(splits.begin(), splits.end(), e.split) == splits.end()) continue;
    if (limit > 0 && taken[e.split] >= limit) continue;
    ++taken[e.split];
    out.push_back(std::move(e));
  }
  for (const auto& s : splits) {
    if (!taken.count(s)) throw core::InputError(manifest.string() + ": no samples of split " + s);
  }
  return out;
}

void check_images(const std::vector<DatasetEntry>& entries) {
  for (const DatasetEntry& e : entries) {
    std::ifstream in(e.file, std::ios::binary);
    if (!in) throw core::InputError(e.file + ": no such file (listed in the dataset manifest)");
    char head[24] = {};
    in.read(head, sizeof head);
    std::int64_t w = 0;
    std::int64_t h = 0;
    if (!core::png_size(std::string_view(head, static_cast<std::size_t>(in.gcount())), w, h)) {
      throw core::InputError(e.file + ": not a PNG image (truncated or replaced?)");
    }
    if (h == 0 || w != 2 * h) {
      throw core::InputError(e.file + ": expected input and target side by side (2:1), got " +
                             std::to_string(w) + "x" + std::to_string(h));
    }
    in.seekg(0, std::ios::end);
    if (e.bytes >= 0 && static_cast<std::int64_t>(in.tellg()) != e.bytes) {
      throw core::InputError(e.file + ": " + std::to_string(static_cast<std::int64_t>(in.tellg())) +
                             " bytes, but the manifest recorded " + std::to_string(e.bytes) +
                             " (truncated or replaced?)");
    }
  }
}

DatasetSample load_sample(const DatasetEntry& entry) {
  const core::RgbImage image = core::load_rgb_image(entry.file);
  if (image.width != 2 * image.height) {
    throw core::InputError(entry.file + ": expected input and target side by side (2:1), got " +
                           std::to_string(image.width) + "x" + std::to_string(image.height));
  }
  const int s = image.height;
  DatasetSample out{core::RgbImage(s, s), core::RgbImage(s, s), {}};
  for (int y = 0; y < s; ++y) {
    for (int x = 0; x < s; ++x) {
      out.input.set(x, y, image.at(x, y));
      out.target.set(x, y, image.at(x + s, y));
    }
  }
  out.map = core::occupancy_from_image(out.input);
  return out;
}

ScaledProblem scale_problem(const core::OccupancyGrid& map, const planner::Problem& problem,
                            double optimal_length, double k) {
  if (k == 1.0) return {map, problem, optimal_length, std::nullopt};
  ScaledProblem out;
  out.map = core::OccupancyGrid(core::resampled(map.to_grid(), k));
  // A car's headings stay.
  out.problem = {{k * problem.start.point(), problem.start.yaw},
                 {k * problem.goal.point(), problem.goal.yaw}};
  planner::OptimalPath optimum =
      planner::shortest_path(out.map, out.problem.start.point(), out.problem.goal.point());
  if (!optimum.exists || optimum.over_budget) {
    throw core::InputError("--scale " + std::to_string(k) +
                           ": the scaled problem has no path (or no exact optimum in budget)");
  }
  out.optimal_length = optimum.length;
  out.optimum = std::move(optimum);
  return out;
}

}  // namespace cganrrt::datagen
