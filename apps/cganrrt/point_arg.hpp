#pragma once

#include <string>
#include <vector>

#include "cganrrt/core/geometry.hpp"

namespace cganrrt::apps {

// Parses "X,Y" (finite numbers); InputError naming `what` otherwise.
core::Point2 parse_point(const std::string& text, const std::string& what);
// Parses "X,Y" or "X,Y,YAW" (a car's pose, yaw in degrees): two or three finite numbers.
std::vector<double> parse_pose(const std::string& text, const std::string& what);

}  // namespace cganrrt::apps
