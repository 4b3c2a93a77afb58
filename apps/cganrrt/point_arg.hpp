#pragma once

#include <string>
#include <vector>

namespace cganrrt::apps {

// Parses "X,Y" or "X,Y,YAW" (a car's pose, yaw in degrees): two or three finite numbers.
std::vector<double> parse_pose(const std::string& text, const std::string& what);

}  // namespace cganrrt::apps
