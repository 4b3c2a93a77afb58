#include "cganrrt/core/error.hpp"

namespace cganrrt::core::detail {

void throw_check_failure(const char* condition, const char* file, int line,
                         const std::string& message) {
  std::ostringstream out;
  out << message << " (check '" << condition << "' failed at " << file << ":" << line << ")";
  throw Error(out.str());
}

}  // namespace cganrrt::core::detail
