#include "cganrrt/gan/targets.hpp"

#include <cmath>

#include "cganrrt/core/error.hpp"
#include "cganrrt/core/map_io.hpp"
#include "cganrrt/core/render.hpp"

namespace cganrrt::gan {

std::pair<core::Pixel, core::Pixel> disc_centres(const core::RgbImage& input,
                                                 const std::string& source) {
  const core::ProblemDiscs discs = core::problem_discs(input);
  if (!discs.start || !discs.goal) {
    throw core::InputError(source + ": the input has no " +
                           (!discs.start ? "red start" : "blue goal") + " disc");
  }
  const auto pixel = [](core::Point2 p) {
    return core::Pixel{static_cast<int>(std::floor(p.x)), static_cast<int>(std::floor(p.y))};
  };
  return {pixel(*discs.start), pixel(*discs.goal)};
}

core::RgbImage focal_target(const core::RgbImage& input, double slack, const std::string& source) {
  const auto [start, goal] = disc_centres(input, source);
  const core::Grid<std::uint8_t> cells =
      core::near_optimal_cells(core::occupancy_from_image(input), start, goal, slack);
  core::RgbImage target = input;
  for (int y = 0; y < input.height; ++y) {
    for (int x = 0; x < input.width; ++x) {
      const core::Rgb c = input.at(x, y);
      if (cells(x, y) != 0 && !(c == core::colors::kStart) && !(c == core::colors::kGoal)) {
        target.set(x, y, core::colors::kPath);
      }
    }
  }
  return target;
}

}  // namespace cganrrt::gan
