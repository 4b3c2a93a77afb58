#pragma once

#include <string>

#include "cganrrt/core/grid.hpp"
#include "cganrrt/guided/region.hpp"

namespace cganrrt::guided {

// Bring your own guidance: a region made elsewhere (a Python model, another network, a hand-drawn
// mask) as a sampling weight per map pixel; 0 = never sampled. Obstacle pixels are never sampled
// whatever the weight says.
class WeightSource : public RegionSource {
 public:
  // Throws core::InputError naming `name` for a negative or non-finite weight.
  WeightSource(core::Grid<float> weight, std::string name);
  // Throws core::InputError when the weight's size is not the map's.
  Region region(const core::OccupancyGrid& map, const planner::Problem& problem) override;
  std::string describe() const override { return name_; }

 private:
  core::Grid<float> weight_;
  std::string name_;
};

// The same from an 8-bit grayscale PNG of the map's size: the weight is the value / 255.
class FileSource final : public WeightSource {
 public:
  // Reads and checks the file now (core::InputError for a missing, 16-bit or colour image).
  explicit FileSource(const std::string& path);
};

}  // namespace cganrrt::guided
