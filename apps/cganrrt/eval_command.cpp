#include "eval_command.hpp"

#include <spdlog/spdlog.h>

#include <nlohmann/json.hpp>

#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include "cganrrt/core/error.hpp"
#include "cganrrt/core/files.hpp"
#include "cganrrt/core/map_io.hpp"
#include "cganrrt/core/render.hpp"
#include "cganrrt/datagen/dataset_reader.hpp"
#include "cganrrt/gan/metrics.hpp"
#include "cganrrt/guided/sources.hpp"
#include "cganrrt/planner/optimum.hpp"
#include "cganrrt/planner/tree_planner.hpp"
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

// Share of the path's length (sampled every 0.25 px) whose pixel lies in the free region. Points
// on a pixel border count when any pixel touching them is free.
double share_inside(const core::Path& path, const core::OccupancyGrid& region) {
  std::size_t inside = 0;
  std::size_t total = 0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    const double len = core::distance(path[i - 1], path[i]);
    const int steps = std::max(1, static_cast<int>(std::ceil(len / 0.25)));
    for (int k = 0; k < steps; ++k) {
      const core::Point2 p =
          path[i - 1] + (static_cast<double>(k) / steps) * (path[i] - path[i - 1]);
      bool free = false;
      for (const double dx : {-1e-6, 1e-6}) {
        for (const double dy : {-1e-6, 1e-6}) {
          const int x = static_cast<int>(std::floor(p.x + dx));
          const int y = static_cast<int>(std::floor(p.y + dy));
          free = free || !region.occupied(x, y);
        }
      }
      inside += free;
      ++total;
    }
  }
  return total == 0 ? 1.0 : static_cast<double>(inside) / static_cast<double>(total);
}

// Share of the map's free cells that are free in `region`.
double free_share(const core::OccupancyGrid& region, const core::OccupancyGrid& map) {
  std::size_t in = 0;
  std::size_t free = 0;
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      if (map.occupied(x, y)) continue;
      ++free;
      in += !region.occupied(x, y);
    }
  }
  return free == 0 ? 0.0 : static_cast<double>(in) / static_cast<double>(free);
}

// Where a region comes from in eval.
enum class EvalGuidance { kCgan, kCorridor };
constexpr std::array<std::pair<EvalGuidance, std::string_view>, 2> enum_names(EvalGuidance) {
  return {{{EvalGuidance::kCgan, "cgan"}, {EvalGuidance::kCorridor, "corridor"}}};
}

// One map's scores.
struct MapScores {
  bool connected = false;          // the source's own region (grown, not bridged): its score
  bool connected_bridged = false;  // after the bridge (a planner feature, not the source's score)
  gan::RegionScores region;
  double optimum_inside = 0;  // share of the exact optimal path inside the region
  double guidance_s = 0;
  double area = 0;        // the region's share of the free space
  double truth_area = 0;  // the ground truth's
  std::size_t bridge_px = 0;
};

struct Tally {
  int n = 0;
  int connected = 0;
  int connected_bridged = 0;
  double iou = 0, dice = 0, share = 0, guidance = 0, area = 0, truth_area = 0, bridge = 0;
  int share90 = 0;
  void add(const MapScores& m) {
    ++n;
    connected += m.connected;
    connected_bridged += m.connected_bridged;
    iou += m.region.iou;
    dice += m.region.dice;
    share += m.optimum_inside;
    share90 += m.optimum_inside >= 0.9;
    guidance += m.guidance_s;
    area += m.area;
    truth_area += m.truth_area;
    bridge += static_cast<double>(m.bridge_px);
  }
  nlohmann::json json() const {
    const double m = std::max(1, n);
    return {{"maps", n},
            {"connectivity", connected / m},
            {"connectivity_bridged", connected_bridged / m},
            {"bridge_px", bridge / m},
            {"iou", iou / m},
            {"dice", dice / m},
            {"optimal_path_share", share / m},
            {"maps_with_90pct_of_optimum_inside", share90 / m},
            {"region_area", area / m},
            {"truth_area", truth_area / m},
            {"guidance_ms", 1e3 * guidance / m}};
  }
};

