#include "cganrrt/guided/sources.hpp"

#include "cganrrt/core/error.hpp"
#include "cganrrt/guided/guidance_file.hpp"

namespace cganrrt::guided {

std::unique_ptr<RegionSource> make_region_source(const SourceOptions& o) {
  if (!o.file.empty() && o.kind != GuidanceKind::kNone) {
    throw core::InputError("--guidance " + o.file +
                           ": this planner brings its own guidance; use it with rrt, rrtstar or "
                           "informed-rrtstar (two guidance sources cannot be mixed)");
  }
  switch (o.kind) {
    case GuidanceKind::kCgan:
      return std::make_unique<CganSource>(o.cgan);
    case GuidanceKind::kCorridor:
      return std::make_unique<CorridorSource>(o.corridor);
    case GuidanceKind::kNone:
      break;
  }
  if (!o.file.empty()) return std::make_unique<FileSource>(o.file);
  return nullptr;
}

}  // namespace cganrrt::guided
