// The manifest: one JSON line per sample, written as samples finish and read back when a run
// resumes or shards are merged.
#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>

#include "cganrrt/core/enum.hpp"
#include "cganrrt/core/files.hpp"
#include "cganrrt/datagen/dataset.hpp"
#include "dataset_internal.hpp"
#include "dataset_robot.hpp"

namespace cganrrt::datagen {

namespace fs = std::filesystem;
using detail::split_name;

std::string sample_file(std::size_t index, Split split) {
  char name[32];
  std::snprintf(name, sizeof name, "%06zu.png", index);
  return split_name(split) + "/" + name;
}

std::string headings_file(std::size_t index, Split split) {
  return "headings/" + sample_file(index, split);
}

namespace detail {

std::map<std::size_t, std::string> read_manifest(const fs::path& file, const fs::path& dir) {
  std::map<std::size_t, std::string> lines;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("index") || !j.contains("file")) {
      continue;
    }
    const fs::path image = dir / j["file"].get<std::string>();
    std::error_code ec;
    if (!fs::is_regular_file(image, ec)) continue;
    const std::uintmax_t size = fs::file_size(image, ec);
    if (ec || size == 0) continue;
    if (j.contains("bytes") && (!j["bytes"].is_number_unsigned() || j["bytes"] != size)) continue;
    if (j.contains("headings") &&
        (!j["headings"].is_string() ||
         !fs::is_regular_file(dir / j["headings"].get<std::string>(), ec))) {
      continue;
    }
    lines[j["index"].get<std::size_t>()] = line;
  }
  return lines;
}

void write_manifest(const fs::path& file, const std::map<std::size_t, std::string>& lines) {
  std::string text;
  for (const auto& [index, line] : lines) text += line + "\n";
  core::write_file_atomic(file.string(), text);
}

}  // namespace detail

std::string manifest_line(const Sample& s, std::size_t image_bytes) {
  nlohmann::json j = {{"index", s.index},
                      {"split", split_name(s.split)},
                      {"family", std::string(core::enum_name(s.family))},
                      {"seed", s.seed},
                      {"file", sample_file(s.index, s.split)},
                      {"start", {s.problem.start.x, s.problem.start.y}},
                      {"goal", {s.problem.goal.x, s.problem.goal.y}},
                      {"optimal_length", s.optimal_length},
                      {"rrt_lengths", s.rrt_lengths},
                      {"map_attempts", s.map_attempts},
                      {"bytes", image_bytes}};
  if (s.headings.size() > 0) j["headings"] = headings_file(s.index, s.split);
  detail::dataset_robot(s.vehicle).add_manifest_fields(s, j);
  return j.dump();
}

std::string manifest_name(int shard_index, int shard_count) {
  if (shard_count == 1) return "manifest.jsonl";
  return "manifest-" + std::to_string(shard_index) + "-of-" + std::to_string(shard_count) +
         ".jsonl";
}

}  // namespace cganrrt::datagen