int run_eval(const EvalOptions& o) {
  const std::vector<datagen::DatasetEntry> entries =
      datagen::read_dataset(o.data, o.splits, o.limit);
  datagen::check_images(entries);
  const auto kind = *core::parse_enum<EvalGuidance>(o.guidance) == EvalGuidance::kCgan
                        ? guided::GuidanceKind::kCgan
                        : guided::GuidanceKind::kCorridor;
  const std::unique_ptr<guided::RegionSource> source =
      guided::make_region_source(source_options(kind, o.model, o.deterministic));
  guided::RegionShaping grow_only = region_shaping(kind, o.model);
  grow_only.connect = false;
  const fs::path out = prepare_output_dir(o.out, "eval.json");

  std::map<std::string, Tally> by_split;
  std::map<std::string, Tally> by_family;
  std::map<std::string, std::vector<core::RgbImage>> grid_rows;
  Progress bar("eval", "maps");
  std::size_t done = 0;
  for (const datagen::DatasetEntry& e : entries) {
    const datagen::DatasetSample s = datagen::load_sample(e);
    const datagen::ScaledProblem p =
        datagen::scale_problem(s.map, e.problem, e.optimal_length, o.scale);
    const core::OccupancyGrid& map = p.map;
    source->seed(o.seed * 1000003 + e.index);  // dropout noise, so a rerun gives the same table
    guided::Region r = source->region(map, p.problem);
    // The ground truth (the 50 RRT paths' green) at the same scale.
    const core::Grid<float> truth = core::resampled(gan::region_weights(s.target, s.map), o.scale);
    MapScores m;
    m.region = gan::region_scores(gan::positive_mask(r.weight), gan::positive_mask(truth));
    guided::shape_region(r, map, p.problem, grow_only);
    const core::OccupancyGrid region = guided::region_map(map, r.weight, p.problem, r.disc_radius);
    const std::uint64_t rrt_seed = o.seed ^ (e.index * 7919);
    m.connected = guided::connects_in_region(region, p.problem, o.rrt_iterations, rrt_seed);
    m.connected_bridged = m.connected;
    if (!m.connected) {
      const auto t0 = std::chrono::steady_clock::now();
      m.bridge_px = guided::connect_region(r.weight, map, p.problem, r.disc_radius);
      r.guidance_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      m.connected_bridged =
          guided::connects_in_region(guided::region_map(map, r.weight, p.problem, r.disc_radius),
                                     p.problem, o.rrt_iterations, rrt_seed);
    }
    const planner::OptimalPath optimum =
        p.optimum ? *p.optimum : planner::shortest_path(map, p.problem.start, p.problem.goal);
    m.optimum_inside = optimum.exists ? share_inside(optimum.path, region) : 0.0;
    m.guidance_s = r.guidance_s;
    m.area = free_share(region, map);
    m.truth_area = free_share(guided::region_map(map, truth, p.problem, r.disc_radius), map);
    by_split[e.split].add(m);
    by_family[e.family].add(m);
    auto& rows = grid_rows[e.family];
    if (static_cast<int>(rows.size()) < o.grid_per_family) {
      core::RgbImage shown = r.output;
      if (shown.width == 0 && o.scale == 1.0) {  // a source without an image: its region
        shown = core::render_map(s.map);
        core::overlay_mask(shown, r.weight, core::colors::kPath);
      }
      if (shown.height == s.input.height) {
        rows.push_back(core::hconcat(core::hconcat(s.input, s.target), shown));
      }
    }
    ++done;
    bar.update(done, entries.size(), done);
  }
  bar.finish();

  nlohmann::json j;
  j["data"] = o.data;
  j["guidance"] = o.guidance;
  j["scale"] = o.scale;
  j["source"] = source->describe();
  j["rrt_iterations"] = o.rrt_iterations;
  j["deterministic"] = o.deterministic;
  j["samples"] = o.model.samples;
  j["mirrored_samples"] = o.model.mirrored;
  j["region_grow"] = o.model.region_grow;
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
  for (auto& [family, r] : grid_rows) rows.insert(rows.end(), r.begin(), r.end());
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
