#pragma once

// The guidance options that plan, eval and bench share: which model, where it runs, how a map
// becomes its input, and how a region becomes the sampled one.
#include <CLI/CLI.hpp>

#include <optional>
#include <string>

#include "cganrrt/core/enum.hpp"
#include "cganrrt/core/error.hpp"
#include "cganrrt/guided/field_names.hpp"
#include "cganrrt/guided/plan_request.hpp"
#include "cli_checks.hpp"

namespace cganrrt::apps {

// The guidance options are the library's (guided::GuidanceOptions): the flags below only bind to
// them, and the library checks their ranges.
using ModelOptions = guided::GuidanceOptions;

// --samples and --mirrored-samples (guided::CganOptions::samples and mirrored).
inline void add_sample_options(CLI::App& cmd, int& samples, bool& mirrored) {
  CLI::Option* k = cmd.add_option("--samples", samples,
                                  "Generator samples (dropout noise) merged per prediction: the "
                                  "union of their regions, or for a probability head the mean "
                                  "of their probabilities, thresholded")
                       ->capture_default_str()
                       ->check(cli::integer());
  cmd.add_flag("--mirrored-samples", mirrored,
               "With --samples K > 1: run sample i on the input mirrored (none, left-right, "
               "upside down, both, then the same four transposed, in turn) and take its output "
               "back before merging")
      ->needs(k);
}

inline void add_model_options(CLI::App& cmd, ModelOptions& o) {
  cmd.add_option("--model", o.model, "gen.pt (default: the bundled model, or $CGANRRT_MODEL)");
  cmd.add_option("--device", o.device, "cpu or cuda, for the generator")->capture_default_str();
  add_sample_options(cmd, o.samples, o.mirrored_samples);
  cli::add_enum_option(cmd, "--reduction", o.reduction,
                       "How a map larger than the model is reduced to its input: any (a view "
                       "pixel is an obstacle when any map pixel under it is), majority, or free "
                       "(only when all are)");
  cli::add_enum_option(cmd, "--model-view", o.model_view,
                       "What the generator sees of a map larger than its input: reduced (one "
                       "pass on the map reduced to the model's size), native (one pass at the "
                       "map's own resolution) or tiled (one pass per model-sized tile)");
  cmd.add_option_function<double>(
         "--region-threshold", [&o](double t) { o.region_threshold = t; },
         "Probability-head models: the region is where the path probability is at least "
         "this (default: the threshold in gen.pt, chosen on validation maps by cganrrt "
         "calibrate or the trainer)")
      ->check(cli::number());
  cmd.add_option("--region-grow", o.region_grow,
                 "Grow the predicted region by this many model pixels through free space before "
                 "sampling from it (0 = the paper's region; 2 was chosen on validation maps)")
      ->capture_default_str()
      ->check(cli::integer());
  cli::add_switch_option(cmd, "--region-connect", o.region_connect,
                         "on: when the region does not join start and goal, add the cheapest "
                         "bridge through free space");
  cli::add_switch_option(cmd, "--turning-room", o.turning_room,
                         "A car, on: the region also holds the car's turning circles at start "
                         "and goal (a band of 3 px around each), the arcs it must drive to leave "
                         "the start and reach the goal in their headings");
  cli::add_enum_option(cmd, "--region-headings", o.headings,
                       "A car's headings in the region (the guidance share of its samples): own "
                       "(the region's own, corridor-se2's or a heading model's, else flow), flow "
                       "(the region's way to the goal, jittered) or uniform");
  cmd.add_option("--corridor-slack", o.corridor_slack,
                 "corridor planners: the region holds the pixels with d_start + d_goal <= (1 + "
                 "slack) x the shortest")
      ->capture_default_str()
      ->check(cli::number());
}

// The ranges of the options above are the library's: eval, bench and calibrate check them with
// guided::check_guidance, plan with the whole request.

// The source for `kind` with these options (`deterministic`: dropout and batch statistics off).
inline guided::SourceOptions source_options(guided::GuidanceKind kind, ModelOptions o,
                                            bool deterministic) {
  o.deterministic = deterministic;
  return guided::source_options(kind, o);
}
using guided::region_shaping;

// Runs a command's work (plan, eval, bench, calibrate), whose library messages name the options
// by their keys (region_grow), with each named as typed (--region-grow). Returns what run returns.
template <class Run>
auto with_typed_names(Run&& run) -> decltype(run()) {
  try {
    return run();
  } catch (const core::InputError& e) {
    throw core::InputError(guided::name_fields(e.what(), guided::FieldNaming::kCommandLine));
  }
}

}  // namespace cganrrt::apps
