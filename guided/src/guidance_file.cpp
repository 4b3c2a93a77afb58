#include "cganrrt/guided/guidance_file.hpp"

#include <chrono>

#include "cganrrt/core/error.hpp"
#include "support.hpp"

namespace cganrrt::guided {

FileSource::FileSource(std::string path)
    : path_(std::move(path)), gray_(core::load_gray8_image(path_)) {}

Region FileSource::region(const core::OccupancyGrid& map, const planner::Problem&) {
  if (gray_.width() != map.width() || gray_.height() != map.height()) {
    throw core::InputError(path_ + ": the guidance is " + std::to_string(gray_.width()) + "x" +
                           std::to_string(gray_.height()) + " pixels, the map " +
                           std::to_string(map.width()) + "x" + std::to_string(map.height()) +
                           "; it must be the map's size");
  }
  const auto t0 = std::chrono::steady_clock::now();
  Region r;
  r.weight = core::Grid<float>(map.width(), map.height(), 0.0f);
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      if (!map.occupied(x, y)) r.weight(x, y) = static_cast<float>(gray_(x, y)) / 255.0f;
    }
  }
  r.guidance_s = detail::seconds_since(t0);
  return r;
}

}  // namespace cganrrt::guided
