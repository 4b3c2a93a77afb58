#include "cganrrt/core/plugin.hpp"

#include <dlfcn.h>

#include <filesystem>
#include <mutex>

#include "cganrrt/core/error.hpp"

namespace cganrrt::core {

std::string directory_of(const void* anchor) {
  Dl_info info{};
  if (dladdr(anchor, &info) == 0 || info.dli_fname == nullptr) return {};
  std::error_code ec;
  const std::filesystem::path file = std::filesystem::canonical(info.dli_fname, ec);
  return ec ? std::string{} : file.parent_path().string();
}

void* plugin_symbol(const void* anchor, const std::string& library, const char* symbol,
                    const std::string& missing) {
  // dlerror()'s message is per thread but not reentrant: one opening at a time.
  static std::mutex mutex;
  const std::lock_guard<std::mutex> lock(mutex);
  const std::string file = "lib" + library + ".so";
  const std::string dir = directory_of(anchor);
  void* handle = nullptr;
  std::string reason;
  if (!dir.empty()) {
    // Beside the caller (a library in <prefix>/lib or the build tree), else in <prefix>/lib for
    // a binary in <prefix>/bin that holds the caller's code (a static build).
    const std::filesystem::path here(dir);
    for (const std::filesystem::path& candidate :
         {here / file, here.parent_path() / "lib" / file}) {
      std::error_code ec;
      if (!std::filesystem::exists(candidate, ec)) continue;
      handle = dlopen(candidate.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (handle == nullptr) reason = dlerror();
      break;
    }
  }
  if (handle == nullptr && reason.empty()) {
    handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) reason = dlerror();
  }
  if (handle == nullptr) {
    throw InputError("cannot open " + file + " (" + reason + "); " + missing);
  }
  dlerror();
  void* address = dlsym(handle, symbol);
  if (address == nullptr) {
    const char* why = dlerror();
    throw InputError(file + " has no " + symbol + " (" + (why != nullptr ? why : "null") +
                     "): it is from another cganrrt build; " + missing);
  }
  return address;
}

}  // namespace cganrrt::core
