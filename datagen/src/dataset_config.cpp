// A dataset config's checks, its scaling to another map count or size, and where each sample
// falls among the splits.
#include <cmath>
#include <set>

#include "cganrrt/core/enum.hpp"
#include "cganrrt/core/error.hpp"
#include "cganrrt/datagen/dataset.hpp"
#include "cganrrt/planner/tree_planner.hpp"
#include "dataset_internal.hpp"
#include "dataset_robot.hpp"

namespace cganrrt::datagen {

using detail::split_config;
using detail::split_name;

bool VehicleConfig::is_car() const {
  return !(motions.size() == 1 && motions.front() == "holonomic");
}

void DatagenConfig::validate(const std::string& source) const {
  const auto fail = [&](const std::string& key, const std::string& message) {
    throw core::ConfigError(source + ": " + key + ": " + message);
  };
  std::set<std::string> train_families;
  for (const Split s : kSplits) {
    const SplitConfig& split = split_config(splits, s);
    const std::string key = "splits." + split_name(s) + ".families";
    if (split.maps > 0 && split.families.empty()) fail(key, "a split with maps needs families");
    for (const auto& name : split.families) {
      if (!core::parse_enum<Family>(name)) {
        fail(key, "unknown family '" + name + "'; expected one of " + core::enum_choices<Family>());
      }
      if (s == Split::kTrain) train_families.insert(name);
    }
  }
  for (const auto& name : splits.test_unseen.families) {
    if (train_families.count(name)) {
      fail("splits.test_unseen.families",
           "'" + name + "' is also a training family; unseen families must not be trained on");
    }
  }
  if (problem.min_distance >= size * std::sqrt(2.0) - 2 * problem.clearance) {
    fail("problem.min_distance", "no two points of a " + std::to_string(size) + "x" +
                                     std::to_string(size) + " map are " +
                                     std::to_string(problem.min_distance) + " px apart");
  }
  if (problem.clearance * 4 >= size) fail("problem.clearance", "must be below a quarter of size");
  if (render.disc_radius * 4 >= size) fail("render.disc_radius", "must be below a quarter of size");
  if (vehicle.motions.empty()) fail("vehicle.motions", "needs at least one motion");
  for (const auto& name : vehicle.motions) {
    if (!core::parse_enum<planner::VehicleKind>(name)) {
      fail("vehicle.motions", "unknown motion '" + name + "'; expected one of " +
                                  core::enum_choices<planner::VehicleKind>());
    }
    if (name == "holonomic" && vehicle.motions.size() > 1) {
      fail("vehicle.motions", "holonomic (the point robot) cannot be mixed with cars");
    }
  }
  if (vehicle.turning_radius_min > vehicle.turning_radius_max) {
    fail("vehicle.turning_radius_min", "must be at most turning_radius_max");
  }
  if (ground_truth.headings && ground_truth.source == TruthSource::kRrt) {
    fail("ground_truth.headings",
         "the heading target is the car lattice's; it needs "
         "ground_truth.source lattice or union");
  }
  detail::dataset_robot(vehicle).validate(*this, fail);
  families.validate(size, source);
}

void DatagenConfig::scale_to(int train_maps) {
  const double base = std::max(1, splits.train.maps);
  for (const Split s : kSplits) {
    if (s == Split::kTrain) continue;
    SplitConfig& split = split_config(splits, s);
    if (split.maps == 0) continue;
    split.maps = std::max(1, static_cast<int>(std::lround(split.maps * train_maps / base)));
  }
  splits.train.maps = train_maps;
}

void DatagenConfig::resize_to(int new_size) {
  const double k = static_cast<double>(new_size) / size;
  const auto px = [k](int& v) { v = std::max(1, static_cast<int>(std::lround(v * k))); };
  px(families.rectangles.side_min);
  px(families.rectangles.side_max);
  px(families.walls.thickness);
  px(families.walls.gap_min);
  px(families.walls.gap_max);
  px(families.maze.wall);
  px(families.bugtraps.side_min);
  px(families.bugtraps.side_max);
  px(families.bugtraps.thickness);
  px(families.blobs.radius_min);
  px(families.blobs.radius_max);
  px(families.rooms.room_min);
  px(families.rooms.room_max);
  px(families.rooms.wall);
  px(families.rooms.door_min);
  px(families.rooms.door_max);
  px(families.caves.cell);
  problem.min_distance *= k;
  px(problem.clearance);
  ground_truth.step_size *= k;
  ground_truth.goal_radius *= k;
  px(ground_truth.stroke);
  render.disc_radius *= k;
  render.heading_length *= k;
  vehicle.turning_radius_min *= k;
  vehicle.turning_radius_max *= k;
  vehicle.robot_radius *= k;
  size = new_size;
}

std::size_t total_samples(const DatagenConfig& config) {
  std::size_t n = 0;
  for (const Split s : kSplits) {
    n += static_cast<std::size_t>(split_config(config.splits, s).maps);
  }
  return n;
}

SplitSlot split_of(const DatagenConfig& config, std::size_t index) {
  std::size_t begin = 0;
  for (const Split s : kSplits) {
    const auto n = static_cast<std::size_t>(split_config(config.splits, s).maps);
    if (index < begin + n) return {s, index - begin};
    begin += n;
  }
  CGANRRT_CHECK(false, "sample index " << index << " is beyond the dataset's " << begin);
  return {};
}

}  // namespace cganrrt::datagen
