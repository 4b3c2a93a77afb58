#include "cganrrt/core/memory.hpp"

#include <malloc.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "cganrrt/core/error.hpp"

namespace cganrrt::core {

std::uint64_t available_memory_bytes() {
  if (const char* limit = std::getenv("CGANRRT_MEMORY_LIMIT"); limit != nullptr && *limit != 0) {
    char* end = nullptr;
    const unsigned long long v = std::strtoull(limit, &end, 10);
    if (end == limit || *end != '\0' || *limit == '-') {
      throw InputError(std::string("CGANRRT_MEMORY_LIMIT: expected a number of bytes, got '") +
                       limit + "' (unset it to use the memory available)");
    }
    return v;
  }
  std::ifstream in("/proc/meminfo");
  std::string key;
  std::uint64_t kb = 0;
  std::string unit;
  while (in >> key >> kb >> unit) {
    if (key == "MemAvailable:") return kb * 1024;
  }
  return 0;
}

std::string format_bytes(std::uint64_t bytes) {
  char buf[32];
  const double v = static_cast<double>(bytes);
  if (v >= 1024.0 * 1024 * 1024) {
    std::snprintf(buf, sizeof buf, "%.1f GiB", v / (1024.0 * 1024 * 1024));
  } else {
    std::snprintf(buf, sizeof buf, "%.0f MiB", v / (1024.0 * 1024));
  }
  return buf;
}

void check_memory(std::uint64_t bytes, const std::string& what, const std::string& fix) {
  const std::uint64_t available = available_memory_bytes();
  if (available == 0 || static_cast<double>(bytes) <= 0.8 * static_cast<double>(available)) return;
  throw InputError("this job needs about " + format_bytes(bytes) + " (" + what + ") but only " +
                   format_bytes(available) + " of memory is available; " + fix);
}

void keep_large_buffers_mapped() {
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_TOP_PAD, 256 << 20);
}

}  // namespace cganrrt::core
