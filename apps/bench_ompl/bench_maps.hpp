#pragma once

// The maps the benchmark runs on: three hand-picked ones, or a dataset's test problems pooled by
// family.
#include <string>
#include <vector>

#include "ompl_runs.hpp"

namespace cganrrt::bench {

std::vector<Group> make_maps();
// The first `problems` problems of each family in the given splits, in index order, scaled by
// `scale` (datagen::scale_problem).
std::vector<Group> dataset_groups(const std::string& dir, const std::vector<std::string>& splits,
                                  int problems, double scale);

}  // namespace cganrrt::bench
