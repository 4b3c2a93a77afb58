#pragma once

// Dataset scoring as a library call: the paper's connectivity test and the region scores of a
// region source over a dataset's splits, what `cganrrt eval` writes and Python's
// `cganrrt.evaluate` returns.
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "cganrrt/core/config.hpp"
#include "cganrrt/core/image.hpp"
#include "cganrrt/datagen/dataset.hpp"
#include "cganrrt/datagen/dataset_reader.hpp"
#include "cganrrt/evaluation/region_scoring.hpp"
#include "cganrrt/guided/plan_request.hpp"
#include "cganrrt/planner/run_record.hpp"

namespace cganrrt::evaluation {

// The region eval scores: a guidance's (the generator's, the classical corridor, or on a car
// dataset the heading-aware corridor), the dataset's own truth, shaped as the generator's
// region (the ceiling of a model trained on that truth), or the whole free space (the ceiling of
// any region: how many of the maps the connectivity test's RRT solves at all).
enum class EvalRegion { kCgan, kCorridor, kCorridorSe2, kTruth, kFree };
constexpr std::array<std::pair<EvalRegion, std::string_view>, 5> enum_names(EvalRegion) {
  return {{{EvalRegion::kCgan, "cgan"},
           {EvalRegion::kCorridor, "corridor"},
           {EvalRegion::kCorridorSe2, "corridor-se2"},
           {EvalRegion::kTruth, "truth"},
           {EvalRegion::kFree, "free"}}};
}

struct EvalRequest {
  std::string data;  // a dataset directory (cganrrt datagen)
  std::vector<std::string> splits{"test_seen", "test_unseen"};
  int limit = 0;  // maps per split; 0 = all
  EvalRegion guidance = EvalRegion::kCgan;
  guided::GuidanceOptions options;  // model, samples, threshold, growth, ...
  std::size_t rrt_iterations = 20000;
  std::uint64_t seed = 1;
  double scale = 1.0;  // each map scaled by this first
  int grid_per_family = 0;
  std::function<void(std::size_t, std::size_t)> progress;

  // The fields a caller sets, with their limits (checked by core::LimitChecker, as a plan
  // request's are); the guidance options flat beside them.
  template <class A>
  void serialize(A& a) {
    a.visit("data", data);
    a.visit("splits", splits);
    a.visit("limit", limit, core::at_least(0));
    options.serialize(a);
    a.visit("rrt_iterations", rrt_iterations, core::at_least(1));
    a.visit("seed", seed);
    a.visit("scale", scale, core::between(0.25, 16));
    a.visit("grid_per_family", grid_per_family, core::at_least(0));
  }
};

struct EvalReport {
  EvalRequest request;
  planner::Machine machine;  // when the evaluation started
  std::string source;        // the region source, as words
  std::string truth;  // with guidance truth: what the dataset's truth draws (datagen::describe)
  Scores scores;
  std::string to_json() const;      // eval.json: the settings and the tallies
  std::string table() const;        // eval.md
  std::string maps_jsonl() const;   // maps.jsonl: one cganrrt.map/1 record per map
  core::RgbImage grid() const;      // input | ground truth | prediction rows; empty without rows
  nlohmann::json settings() const;  // the guidance and scoring settings of the run
};

// A request's maps, read and checked, and with guidance truth the settings the dataset's truth
// was drawn with (its datagen.yaml).
struct EvalMaps {
  std::vector<datagen::DatasetEntry> entries;
  std::optional<datagen::DatagenConfig> dataset;
};

// The request's checks and its maps, read and checked (every image present and of its size):
// what can go wrong before any work. Throws core::InputError for bad options or a dataset that
// cannot be read.
EvalMaps read_maps(const EvalRequest& request);
// Scores the maps read_maps gave.
EvalReport evaluate(const EvalRequest& request, const EvalMaps& maps);
// Both.
EvalReport evaluate(const EvalRequest& request);

}  // namespace cganrrt::evaluation
