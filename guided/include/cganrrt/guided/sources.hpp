#pragma once

#include <memory>
#include <optional>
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
  // The car the region is for: kCorridorSe2's (its slack is corridor.slack), and a car model's.
  planner::Vehicle vehicle;
  // A region brought along, only with kind kNone: a file (FileSource) or a weight per map pixel
  // (WeightSource, named `weight_name`).
  std::string file;
  std::optional<core::Grid<float>> weight;
  std::string weight_name = "guidance";
};
// The source the options name; null for an unguided run. Throws core::InputError for a region
// brought along with a cgan or corridor planner or two regions brought along (two guidance
// sources), and whatever the source's loading throws.
std::unique_ptr<RegionSource> make_region_source(const SourceOptions& options);
// make_region_source's check alone: core::InputError when the options name two guidance sources.
void check_one_source(const SourceOptions& options);

}  // namespace cganrrt::guided
