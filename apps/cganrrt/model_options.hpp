#pragma once

// The generator options that plan, eval and bench share: which model, where it runs, and how its
// output becomes a sampling region.
#include <CLI/CLI.hpp>

#include <string>

#include "cli_checks.hpp"
#include "guidance.hpp"

namespace cganrrt::apps {

struct ModelOptions {
  std::string model;  // empty: the bundled default model
  std::string device = "cpu";
  int samples = 1;        // generator samples (dropout noise) merged per prediction
  bool mirrored = false;  // the samples run on mirrored inputs
  // Pixels the predicted region grows through free space: 2 was chosen on the validation split
  // (docs/gan.md); 0 is the paper's region.
  int region_grow = 2;
};

inline void add_model_options(CLI::App& cmd, ModelOptions& o) {
  cmd.add_option("--model", o.model, "gen.pt (default: the bundled model, or $CGANRRT_MODEL)");
  cmd.add_option("--device", o.device, "cpu or cuda, for the generator")->capture_default_str();
  CLI::Option* samples = cmd.add_option("--samples", o.samples,
                                        "Generator samples (dropout noise) merged per prediction")
                             ->capture_default_str()
                             ->check(cli::range(1, 64));
  cmd.add_flag("--mirrored-samples", o.mirrored,
               "With --samples K > 1: run sample i on the input mirrored (none, left-right, "
               "upside down, both, then the same four transposed, in turn) and take its output "
               "back before merging")
      ->needs(samples);
  cmd.add_option("--region-grow", o.region_grow,
                 "Grow the predicted region by this many pixels through free space before "
                 "sampling from it (0 = the paper's region; 2 was chosen on validation maps)")
      ->capture_default_str()
      ->check(cli::range(0, 64));
}

// Applies the options that act on predictions (the model and device are given at construction).
inline void apply_model_options(RegionPredictor& predictor, const ModelOptions& o) {
  predictor.set_samples(o.samples);
  predictor.set_mirrored_samples(o.mirrored);
  predictor.set_region_grow(o.region_grow);
}

}  // namespace cganrrt::apps
