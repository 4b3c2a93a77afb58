#include "cganrrt/guided/guidance_file.hpp"

#include <chrono>
#include <cmath>

#include "cganrrt/core/error.hpp"
#include "cganrrt/core/image.hpp"
#include "support.hpp"

namespace cganrrt::guided {

namespace {

core::Grid<float> weight_of_gray(const core::Grid<std::uint8_t>& gray) {
  core::Grid<float> weight(gray.width(), gray.height());
  for (std::size_t i = 0; i < gray.size(); ++i) weight.cells()[i] = gray.cells()[i] / 255.0f;
  return weight;
}

}  // namespace

WeightSource::WeightSource(core::Grid<float> weight, std::string name)
    : weight_(std::move(weight)), name_(std::move(name)) {
  for (std::size_t i = 0; i < weight_.size(); ++i) {
    const float v = weight_.cells()[i];
    if (!(std::isfinite(v) && v >= 0.0f)) {
      throw core::InputError(name_ + ": the guidance weight at pixel (" +
                             std::to_string(i % static_cast<std::size_t>(weight_.width())) + ", " +
                             std::to_string(i / static_cast<std::size_t>(weight_.width())) +
                             ") is " + std::to_string(v) +
                             "; weights must be finite and >= 0 (0 = never sampled)");
    }
  }
}

Region WeightSource::region(const core::OccupancyGrid& map, const planner::Problem&) {
  if (weight_.width() != map.width() || weight_.height() != map.height()) {
    throw core::InputError(name_ + ": the guidance is " + std::to_string(weight_.width()) + "x" +
                           std::to_string(weight_.height()) + " pixels, the map " +
                           std::to_string(map.width()) + "x" + std::to_string(map.height()) +
                           "; it must be the map's size");
  }
  const auto t0 = std::chrono::steady_clock::now();
  Region r;
  r.weight = core::Grid<float>(map.width(), map.height(), 0.0f);
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      if (!map.occupied(x, y)) r.weight(x, y) = weight_(x, y);
    }
  }
  r.guidance_s = detail::seconds_since(t0);
  return r;
}

FileSource::FileSource(const std::string& path)
    : WeightSource(weight_of_gray(core::load_gray8_image(path)), path) {}

}  // namespace cganrrt::guided
