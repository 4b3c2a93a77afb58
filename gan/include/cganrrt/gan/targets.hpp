#pragma once

#include <string>
#include <utility>

#include "cganrrt/core/distances.hpp"
#include "cganrrt/core/image.hpp"

namespace cganrrt::gan {

// The start and goal pixels of a model input (map + start and goal discs): the pixels holding the
// centroids of its pure red (colors::kStart) and pure blue (colors::kGoal) pixels. Throws
// core::InputError naming `source` when a disc is missing.
std::pair<core::Pixel, core::Pixel> disc_centres(const core::RgbImage& input,
                                                 const std::string& source);

// The focal target of a model input (the experiment c): the input with its near-optimal
// corridor (core::near_optimal_cells between the disc centres, `slack`) painted path green under
// the discs, as a dataset target carries its RRT paths. A function of the input alone, computed
// when a training pair is loaded instead of the dataset's target. Where start and goal are not
// connected it is the input unchanged.
core::RgbImage focal_target(const core::RgbImage& input, double slack, const std::string& source);

}  // namespace cganrrt::gan
