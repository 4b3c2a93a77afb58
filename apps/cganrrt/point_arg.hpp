#pragma once

#include <string>

#include "cganrrt/core/geometry.hpp"
#include "cganrrt/core/occupancy.hpp"

namespace cganrrt::apps {

// Parses "X,Y" (finite numbers); InputError naming `what` otherwise.
core::Point2 parse_point(const std::string& text, const std::string& what);
// InputError unless p lies on the map and in free space.
void check_point_on_map(const core::OccupancyGrid& map, core::Point2 p, const std::string& what,
                        const std::string& map_name);

}  // namespace cganrrt::apps
