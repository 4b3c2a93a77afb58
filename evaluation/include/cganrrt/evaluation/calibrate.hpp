#pragma once

// Choosing a probability-head model's region threshold on a dataset split (cganrrt calibrate):
// one prediction per map, cut at every threshold and scored by the connectivity test; the chosen
// threshold maximises the rule among those whose region stays within an area cap.
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "cganrrt/core/config.hpp"
#include "cganrrt/evaluation/region_scoring.hpp"
#include "cganrrt/gan/gan_config.hpp"
#include "cganrrt/planner/run_record.hpp"

namespace cganrrt::evaluation {

// What the chosen threshold maximises: the connectivity test (IoU breaks ties) or IoU (the
// trainer's rule).
enum class CalibrationRule { kConnectivity, kIou };
constexpr std::array<std::pair<CalibrationRule, std::string_view>, 2> enum_names(CalibrationRule) {
  return {{{CalibrationRule::kConnectivity, "connectivity"}, {CalibrationRule::kIou, "iou"}}};
}

struct CalibrateRequest {
  std::string model;  // gen.pt with the probability head
  std::string data;   // a dataset directory (cganrrt datagen)
  std::string split = "val";
  int limit = 0;  // maps; 0 = all
  std::vector<double> thresholds{0.3,  0.35, 0.4,  0.45, 0.5,  0.55, 0.6,
                                 0.65, 0.7,  0.75, 0.8,  0.85, 0.9};
  CalibrationRule rule = CalibrationRule::kConnectivity;
  double max_area_ratio = 1.5;  // mean region area over mean ground-truth area
  std::uint64_t seed = 1;       // of the RRT runs and the dropout noise
  int samples = 1;              // generator samples merged per map (guided::CganOptions)
  bool mirrored = false;
  // A car's headings in the connectivity test (ScoringOptions::headings).
  guided::RegionHeadings headings = guided::RegionHeadings::kOwn;
  bool turning_room = true;  // a car's region holds its turning room (guided::add_turning_room)
  std::function<void(std::size_t, std::size_t)> progress;

  // The fields a caller sets, with their limits (core::LimitChecker).
  template <class A>
  void serialize(A& a) {
    a.visit("model", model);
    a.visit("data", data);
    a.visit("split", split);
    a.visit("limit", limit, core::at_least(0));
    a.visit("thresholds", thresholds, core::between(0.01, 0.99));
    a.visit("rule", rule);
    a.visit("max_area_ratio", max_area_ratio, core::positive());
    a.visit("seed", seed);
    a.visit("samples", samples, core::between(1, 64));
    a.visit("mirrored", mirrored);
    a.visit("region_headings", headings);
    a.visit("turning_room", turning_room);
  }
};

struct CalibrationCandidate {
  double threshold = 0;
  Scores scores;
  const Tally& all() const { return scores.by_split.begin()->second; }
  bool within(double cap) const { return all().area_ratio() <= cap; }
  double score(CalibrationRule rule) const;
};

struct CalibrateReport {
  CalibrateRequest request;
  planner::Machine machine;                      // when the sweep started
  std::vector<CalibrationCandidate> candidates;  // one per threshold, in the request's order
  std::optional<std::size_t> chosen;             // none when no threshold is within the cap
  std::string to_json() const;                   // calibrate.json
  std::string table() const;                     // calibrate.md
  // maps.jsonl: every threshold's maps as cganrrt.map/1 records, each labelled by its threshold.
  std::string maps_jsonl() const;
  // The chosen threshold's record for gen.pt's metadata. Throws core::InputError when none
  // was chosen.
  gan::CalibrationRecord record() const;
  // Writes the model with the chosen threshold and its record as `out` (guided::write_calibrated).
  // Throws core::InputError when none was chosen.
  void write_model(const std::string& out) const;
};

// The sweep. Throws core::InputError for bad request fields (naming them), a dataset that
// cannot be read, a split without maps, and a model that is not a probability-head generator.
CalibrateReport calibrate(const CalibrateRequest& request);

}  // namespace cganrrt::evaluation
