#include "point_arg.hpp"

#include <cmath>
#include <cstdlib>

#include "cganrrt/core/error.hpp"

namespace cganrrt::apps {

std::vector<double> parse_pose(const std::string& text, const std::string& what) {
  std::vector<double> out;
  std::size_t from = 0;
  for (;;) {
    const std::size_t comma = text.find(',', from);
    const std::string item = text.substr(from, comma == std::string::npos ? comma : comma - from);
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || end != item.c_str() + item.size() || !std::isfinite(v) || out.size() == 3) {
      out.clear();
      break;
    }
    out.push_back(v);
    if (comma == std::string::npos) break;
    from = comma + 1;
  }
  if (out.size() < 2) {
    throw core::InputError(what +
                           ": expected X,Y with two finite numbers, or X,Y,YAW for a car (e.g. "
                           "12.5,200 or 12.5,200,90), got '" +
                           text + "'");
  }
  return out;
}

}  // namespace cganrrt::apps
