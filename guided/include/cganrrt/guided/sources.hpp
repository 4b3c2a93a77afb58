#pragma once

#include <memory>
#include <string>

#include "cganrrt/guided/cgan_source.hpp"
#include "cganrrt/guided/corridor.hpp"
#include "cganrrt/guided/guided_planner.hpp"

namespace cganrrt::guided {

// Which region source a run uses, with each kind's own options.
struct SourceOptions {
  GuidanceKind kind = GuidanceKind::kNone;
  CganOptions cgan;
  CorridorOptions corridor;
  std::string file;  // a region brought along (FileSource): only with kind kNone
};
// The source the options name; null for an unguided run. Throws core::InputError for a file with
// a cgan or corridor planner (two guidance sources) and whatever the source's loading throws.
std::unique_ptr<RegionSource> make_region_source(const SourceOptions& options);

}  // namespace cganrrt::guided
