#include "cganrrt/core/geometry.hpp"

namespace cganrrt::core {

double path_length(const Path& path) {
  double total = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) total += distance(path[i - 1], path[i]);
  return total;
}

}  // namespace cganrrt::core
