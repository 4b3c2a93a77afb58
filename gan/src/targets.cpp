#include "cganrrt/gan/targets.hpp"

#include <cmath>

#include "cganrrt/core/error.hpp"
#include "cganrrt/core/map_io.hpp"
#include "cganrrt/core/render.hpp"

namespace cganrrt::gan {

std::pair<core::Pixel, core::Pixel> disc_centres(const core::RgbImage& input,
                                                 const std::string& source) {
  struct Sum {
    double x = 0.0;
    double y = 0.0;
    double n = 0.0;
  };
  Sum start;
  Sum goal;
  for (int y = 0; y < input.height; ++y) {
    for (int x = 0; x < input.width; ++x) {
      const core::Rgb c = input.at(x, y);
      Sum* s = c == core::colors::kStart ? &start : c == core::colors::kGoal ? &goal : nullptr;
      if (s == nullptr) continue;
      s->x += x + 0.5;
      s->y += y + 0.5;
      s->n += 1.0;
    }
  }
  if (start.n == 0 || goal.n == 0) {
    throw core::InputError(source + ": the input has no " +
                           (start.n == 0 ? "red start" : "blue goal") + " disc");
  }
  const auto pixel = [](const Sum& s) {
    return core::Pixel{static_cast<int>(std::floor(s.x / s.n)),
                       static_cast<int>(std::floor(s.y / s.n))};
  };
  return {pixel(start), pixel(goal)};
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
