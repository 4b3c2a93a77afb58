#include "eval_command.hpp"

#include <spdlog/spdlog.h>

#include <nlohmann/json.hpp>

#include <array>
#include <filesystem>
#include <map>
#include <memory>
#include <sstream>

#include "cganrrt/core/error.hpp"
#include "cganrrt/core/files.hpp"
#include "cganrrt/core/render.hpp"
#include "cganrrt/datagen/dataset_reader.hpp"
#include "cganrrt/guided/sources.hpp"
#include "cli_checks.hpp"
#include "model_options.hpp"
#include "region_scoring.hpp"
#include "report.hpp"

namespace cganrrt::apps {
namespace {
namespace fs = std::filesystem;

struct EvalOptions {
  ModelOptions model;
  std::string guidance = "cgan";
  std::string data;
  std::vector<std::string> splits{"test_seen", "test_unseen"};
  int limit = 0;
  std::size_t rrt_iterations = 20000;
  std::uint64_t seed = 1;
  std::string out = "results/eval";
  int grid_per_family = 3;
  bool deterministic = false;
  double scale = 1.0;
};

// Where a region comes from in eval.
enum class EvalGuidance { kCgan, kCorridor };
constexpr std::array<std::pair<EvalGuidance, std::string_view>, 2> enum_names(EvalGuidance) {
  return {{{EvalGuidance::kCgan, "cgan"}, {EvalGuidance::kCorridor, "corridor"}}};
}

int run_eval(const EvalOptions& o) {
  guided::check_guidance(o.model);
  const std::vector<datagen::DatasetEntry> entries =
      datagen::read_dataset(o.data, o.splits, o.limit);
  datagen::check_images(entries);
  const auto kind = *core::parse_enum<EvalGuidance>(o.guidance) == EvalGuidance::kCgan
                        ? guided::GuidanceKind::kCgan
                        : guided::GuidanceKind::kCorridor;
  const std::unique_ptr<guided::RegionSource> source =
      guided::make_region_source(source_options(kind, o.model, o.deterministic));
  const fs::path out = prepare_output_dir(o.out, "eval.json");

  ScoringOptions scoring;
  scoring.scale = o.scale;
  scoring.rrt_iterations = o.rrt_iterations;
  scoring.seed = o.seed;
  scoring.grid_per_family = o.grid_per_family;
  const Scores scores = score_regions(entries, *source, region_shaping(kind, o.model), scoring);
  const auto& [by_split, by_family, grid_rows] = scores;

  nlohmann::json j;
  j["data"] = o.data;
  j["guidance"] = o.guidance;
  j["scale"] = o.scale;
  j["source"] = source->describe();
  j["rrt_iterations"] = o.rrt_iterations;
  j["deterministic"] = o.deterministic;
  j["samples"] = o.model.samples;
  j["mirrored_samples"] = o.model.mirrored_samples;
  j["region_grow"] = o.model.region_grow;
  if (o.model.region_threshold) j["region_threshold"] = *o.model.region_threshold;
  for (const auto& [k, t] : by_split) j["splits"][k] = t.json();
  for (const auto& [k, t] : by_family) j["families"][k] = t.json();
  write_json((out / "eval.json").string(), j);

  std::ostringstream md;
  md << "| set | maps | connectivity | bridged | IoU | Dice | optimal path inside (mean) | maps "
        "with "
        ">= 90% inside | region / free space | ground truth / free space | guidance ms "
        "|\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  const auto row = [&](const std::string& name, const Tally& t) {
    const nlohmann::json v = t.json();
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "| %s | %d | %.1f%% | %.1f%% | %.3f | %.3f | %.1f%% | %.1f%% | %.1f%% | %.1f%% | "
                  "%.1f |\n",
                  name.c_str(), t.n, 100 * v["connectivity"].get<double>(),
                  100 * v["connectivity_bridged"].get<double>(), v["iou"].get<double>(),
                  v["dice"].get<double>(), 100 * v["optimal_path_share"].get<double>(),
                  100 * v["maps_with_90pct_of_optimum_inside"].get<double>(),
                  100 * v["region_area"].get<double>(), 100 * v["truth_area"].get<double>(),
                  v["guidance_ms"].get<double>());
    md << buf;
  };
  for (const auto& [k, t] : by_split) row(k, t);
  for (const auto& [k, t] : by_family) row("family " + k, t);
  core::write_file_atomic((out / "eval.md").string(), md.str());
  std::fputs(md.str().c_str(), stdout);

  std::vector<core::RgbImage> rows;
  for (const auto& [family, r] : grid_rows) rows.insert(rows.end(), r.begin(), r.end());
  if (!rows.empty()) core::save_png((out / "grid.png").string(), core::vstack(rows));
  spdlog::info("wrote {}/eval.json, eval.md and grid.png (input | ground truth | prediction)",
               o.out);
  return 0;
}

}  // namespace

void setup_eval_command(CLI::App& app) {
  auto o = std::make_shared<EvalOptions>();
  CLI::App* cmd = app.add_subcommand("eval", "Connectivity test and region scores of a model");
  cmd->add_option("--data", o->data, "Dataset directory (from cganrrt datagen)")->required();
  add_model_options(*cmd, o->model);
  cmd->add_option("--guidance", o->guidance,
                  "The region scored: the generator's (cgan) or the classical corridor")
      ->capture_default_str()
      ->check(cli::one_of<EvalGuidance>());
  cmd->add_option("--splits", o->splits, "Splits to evaluate")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--limit", o->limit, "Maps per split (0 = all)")->check(cli::non_negative());
  cmd->add_option("--scale", o->scale,
                  "Scale each map by this factor first (nearest neighbour: an integer replicates "
                  "each pixel; start, goal, truth and optimum follow)")
      ->capture_default_str()
      ->check(cli::range(0.25, 16.0));
  cmd->add_option("--rrt-iterations", o->rrt_iterations, "RRT budget in the predicted region")
      ->capture_default_str()
      ->check(cli::positive());
  cmd->add_option("--seed", o->seed, "Seed of the RRT runs")->capture_default_str();
  cmd->add_option("--out", o->out, "Output directory")->capture_default_str();
  cmd->add_option("--grid", o->grid_per_family, "Maps per family in grid.png")
      ->capture_default_str();
  cmd->add_flag("--deterministic", o->deterministic, "Predict with dropout and batch stats off");
  cmd->callback([o] {
    const int rc = run_eval(*o);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace cganrrt::apps
