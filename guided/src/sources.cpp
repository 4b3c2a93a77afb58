#include "cganrrt/guided/sources.hpp"

#include "cganrrt/core/error.hpp"
#include "cganrrt/guided/guidance_file.hpp"

namespace cganrrt::guided {

void check_one_source(const SourceOptions& o) {
  const bool brought = !o.file.empty() || o.weight.has_value();
  if (brought && (o.kind != GuidanceKind::kNone || (!o.file.empty() && o.weight))) {
    const std::string name = !o.file.empty() ? "--guidance " + o.file : o.weight_name;
    throw core::InputError(name +
                           ": this planner brings its own guidance; use it with rrt, rrtstar or "
                           "informed-rrtstar (two guidance sources cannot be mixed)");
  }
}

std::unique_ptr<RegionSource> make_region_source(const SourceOptions& o) {
  check_one_source(o);
  switch (o.kind) {
    case GuidanceKind::kCgan:
      return std::make_unique<CganSource>(o.cgan, o.vehicle);
    case GuidanceKind::kCorridor:
      return std::make_unique<CorridorSource>(o.corridor);
    case GuidanceKind::kCorridorSe2: {
      CorridorSe2Options se2;
      se2.vehicle = o.vehicle;
      se2.slack = o.corridor.slack;
      return std::make_unique<CorridorSe2Source>(se2);
    }
    case GuidanceKind::kNone:
      break;
  }
  if (!o.file.empty()) return std::make_unique<FileSource>(o.file);
  if (o.weight) return std::make_unique<WeightSource>(*o.weight, o.weight_name);
  return nullptr;
}

}  // namespace cganrrt::guided
