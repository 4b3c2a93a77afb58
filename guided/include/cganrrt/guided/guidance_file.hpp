#pragma once

#include <string>

#include "cganrrt/guided/region.hpp"

namespace cganrrt::guided {

// Bring your own guidance: a region made elsewhere (a Python model, another network, a hand-drawn
// mask) as an 8-bit grayscale PNG of the map's size; 0 = never sampled, otherwise the value is
// the sampling weight. Obstacle pixels are never sampled whatever the file says.
class FileSource final : public RegionSource {
 public:
  // Reads and checks the file now (core::InputError for a missing, 16-bit or colour image).
  explicit FileSource(std::string path);
  // Throws core::InputError when the file's size is not the map's.
  Region region(const core::OccupancyGrid& map, const planner::Problem& problem) override;
  std::string describe() const override { return path_; }

 private:
  std::string path_;
  core::Grid<std::uint8_t> gray_;
};

}  // namespace cganrrt::guided
