#pragma once

#include <string>

#include "cganrrt/core/geometry.hpp"

namespace cganrrt::apps {

// Parses "X,Y" (finite numbers); InputError naming `what` otherwise.
core::Point2 parse_point(const std::string& text, const std::string& what);

}  // namespace cganrrt::apps
