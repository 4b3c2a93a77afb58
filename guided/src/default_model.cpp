#include <cstdlib>

#include "cganrrt/guided/cgan_source.hpp"

namespace cganrrt::guided {

std::string default_model_path() {
  if (const char* env = std::getenv("CGANRRT_MODEL"); env != nullptr && *env != 0) return env;
  return CGANRRT_DEFAULT_MODEL;
}

}  // namespace cganrrt::guided
