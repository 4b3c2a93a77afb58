#include "eval_command.hpp"

#include <spdlog/spdlog.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cganrrt/core/enum.hpp"
#include "cganrrt/core/error.hpp"
#include "cganrrt/core/files.hpp"
#include "cganrrt/core/render.hpp"
#include "cganrrt/datagen/dataset_reader.hpp"
#include "cganrrt/evaluation/evaluate.hpp"
#include "cganrrt/guided/sources.hpp"
#include "cli_checks.hpp"
#include "model_options.hpp"
#include "progress.hpp"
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

// The regions eval scores.
std::vector<std::string> eval_guidance_choices() {
  std::vector<std::string> out;
  for (const auto& [kind, name] : enum_names(evaluation::EvalRegion{})) out.emplace_back(name);
  return out;
}

int run_eval(const EvalOptions& o) {
  evaluation::EvalRequest request;
  request.data = o.data;
  request.splits = o.splits;
  request.limit = o.limit;
  request.guidance = *core::parse_enum<evaluation::EvalRegion>(o.guidance);
  request.options = o.model;
  request.options.deterministic = o.deterministic;
  request.rrt_iterations = o.rrt_iterations;
  request.seed = o.seed;
  request.scale = o.scale;
  request.grid_per_family = o.grid_per_family;
  const evaluation::EvalMaps maps = evaluation::read_maps(request);
  const OutputDir out_dir(o.out, "eval.json");
  const fs::path& out = out_dir.path();
  Progress bar("eval", "maps");
  request.progress = [&bar](std::size_t done, std::size_t total) { bar.update(done, total); };
  const evaluation::EvalReport report = evaluation::evaluate(request, maps);
  bar.finish();
  core::write_file_atomic((out / "eval.json").string(), report.to_json());
  const std::string md = report.table();
  core::write_file_atomic((out / "eval.md").string(), md);
  core::write_file_atomic((out / "maps.jsonl").string(), report.maps_jsonl());
  std::fputs(md.c_str(), stdout);
  const core::RgbImage grid = report.grid();
  if (grid.width > 0) core::save_png((out / "grid.png").string(), grid);
  spdlog::info(
      "wrote {}/eval.json, eval.md, maps.jsonl (each map's scores) and grid.png (input | ground "
      "truth | prediction)",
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
                  "The region scored: the generator's (cgan), the classical corridor, on a car "
                  "dataset the heading-aware corridor (corridor-se2), the dataset's own truth "
                  "shaped as the generator's region (truth: what a model that predicted it "
                  "exactly would score), or the whole free space (free: how many maps the "
                  "connectivity test's RRT solves at all, the ceiling of any region)")
      ->capture_default_str()
      ->check(CLI::IsMember(eval_guidance_choices()));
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
    const int rc = with_typed_names([&] { return run_eval(*o); });
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace cganrrt::apps
