#include "point_arg.hpp"

#include <cmath>
#include <cstdlib>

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

}  // namespace cganrrt::apps
