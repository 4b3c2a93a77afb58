#include <cstdlib>
#include <filesystem>
#include <string>

#include "cganrrt/core/error.hpp"
#include "cganrrt/core/plugin.hpp"
#include "cganrrt/guided/cgan_source.hpp"

namespace cganrrt::guided {

namespace {

namespace fs = std::filesystem;

// Where the bundled models sit below a prefix, in the build tree (CMake copies them there) and in
// an installed tree alike: the point robot's and the cars'.
constexpr const char* kBundledModel = "share/cganrrt/models/default/gen.pt";
constexpr const char* kBundledCarModel = "share/cganrrt/models/car/gen.pt";
// How many directories above the binary's own the prefix may be: <prefix>/lib, <prefix>/bin,
// <build>/guided, <prefix>/lib/python3/dist-packages.
constexpr int kLevelsUp = 3;

// Any object of this library: its address names the file that holds this code (this library when
// it is a shared object, else the executable or Python module it was linked into).
const int kAnchor = 0;

}  // namespace

std::string default_model_path(const planner::Vehicle& vehicle) {
  const bool car = vehicle.is_car();
  const char* variable = car ? "CGANRRT_CAR_MODEL" : "CGANRRT_MODEL";
  if (const char* env = std::getenv(variable); env != nullptr && *env != 0) return env;
  const char* bundled = car ? kBundledCarModel : kBundledModel;
  const fs::path start = core::directory_of(&kAnchor);
  fs::path dir = start;
  for (int level = 0; level <= kLevelsUp && !dir.empty(); ++level, dir = dir.parent_path()) {
    const fs::path candidate = dir / bundled;
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec)) return candidate.string();
    if (dir == dir.root_path()) break;
  }
  throw core::InputError(
      std::string("no model named and the bundled ") + (car ? "car " : "") + "model (" + bundled +
      ") is not in " + (start.empty() ? "?" : start.string()) + " or the " +
      std::to_string(kLevelsUp) + " directories above it; pass --model FILE or set " + variable);
}

}  // namespace cganrrt::guided
