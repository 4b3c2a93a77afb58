#include "point_arg.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "cganrrt/core/error.hpp"

namespace cganrrt::apps {

core::Point2 parse_point(const std::string& text, const std::string& what) {
  const auto comma = text.find(',');
  const auto number = [&](const std::string& s, double& out) {
    if (s.empty()) return false;
    char* end = nullptr;
    out = std::strtod(s.c_str(), &end);
    return end == s.c_str() + s.size() && std::isfinite(out);
  };
  core::Point2 p;
  if (comma == std::string::npos || !number(text.substr(0, comma), p.x) ||
      !number(text.substr(comma + 1), p.y)) {
    throw core::InputError(what + ": expected X,Y with two finite numbers (e.g. 12.5,200), got '" +
                           text + "'");
  }
  return p;
}

void check_point_on_map(const core::OccupancyGrid& map, core::Point2 p, const std::string& what,
                        const std::string& map_name) {
  std::ostringstream where;
  where << what << " " << p.x << "," << p.y;
  if (!(p.x >= 0 && p.y >= 0 && p.x < map.width() && p.y < map.height())) {
    throw core::InputError(where.str() + " is outside the " + std::to_string(map.width()) + "x" +
                           std::to_string(map.height()) + " map " + map_name +
                           " (x is the column, y the row, both from 0)");
  }
  if (!map.point_free(p)) {
    throw core::InputError(where.str() + " lies inside an obstacle of " + map_name +
                           "; pick a point in free (light) space");
  }
}

}  // namespace cganrrt::apps
