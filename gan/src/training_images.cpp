#include "training_images.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>

#include "cganrrt/core/error.hpp"
#include "cganrrt/gan/input_channels.hpp"

namespace cganrrt::gan {
namespace fs = std::filesystem;

namespace {

// A manifest line's yaw where it has none.
constexpr double kNoYaw = std::numeric_limits<double>::quiet_NaN();

// A manifest line's car (yaws from its start_yaw and goal_yaw, in degrees, NaN where absent) and
// its heading target's file relative to the dataset (empty where it has none).
struct ManifestCar {
  VehicleCondition car;
  std::string headings;
};

// The car of every manifest line that has one, by its file relative to the dataset.
std::map<std::string, ManifestCar> manifest_cars(const fs::path& dataset) {
  const fs::path manifest = dataset / "manifest.jsonl";
  std::ifstream in(manifest);
  if (!in) {
    throw core::InputError(manifest.string() +
                           ": cannot open; a car model trains on a finished car dataset");
  }
  std::map<std::string, ManifestCar> cars;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("vehicle")) continue;
    try {
      const auto& v = j.at("vehicle");
      cars[j.at("file").get<std::string>()] = {
          {v.at("motion").get<std::string>(), v.at("turning_radius").get<double>(),
           v.at("robot_radius").get<double>(), j.value("start_yaw", kNoYaw) * M_PI / 180.0,
           j.value("goal_yaw", kNoYaw) * M_PI / 180.0},
          j.value("headings", std::string())};
    } catch (const nlohmann::json::exception& e) {
      throw core::InputError(manifest.string() + ": line " + std::to_string(line_no) +
                             ": missing or wrong field: " + e.what());
    }
  }
  return cars;
}

}  // namespace

std::vector<TrainingImage> training_images(const fs::path& dataset, const std::string& split,
                                           const ModelConfig& config) {
  const VehicleInputs& model = config.vehicle;
  std::vector<TrainingImage> images;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dataset / split, ec)) {
    if (e.is_regular_file() && e.path().extension() == ".png") {
      images.push_back({e.path().string(), std::nullopt, {}});
    }
  }
  std::sort(images.begin(), images.end(),
            [](const TrainingImage& a, const TrainingImage& b) { return a.file < b.file; });
  if (!model.car() || images.empty()) return images;
  const std::map<std::string, ManifestCar> cars = manifest_cars(dataset);
  for (TrainingImage& image : images) {
    const std::string name = split + "/" + fs::path(image.file).filename().string();
    const auto it = cars.find(name);
    if (it == cars.end()) {
      throw core::InputError(image.file + ": has no car in " +
                             (dataset / "manifest.jsonl").string() +
                             "; a car model (model.vehicle) trains on a car dataset");
    }
    const VehicleCondition& car = it->second.car;
    check_vehicle(model, car, image.file);
    if (model.heading_planes && (std::isnan(car.start_yaw) || std::isnan(car.goal_yaw))) {
      throw core::InputError(image.file + ": has no start_yaw and goal_yaw in " +
                             (dataset / "manifest.jsonl").string() +
                             "; a model with heading planes needs the poses' headings");
    }
    image.car = car;
    if (config.heading_output) {
      if (it->second.headings.empty()) {
        throw core::InputError(image.file + ": has no heading target in " +
                               (dataset / "manifest.jsonl").string() +
                               "; a model with a heading output trains on a dataset made with "
                               "ground_truth.headings: true");
      }
      image.headings = (dataset / it->second.headings).string();
    }
  }
  return images;
}

}  // namespace cganrrt::gan
