#pragma once

// The guidance options that plan, eval and bench share: which model, where it runs, how a map
// becomes its input, and how a region becomes the sampled one.
#include <CLI/CLI.hpp>

#include <optional>
#include <string>

#include "cganrrt/core/enum.hpp"
#include "cganrrt/guided/sources.hpp"
#include "cli_checks.hpp"

namespace cganrrt::apps {

struct ModelOptions {
  std::string model;  // empty: the bundled default model
  std::string device = "cpu";
  int samples = 1;        // generator samples (dropout noise) merged per prediction
  bool mirrored = false;  // the samples run on mirrored inputs
  std::string reduction = "any";
  std::string view = "reduced";
  // Model pixels the predicted region grows through free space: 2 was chosen on the validation
  // split (docs/gan.md); 0 is the paper's region (see guided::RegionShaping for larger maps).
  int region_grow = guided::kValidatedGrowPx;
  // Bridge a region that does not join start and goal: "on" was chosen on validation maps
  // (docs/gan.md: maze nodes to 1% 0.92 -> 0.52 of RRT*'s).
  std::string region_connect = "on";
  double corridor_slack = guided::CorridorOptions{}.slack;
  std::optional<double> threshold;  // unset: the model's own (gen.pt metadata)
};

// --samples and --mirrored-samples (guided::CganOptions::samples and mirrored).
inline void add_sample_options(CLI::App& cmd, int& samples, bool& mirrored) {
  CLI::Option* k = cmd.add_option("--samples", samples,
                                  "Generator samples (dropout noise) merged per prediction: the "
                                  "union of their regions, or for a probability head the mean "
                                  "of their probabilities, thresholded")
                       ->capture_default_str()
                       ->check(cli::range(1, 64));
  cmd.add_flag("--mirrored-samples", mirrored,
               "With --samples K > 1: run sample i on the input mirrored (none, left-right, "
               "upside down, both, then the same four transposed, in turn) and take its output "
               "back before merging")
      ->needs(k);
}

inline void add_model_options(CLI::App& cmd, ModelOptions& o) {
  cmd.add_option("--model", o.model, "gen.pt (default: the bundled model, or $CGANRRT_MODEL)");
  cmd.add_option("--device", o.device, "cpu or cuda, for the generator")->capture_default_str();
  add_sample_options(cmd, o.samples, o.mirrored);
  cmd.add_option("--reduction", o.reduction,
                 "How a map larger than the model is reduced to its input: any (a view pixel is "
                 "an obstacle when any map pixel under it is), majority, or free (only when all "
                 "are)")
      ->capture_default_str()
      ->check(cli::one_of<guided::Reduction>());
  cmd.add_option("--model-view", o.view,
                 "What the generator sees of a map larger than its input: reduced (one pass on "
                 "the map reduced to the model's size), native (one pass at the map's own "
                 "resolution) or tiled (one pass per model-sized tile)")
      ->capture_default_str()
      ->check(cli::one_of<guided::ViewMode>());
  cmd.add_option_function<double>(
         "--region-threshold", [&o](double t) { o.threshold = t; },
         "Probability-head models: the region is where the path probability is at least "
         "this (default: the threshold in gen.pt, chosen on validation maps by cganrrt "
         "calibrate or the trainer)")
      ->check(cli::range(0.01, 0.99));
  cmd.add_option("--region-grow", o.region_grow,
                 "Grow the predicted region by this many model pixels through free space before "
                 "sampling from it (0 = the paper's region; 2 was chosen on validation maps)")
      ->capture_default_str()
      ->check(cli::range(0, 64));
  cmd.add_option("--region-connect", o.region_connect,
                 "on: when the region does not join start and goal, add the cheapest bridge "
                 "through free space")
      ->capture_default_str()
      ->check(CLI::IsMember({"on", "off"}));
  cmd.add_option("--corridor-slack", o.corridor_slack,
                 "corridor planners: the region holds the pixels with d_start + d_goal <= (1 + "
                 "slack) x the shortest")
      ->capture_default_str()
      ->check(cli::range(0.0, 10.0));
}

// The source for `kind` with these options (`deterministic`: dropout and batch statistics off).
inline guided::SourceOptions source_options(guided::GuidanceKind kind, const ModelOptions& o,
                                            bool deterministic, const std::string& file = {}) {
  guided::SourceOptions s;
  s.kind = kind;
  s.cgan.model = o.model;
  s.cgan.device = o.device;
  s.cgan.dropout = !deterministic;
  s.cgan.batch_stats = !deterministic;
  s.cgan.samples = o.samples;
  s.cgan.mirrored = o.mirrored;
  s.cgan.reduction = *core::parse_enum<guided::Reduction>(o.reduction);
  s.cgan.view = *core::parse_enum<guided::ViewMode>(o.view);
  s.cgan.threshold = o.threshold;
  s.corridor.slack = o.corridor_slack;
  s.file = file;
  return s;
}

// Growth (the generator's regions only: it corrects their habit of missing obstacle corners) and
// bridging.
inline guided::RegionShaping region_shaping(guided::GuidanceKind kind, const ModelOptions& o) {
  guided::RegionShaping s;
  s.grow_px = kind == guided::GuidanceKind::kCgan ? o.region_grow : 0;
  s.connect = o.region_connect == "on";
  return s;
}

}  // namespace cganrrt::apps
