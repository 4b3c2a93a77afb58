#include "bench_command.hpp"

#include <spdlog/spdlog.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <sstream>

#include "cganrrt/core/error.hpp"
#include "cganrrt/core/files.hpp"
#include "cganrrt/datagen/dataset_reader.hpp"
#include "cganrrt/guided/sources.hpp"
#include "cganrrt/planner/tree_planner.hpp"
#include "cli_checks.hpp"
#include "model_options.hpp"
#include "progress.hpp"
#include "report.hpp"

namespace cganrrt::apps {
namespace {
namespace fs = std::filesystem;
constexpr double kInf = std::numeric_limits<double>::infinity();

struct BenchOptions {
  ModelOptions model;
  std::string data;
  std::vector<std::string> splits{"test_seen", "test_unseen"};
  int problems = 100;  // per family
  int seeds = 3;
  double time_limit = 3.0;
  double guidance_share = 0.5;
  std::string out = "results/bench";
  bool overlap = true;   // also run CGAN-RRT* with inference overlapped
  bool corridor = true;  // also run the classical corridor baseline
  double scale = 1.0;    // maps scaled by this factor (datagen::scale_problem)
};

struct RunRecord {
  std::string family;
  std::size_t problem = 0;
  double optimum = 0;
  double guidance_s = 0;  // the region's time (the generator's inference, the corridor's searches)
  planner::PlanResult result;
  // Time, nodes at the first milestone within `ratio` of the optimum (kInf when never).
  std::pair<double, double> reach(double ratio) const {
    const double target = optimum * ratio;
    if (result.first_solution && result.first_solution->length <= target) {
      return {result.first_solution->time_s, static_cast<double>(result.first_solution->nodes)};
    }
    for (const auto& m : result.improvements) {
      if (m.length <= target) return {m.time_s, static_cast<double>(m.nodes)};
    }
    return {kInf, kInf};
  }
  double initial() const { return result.first_solution ? result.first_solution->length : kInf; }
};

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return kInf;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const auto hi = static_cast<std::size_t>(std::ceil(pos));
  if (!std::isfinite(v[lo]) || !std::isfinite(v[hi])) return v[hi];
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

std::string fmt(double v, const char* f) {
  if (!std::isfinite(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

int run_bench(const BenchOptions& o) {
  guided::check_guidance(o.model);
  std::vector<datagen::DatasetEntry> all = datagen::read_dataset(o.data, o.splits, 0);
  std::map<std::string, int> per_family;
  std::vector<datagen::DatasetEntry> entries;
  for (auto& e : all) {
    if (per_family[e.family]++ < o.problems) entries.push_back(std::move(e));
  }
  datagen::check_images(entries);
  const std::unique_ptr<guided::RegionSource> cgan =
      guided::make_region_source(source_options(guided::GuidanceKind::kCgan, o.model, false));
  const std::unique_ptr<guided::RegionSource> corridor =
      guided::make_region_source(source_options(guided::GuidanceKind::kCorridor, o.model, false));
  const fs::path out = prepare_output_dir(o.out, "bench.json");
  // RRT*, CGAN-RRT* predicting first (the paper) and while it plans, and the corridor baseline.
  struct Variant {
    std::string name;
    guided::PlannerKind kind;
    guided::InferenceMode mode;
    bool wanted;
  };
  const std::vector<Variant> variants{
      {"rrtstar", guided::PlannerKind::kRrtStar, guided::InferenceMode::kBefore, true},
      {"cgan-rrtstar", guided::PlannerKind::kCganRrtStar, guided::InferenceMode::kBefore, true},
      {"cgan-rrtstar-overlap", guided::PlannerKind::kCganRrtStar, guided::InferenceMode::kOverlap,
       o.overlap},
      {"corridor-rrtstar", guided::PlannerKind::kCorridorRrtStar, guided::InferenceMode::kBefore,
       o.corridor}};
  std::vector<std::unique_ptr<guided::GuidedPlanner>> planners;
  for (const Variant& v : variants) {
    const guided::GuidanceKind guidance = guided::guidance_of(v.kind);
    guided::GuidedConfig c = guided::guided_config(v.kind, o.guidance_share);
    c.shaping = region_shaping(guidance, o.model);
    c.inference = v.mode;
    guided::RegionSource* source = guidance == guided::GuidanceKind::kCgan       ? cgan.get()
                                   : guidance == guided::GuidanceKind::kCorridor ? corridor.get()
                                                                                 : nullptr;
    planners.push_back(v.wanted ? std::make_unique<guided::GuidedPlanner>(c, source) : nullptr);
  }
  std::map<std::string, std::vector<RunRecord>> runs;  // by planner name
  Progress bar("bench", "problems");
  std::size_t done = 0;
  for (const auto& e : entries) {
    const datagen::DatasetSample s = datagen::load_sample(e);
    const datagen::ScaledProblem p =
        datagen::scale_problem(s.map, e.problem, e.optimal_length, o.scale);
    for (std::size_t k = 0; k < variants.size(); ++k) {
      if (!planners[k]) continue;
      for (int seed = 1; seed <= o.seeds; ++seed) {
        RunRecord rec;
        rec.family = e.family;
        rec.problem = e.index;
        rec.optimum = p.optimal_length;
        cgan->seed(static_cast<std::uint64_t>(seed) * 7919 + e.index);
        core::Rng rng = core::Rng::for_stream(static_cast<std::uint64_t>(seed), e.index);
        guided::GuidedRun run = planners[k]->plan(
            p.map, p.problem, planner::cost_below(p.optimal_length * 1.01), o.time_limit, rng);
        rec.result = std::move(run.result);
        rec.guidance_s = run.region ? run.region->guidance_s : 0.0;
        runs[variants[k].name].push_back(std::move(rec));
      }
    }
    ++done;
    bar.update(done, entries.size(), done);
  }
  bar.finish();

  // Per family and planner: medians and quartiles.
  nlohmann::json j;
  j["data"] = o.data;
  j["model"] = cgan->describe();
  j["corridor_slack"] = o.model.corridor_slack;
  j["samples"] = o.model.samples;
  j["mirrored_samples"] = o.model.mirrored_samples;
  j["region_grow"] = o.model.region_grow;
  j["seeds"] = o.seeds;
  j["scale"] = o.scale;
  j["time_limit_s"] = o.time_limit;
  std::ostringstream md;
  md << "| family | planner | runs | reached 1% | time to 1% (s) median [q1, q3] | nodes at 1% "
        "median [q1, q3] | time to 5% (s) | nodes at 5% | initial length / opt | guidance ms |\n"
        "|---|---|---|---|---|---|---|---|---|---|\n";
  std::vector<std::string> families;
  for (const auto& [f, n] : per_family) families.push_back(f);
  for (const auto& family : families) {
    for (const auto& [name, rs] : runs) {
      std::vector<double> t1, n1, t5, n5, init, guidance;
      int reached = 0;
      for (const auto& r : rs) {
        if (r.family != family) continue;
        guidance.push_back(r.guidance_s);
        const auto a = r.reach(1.01);
        const auto b = r.reach(1.05);
        t1.push_back(a.first);
        n1.push_back(a.second);
        t5.push_back(b.first);
        n5.push_back(b.second);
        init.push_back(r.initial() / r.optimum);
        reached += std::isfinite(a.first);
      }
      j["families"][family][name] = {
          {"runs", t1.size()},
          {"reached_1pct", t1.empty() ? 0.0 : reached / static_cast<double>(t1.size())},
          {"time_1pct_s", {quantile(t1, 0.25), quantile(t1, 0.5), quantile(t1, 0.75)}},
          {"nodes_1pct", {quantile(n1, 0.25), quantile(n1, 0.5), quantile(n1, 0.75)}},
          {"time_5pct_s", {quantile(t5, 0.25), quantile(t5, 0.5), quantile(t5, 0.75)}},
          {"nodes_5pct", {quantile(n5, 0.25), quantile(n5, 0.5), quantile(n5, 0.75)}},
          {"initial_over_optimum",
           {quantile(init, 0.25), quantile(init, 0.5), quantile(init, 0.75)}},
          {"guidance_s", quantile(guidance, 0.5)}};
      md << "| " << family << " | " << name << " | " << t1.size() << " | "
         << fmt(100.0 * reached / static_cast<double>(std::max<std::size_t>(1, t1.size())),
                "%.0f%%")
         << " | " << fmt(quantile(t1, 0.5), "%.3f") << " [" << fmt(quantile(t1, 0.25), "%.3f")
         << ", " << fmt(quantile(t1, 0.75), "%.3f") << "] | " << fmt(quantile(n1, 0.5), "%.0f")
         << " [" << fmt(quantile(n1, 0.25), "%.0f") << ", " << fmt(quantile(n1, 0.75), "%.0f")
         << "] | " << fmt(quantile(t5, 0.5), "%.3f") << " | " << fmt(quantile(n5, 0.5), "%.0f")
         << " | " << fmt(quantile(init, 0.5), "%.3f") << " | "
         << fmt(1e3 * quantile(guidance, 0.5), "%.1f") << " |\n";
    }
  }
  // The paper's four-map format: the first problem of up to four families.
  md << "\nFour maps in the paper's format (medians over seeds; time includes inference):\n\n"
        "| map | planner | time to 1% (s) | nodes | initial path length | optimal path length |\n"
        "|---|---|---|---|---|---|\n";
  int shown = 0;
  for (const auto& family : families) {
    if (shown++ == 4) break;
    std::size_t problem = 0;
    bool found = false;
    for (const auto& r : runs.begin()->second) {
      if (r.family == family) {
        problem = r.problem;
        found = true;
        break;
      }
    }
    if (!found) continue;
    for (const auto& [name, rs] : runs) {
      std::vector<double> t1, n1, init;
      double opt = 0;
      for (const auto& r : rs) {
        if (r.problem != problem) continue;
        t1.push_back(r.reach(1.01).first);
        n1.push_back(r.reach(1.01).second);
        init.push_back(r.initial());
        opt = r.optimum;
      }
      md << "| " << family << " #" << problem << " | " << name << " | "
         << fmt(quantile(t1, 0.5), "%.3f") << " | " << fmt(quantile(n1, 0.5), "%.0f") << " | "
         << fmt(quantile(init, 0.5), "%.1f") << " | " << fmt(opt, "%.1f") << " |\n";
    }
  }
  // Every run's record, for charts (scripts/results_doc.py draws the convergence per family):
  // trace = (time s, length) at the first solution and at each later improvement.
  for (const auto& [name, rs] : runs) {
    nlohmann::json records = nlohmann::json::array();
    for (const auto& r : rs) {
      nlohmann::json trace = nlohmann::json::array();
      if (r.result.first_solution) {
        trace.push_back({r.result.first_solution->time_s, r.result.first_solution->length});
      }
      for (const auto& m : r.result.improvements) trace.push_back({m.time_s, m.length});
      records.push_back({{"family", r.family},
                         {"problem", r.problem},
                         {"optimum", r.optimum},
                         {"guidance_s", r.guidance_s},
                         {"trace", std::move(trace)}});
    }
    j["runs"][name] = std::move(records);
  }
  write_json((out / "bench.json").string(), j);
  core::write_file_atomic((out / "bench.md").string(), md.str());
  std::fputs(md.str().c_str(), stdout);
  spdlog::info("wrote {}/bench.json and bench.md", o.out);
  return 0;
}

}  // namespace

void setup_bench_command(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* cmd =
      app.add_subcommand("bench", "Table I: CGAN-RRT* vs RRT* against the exact optimum");
  cmd->add_option("--data", o->data, "Dataset directory (from cganrrt datagen)")->required();
  add_model_options(*cmd, o->model);
  cmd->add_option("--splits", o->splits, "Splits to draw problems from")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--problems", o->problems, "Problems per family")
      ->capture_default_str()
      ->check(cli::positive());
  cmd->add_option("--seeds", o->seeds, "Seeds per problem and planner")
      ->capture_default_str()
      ->check(cli::positive());
  cmd->add_option("--time-limit", o->time_limit, "Seconds per run (runs stop within 1%)")
      ->capture_default_str()
      ->check(cli::positive());
  cmd->add_option("--guidance-share", o->guidance_share, "Share of guided samples")
      ->capture_default_str()
      ->check(cli::range(0.0, 1.0));
  cmd->add_option("--scale", o->scale,
                  "Scale each map by this factor first (an integer replicates each pixel: the "
                  "same layout scanned finer; start, goal and optimum follow)")
      ->capture_default_str()
      ->check(cli::range(0.25, 16.0));
  cmd->add_option("--out", o->out, "Output directory")->capture_default_str();
  cmd->add_flag("--overlap,!--no-overlap", o->overlap,
                "Also run cgan-rrtstar-overlap: the prediction on a second core while planning "
                "starts (plan --inference overlap)")
      ->capture_default_str();
  cmd->add_flag("--corridor,!--no-corridor", o->corridor,
                "Also run corridor-rrtstar: the classical corridor from exact grid distances "
                "(--corridor-slack)")
      ->capture_default_str();
  cmd->callback([o] {
    const int rc = run_bench(*o);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace cganrrt::apps
