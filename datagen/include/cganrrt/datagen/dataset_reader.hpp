#pragma once

#include <string>
#include <vector>

#include "cganrrt/core/image.hpp"
#include "cganrrt/core/occupancy.hpp"
#include "cganrrt/planner/tree_planner.hpp"

namespace cganrrt::datagen {

// One manifest line of a dataset written by run_datagen.
struct DatasetEntry {
  std::size_t index = 0;
  std::string split;
  std::string family;
  std::string file;  // absolute or relative to the working directory
  planner::Problem problem;
  double optimal_length = 0.0;
};

// Entries of the given splits in index order, at most `limit` per split (0 = all). Throws
// core::InputError naming the file and line for a missing or malformed manifest.
std::vector<DatasetEntry> read_dataset(const std::string& dir,
                                       const std::vector<std::string>& splits, int limit);

struct DatasetSample {
  core::RgbImage input;   // map + start + goal
  core::RgbImage target;  // map + green paths + start + goal
  core::OccupancyGrid map;
};
// Loads the side-by-side image of an entry; InputError if it is missing or mis-sized.
DatasetSample load_sample(const DatasetEntry& entry);

}  // namespace cganrrt::datagen
