#include <cstdlib>
#include <string>

#include "cganrrt/core/error.hpp"
#include "cganrrt/gan/distributed.hpp"

namespace cganrrt::gan {

namespace {

const char* variable(const char* name) {
  const char* v = std::getenv(name);
  return v != nullptr && *v != 0 ? v : nullptr;
}

long integer(const char* name, long lo, long hi) {
  const char* v = variable(name);
  if (v == nullptr) {
    throw core::InputError(std::string(name) +
                           " is not set; data-parallel training (WORLD_SIZE > 1) needs RANK, "
                           "WORLD_SIZE, MASTER_ADDR and MASTER_PORT, as torchrun sets them");
  }
  char* end = nullptr;
  const long n = std::strtol(v, &end, 10);
  if (end == v || *end != 0 || n < lo || n > hi) {
    throw core::InputError(std::string(name) + ": expected an integer in [" + std::to_string(lo) +
                           ", " + std::to_string(hi) + "], got '" + v + "'");
  }
  return n;
}

}  // namespace

DistributedEnv distributed_env_from_environment() {
  DistributedEnv env;
  if (variable("WORLD_SIZE") == nullptr) return env;
  env.world_size = static_cast<int>(integer("WORLD_SIZE", 1, 1 << 16));
  if (env.world_size == 1) return env;
  env.rank = static_cast<int>(integer("RANK", 0, env.world_size - 1));
  env.local_rank = variable("LOCAL_RANK") ? static_cast<int>(integer("LOCAL_RANK", 0, 1 << 16)) : 0;
  const char* addr = variable("MASTER_ADDR");
  if (addr == nullptr) {
    throw core::InputError("MASTER_ADDR is not set; it names the host of rank 0 (e.g. 127.0.0.1)");
  }
  env.master_addr = addr;
  env.master_port = static_cast<int>(integer("MASTER_PORT", 1, 65535));
  if (variable("CGANRRT_DIST_TIMEOUT_S") != nullptr) {
    env.timeout_s = static_cast<double>(integer("CGANRRT_DIST_TIMEOUT_S", 1, 86400));
  }
  return env;
}

}  // namespace cganrrt::gan
