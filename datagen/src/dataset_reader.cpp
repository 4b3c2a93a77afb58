#include "cganrrt/datagen/dataset_reader.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>

#include "cganrrt/core/error.hpp"
#include "cganrrt/core/map_io.hpp"

namespace cganrrt::datagen {
namespace fs = std::filesystem;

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
    const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    const auto bad = [&](const std::string& why) {
      return core::InputError(manifest.string() + ": line " + std::to_string(line_no) + ": " + why);
    };
    if (j.is_discarded() || !j.is_object()) throw bad("not a JSON object");
    try {
      DatasetEntry e;
      e.split = j.at("split").get<std::string>();
      if (std::find(splits.begin(), splits.end(), e.split) == splits.end()) continue;
      if (limit > 0 && taken[e.split] >= limit) continue;
      e.index = j.at("index").get<std::size_t>();
      e.family = j.at("family").get<std::string>();
      e.file = (fs::path(dir) / j.at("file").get<std::string>()).string();
      const auto& s = j.at("start");
      const auto& g = j.at("goal");
      e.problem = {{s.at(0).get<double>(), s.at(1).get<double>()},
                   {g.at(0).get<double>(), g.at(1).get<double>()}};
      e.optimal_length = j.at("optimal_length").get<double>();
      ++taken[e.split];
      out.push_back(std::move(e));
    } catch (const nlohmann::json::exception& ex) {
      throw bad(std::string("missing or wrong field: ") + ex.what());
    }
  }
  for (const auto& s : splits) {
    if (!taken.count(s)) throw core::InputError(manifest.string() + ": no samples of split " + s);
  }
  return out;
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

}  // namespace cganrrt::datagen
