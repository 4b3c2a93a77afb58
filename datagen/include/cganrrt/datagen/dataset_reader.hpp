#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cganrrt/core/image.hpp"
#include "cganrrt/core/occupancy.hpp"
#include "cganrrt/planner/optimum.hpp"
#include "cganrrt/planner/tree_planner.hpp"

namespace cganrrt::datagen {

// One manifest line of a dataset written by run_datagen.
struct DatasetEntry {
  std::size_t index = 0;
  std::string split;
  std::string family;
  std::string file;          // absolute or relative to the working directory
  planner::Problem problem;  // with headings (radians) for a car
  planner::Vehicle vehicle;  // the point robot unless the line names a car
  // The exact 2-D optimum: the point robot's shortest path, for a car a lower bound of its own.
  double optimal_length = 0.0;
  std::int64_t bytes = -1;  // size of the image file; -1 for datasets made before it was recorded
};

// One manifest line; `where` names the file and line in errors. Paths must stay inside `dir`.
DatasetEntry parse_manifest_entry(const std::string& line, const std::string& dir,
                                  const std::string& where);

// Entries of the given splits in index order, at most `limit` per split (0 = all). Throws
// core::InputError naming the file and line for a missing or malformed manifest.
std::vector<DatasetEntry> read_dataset(const std::string& dir,
                                       const std::vector<std::string>& splits, int limit);

// Checks, by their PNG headers only, that every entry's image exists and is 2:1, so that a long
// evaluation fails before it starts instead of at the broken sample.
void check_images(const std::vector<DatasetEntry>& entries);

struct DatasetSample {
  core::RgbImage input;   // map + start + goal
  core::RgbImage target;  // map + green paths + start + goal
  core::OccupancyGrid map;
};
// Loads the side-by-side image of an entry; InputError if it is missing or mis-sized.
DatasetSample load_sample(const DatasetEntry& entry);

// A problem on its map scaled by `k` (core::resampled; an integer k replicates each pixel k x k
// times, the same layout scanned finer): start and goal scaled (a car's headings kept), the
// exact optimum recomputed. k = 1 returns them as they are. Throws core::InputError when the scaled
// start or goal is not free or the scaled map has no path.
struct ScaledProblem {
  core::OccupancyGrid map;
  planner::Problem problem;
  double optimal_length = 0.0;
  // The recomputed optimum with its path when k != 1; empty at k = 1 (the dataset stores only
  // the length).
  std::optional<planner::OptimalPath> optimum;
};
ScaledProblem scale_problem(const core::OccupancyGrid& map, const planner::Problem& problem,
                            double optimal_length, double k);

}  // namespace cganrrt::datagen
