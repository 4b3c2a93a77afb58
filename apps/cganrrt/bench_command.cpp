#include "bench_command.hpp"

#include <spdlog/spdlog.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

#include "cganrrt/core/enum.hpp"
#include "cganrrt/core/error.hpp"
#include "cganrrt/core/files.hpp"
#include "cganrrt/core/stats.hpp"
#include "cganrrt/datagen/dataset_reader.hpp"
#include "cganrrt/guided/sources.hpp"
#include "cganrrt/planner/lattice.hpp"
#include "cganrrt/planner/run_record.hpp"
#include "cganrrt/planner/tree_planner.hpp"
#include "cganrrt/planner/vehicle_json.hpp"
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
  bool cgan = true;      // run CGAN-RRT* at all (a car dataset before a car model exists)
  double scale = 1.0;    // maps scaled by this factor (datagen::scale_problem)
  double turning_radius =
      0.0;  // a car dataset: every problem's car turns at this radius (0: its own)
  std::vector<std::string> planners;  // only these rows (empty: every row the dataset has)
  double region_weight = planner::SearchConfig{}.region_weight;  // the guided searches'
};

// Time and nodes at a run's first milestone within `ratio` of its reference (kInf when never).
std::pair<double, double> reach(const planner::RunRecord& r, double ratio) {
  const auto p = core::first_within(planner::trace_of(r.result, planner::TraceCount::kNodes),
                                    r.reference.cost, ratio);
  return p ? std::pair{p->time_s, p->count} : std::pair{kInf, kInf};
}

double initial(const planner::RunRecord& r) {
  return r.result.first_solution ? r.result.first_solution->length : kInf;
}

std::string fmt(double v, const char* f) {
  if (!std::isfinite(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// The car lattice's search as a run: its first and only solution is its best path's cost, found
// when both searches end (planner::CarLattice::corridor at slack 0); its nodes are the lattice's
// states.
planner::PlanResult lattice_run(const core::OccupancyGrid& map, const planner::Problem& problem,
                                const planner::Vehicle& vehicle) {
  const auto t0 = std::chrono::steady_clock::now();
  const planner::CarLattice lattice(map, vehicle);
  const planner::LatticeCorridor c = lattice.corridor(problem.start, problem.goal, 0.0);
  planner::PlanResult r;
  if (std::isfinite(c.best_cost)) {
    planner::Milestone m;
    m.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    m.length = c.best_cost;
    m.nodes = lattice.states();
    r.first_solution = m;
    r.length = c.best_cost;
    r.status = planner::PlanStatus::kSolved;
    r.time_s = m.time_s;
  }
  return r;
}

// The bench's milestones: 1% and 5% of the exact optimum for the point robot, 5% and 10% of the
// reference for a car.
struct Milestones {
  bool cars = false;
  double near = 1.01;
  double far = 1.05;
  std::string near_name() const { return cars ? "5%" : "1%"; }
  std::string far_name() const { return cars ? "10%" : "5%"; }
};

// One family's runs of one planner: quartiles of the times and nodes at the milestones and of the
// first path's length over the reference.
struct RowStats {
  std::size_t runs = 0;
  double reached = 0;  // share of runs at the near milestone
  std::array<double, 3> t_near{}, n_near{}, t_far{}, n_far{}, initial{};
  double guidance_s = 0;  // median
};

std::array<double, 3> quartiles(const std::vector<double>& v) {
  return {core::quantile(v, 0.25), core::quantile(v, 0.5), core::quantile(v, 0.75)};
}

RowStats row_stats(const std::vector<planner::RunRecord>& runs, const std::string& family,
                   const Milestones& m) {
  std::vector<double> t1, n1, t5, n5, init, guidance;
  int reached = 0;
  for (const planner::RunRecord& r : runs) {
    if (r.problem.family != family) continue;
    guidance.push_back(r.guidance_s);
    const auto at_near = reach(r, m.near);
    const auto at_far = reach(r, m.far);
    t1.push_back(at_near.first);
    n1.push_back(at_near.second);
    t5.push_back(at_far.first);
    n5.push_back(at_far.second);
    init.push_back(initial(r) / r.reference.cost);
    reached += std::isfinite(at_near.first);
  }
  RowStats s;
  s.runs = t1.size();
  s.reached = t1.empty() ? 0.0 : reached / static_cast<double>(t1.size());
  s.t_near = quartiles(t1);
  s.n_near = quartiles(n1);
  s.t_far = quartiles(t5);
  s.n_far = quartiles(n5);
  s.initial = quartiles(init);
  s.guidance_s = core::quantile(guidance, 0.5);
  return s;
}

using RunsByPlanner = std::map<std::string, std::vector<planner::RunRecord>>;

// Every family's row of every planner, in the tables' order (families, then planners by name).
struct Row {
  std::string family;
  std::string planner;
  RowStats stats;
};

std::vector<Row> rows_of(const RunsByPlanner& runs, const std::vector<std::string>& families,
                         const Milestones& m) {
  std::vector<Row> rows;
  for (const std::string& family : families) {
    for (const auto& [name, rs] : runs) rows.push_back({family, name, row_stats(rs, family, m)});
  }
  return rows;
}

// bench.json's "families": per family and planner, the row's figures.
nlohmann::json families_json(const std::vector<Row>& rows, const Milestones& m) {
  const std::string ka = m.cars ? "5pct" : "1pct";
  const std::string kb = m.cars ? "10pct" : "5pct";
  nlohmann::json j = nlohmann::json::object();
  for (const Row& row : rows) {
    const RowStats& s = row.stats;
    j[row.family][row.planner] = {{"runs", s.runs},
                                  {"reached_" + ka, s.reached},
                                  {"time_" + ka + "_s", s.t_near},
                                  {"nodes_" + ka, s.n_near},
                                  {"time_" + kb + "_s", s.t_far},
                                  {"nodes_" + kb, s.n_far},
                                  {"initial_over_optimum", s.initial},
                                  {"guidance_s", s.guidance_s}};
  }
  return j;
}

// bench.md, the table the command prints: a row per family and planner, then the paper's
// four-map format (the first problem of up to four families, medians over seeds).
std::string bench_table(const std::vector<Row>& rows, const RunsByPlanner& runs,
                        const std::vector<std::string>& families, const Milestones& m) {
  const std::string a = m.near_name();
  const std::string b = m.far_name();
  std::ostringstream md;
  md << "| family | planner | runs | reached " << a << " | time to " << a
     << " (s) median [q1, q3] | nodes at " << a << " median [q1, q3] | time to " << b
     << " (s) | nodes at " << b << " | initial length / " << (m.cars ? "reference" : "opt")
     << " | guidance ms |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Row& row : rows) {
    const RowStats& s = row.stats;
    md << "| " << row.family << " | " << row.planner << " | " << s.runs << " | "
       << fmt(100.0 * s.reached, "%.0f%%") << " | " << fmt(s.t_near[1], "%.3f") << " ["
       << fmt(s.t_near[0], "%.3f") << ", " << fmt(s.t_near[2], "%.3f") << "] | "
       << fmt(s.n_near[1], "%.0f") << " [" << fmt(s.n_near[0], "%.0f") << ", "
       << fmt(s.n_near[2], "%.0f") << "] | " << fmt(s.t_far[1], "%.3f") << " | "
       << fmt(s.n_far[1], "%.0f") << " | " << fmt(s.initial[1], "%.3f") << " | "
       << fmt(1e3 * s.guidance_s, "%.1f") << " |\n";
  }
  md << "\nFour maps in the paper's format (medians over seeds; time includes inference):\n\n"
        "| map | planner | time to "
     << a << " (s) | nodes | initial path length | " << (m.cars ? "reference" : "optimal")
     << " path length |\n|---|---|---|---|---|---|\n";
  int shown = 0;
  for (const std::string& family : families) {
    if (shown++ == 4 || runs.empty()) break;
    const auto first = std::find_if(runs.begin()->second.begin(), runs.begin()->second.end(),
                                    [&](const auto& r) { return r.problem.family == family; });
    if (first == runs.begin()->second.end()) continue;
    const std::int64_t problem = first->problem.index;
    for (const auto& [name, rs] : runs) {
      std::vector<double> t1, n1, init;
      double reference = 0;
      for (const planner::RunRecord& r : rs) {
        if (r.problem.index != problem) continue;
        const auto [time, nodes] = reach(r, m.near);
        t1.push_back(time);
        n1.push_back(nodes);
        init.push_back(initial(r));
        reference = r.reference.cost;
      }
      md << "| " << family << " #" << problem << " | " << name << " | "
         << fmt(core::quantile(t1, 0.5), "%.3f") << " | " << fmt(core::quantile(n1, 0.5), "%.0f")
         << " | " << fmt(core::quantile(init, 0.5), "%.1f") << " | " << fmt(reference, "%.1f")
         << " |\n";
    }
  }
  return md.str();
}

int run_bench(const BenchOptions& o) {
  const planner::Machine machine = planner::Machine::now();
  guided::check_guidance(o.model);
  std::vector<datagen::DatasetEntry> all = datagen::read_dataset(o.data, o.splits, 0);
  std::map<std::string, int> per_family;
  std::vector<datagen::DatasetEntry> entries;
  for (auto& e : all) {
    if (per_family[e.family]++ < o.problems) entries.push_back(std::move(e));
  }
  datagen::check_images(entries);
  // A car dataset has no exact optimum: every run goes to the time limit and is measured against
  // the problem's reference cost, the best cost any run reached (a path that exists, so at least
  // the optimum); the milestones are then 5% and 10% of it instead of 1% and 5%. The car
  // lattice's search is a row of its own: its states snap to pixels and 5-degree bins, so its
  // cost estimates the optimum without being a drivable path's.
  const bool cars = !entries.empty() && entries.front().vehicle.is_car();
  if (o.turning_radius > 0 && !cars) {
    throw core::InputError("--turning-radius: " + o.data +
                           " is a point-robot dataset; the option sets a car dataset's radius");
  }
  if (o.turning_radius > 0) {
    for (datagen::DatasetEntry& e : entries) e.vehicle.turning_radius = o.turning_radius;
  }
  Milestones milestones;
  if (cars) milestones = {true, 1.05, 1.10};
  const auto source_for = [&](guided::GuidanceKind kind) {
    guided::SourceOptions options = source_options(kind, o.model, false);
    if (!entries.empty()) options.vehicle = entries.front().vehicle;  // each map sets its own
    return guided::make_region_source(options);
  };
  // RRT*, CGAN-RRT* predicting first (the paper) and while it plans, and the corridor baseline;
  // for a car also the search.
  struct Variant {
    std::string name;
    guided::PlannerKind kind;
    guided::InferenceMode mode;
    bool wanted;
  };
  const std::vector<Variant> variants{
      {"rrtstar", guided::PlannerKind::kRrtStar, guided::InferenceMode::kBefore, true},
      {"cgan-rrtstar", guided::PlannerKind::kCganRrtStar, guided::InferenceMode::kBefore, o.cgan},
      {"cgan-rrtstar-overlap", guided::PlannerKind::kCganRrtStar, guided::InferenceMode::kOverlap,
       o.cgan && o.overlap},
      {"corridor-rrtstar", guided::PlannerKind::kCorridorRrtStar, guided::InferenceMode::kBefore,
       o.corridor},
      {"corridor-se2-rrtstar", guided::PlannerKind::kCorridorSe2RrtStar,
       guided::InferenceMode::kBefore, cars && o.corridor},
      // A car's search, unguided and preferring each region's poses.
      {"hybrid-astar", guided::PlannerKind::kHybridAStar, guided::InferenceMode::kBefore, cars},
      {"cgan-hybrid-astar", guided::PlannerKind::kCganHybridAStar, guided::InferenceMode::kBefore,
       cars && o.cgan},
      {"corridor-hybrid-astar", guided::PlannerKind::kCorridorHybridAStar,
       guided::InferenceMode::kBefore, cars && o.corridor}};
  for (const std::string& name : o.planners) {
    const auto v = std::find_if(variants.begin(), variants.end(),
                                [&](const Variant& x) { return x.name == name; });
    if (v == variants.end()) {
      std::string names;
      for (const Variant& x : variants) names += (names.empty() ? "" : ", ") + x.name;
      throw core::InputError("--planners: no row '" + name + "'; the rows are " + names);
    }
    if (!v->wanted) {
      throw core::InputError("--planners: " + name +
                             " does not run here (a car's row on a point-robot dataset, or a "
                             "row that a --no- flag leaves out)");
    }
  }
  // The rows that run: wanted here, and listed (every wanted row without --planners).
  const auto runs_row = [&](const Variant& v) {
    return v.wanted && (o.planners.empty() || std::find(o.planners.begin(), o.planners.end(),
                                                        v.name) != o.planners.end());
  };
  // A region source only where a row that runs takes its guidance (no model load without one).
  const auto source_if_used = [&](guided::GuidanceKind kind) {
    const bool used = std::any_of(variants.begin(), variants.end(), [&](const Variant& v) {
      return runs_row(v) && guided::spec_of(v.kind).guidance == kind;
    });
    return used ? source_for(kind) : nullptr;
  };
  const std::unique_ptr<guided::RegionSource> cgan = source_if_used(guided::GuidanceKind::kCgan);
  const std::unique_ptr<guided::RegionSource> corridor =
      source_if_used(guided::GuidanceKind::kCorridor);
  const std::unique_ptr<guided::RegionSource> corridor_se2 =
      source_if_used(guided::GuidanceKind::kCorridorSe2);
  const OutputDir out_dir(o.out, "bench.json");
  const fs::path& out = out_dir.path();
  std::vector<std::unique_ptr<guided::GuidedPlanner>> planners;
  for (const Variant& v : variants) {
    const guided::GuidanceKind guidance = guided::spec_of(v.kind).guidance;
    guided::GuidedConfig c = guided::guided_config(v.kind, o.guidance_share);
    c.shaping = region_shaping(guidance, o.model);
    c.headings = o.model.headings;
    c.inference = v.mode;
    c.search_config.region_weight = o.region_weight;
    guided::RegionSource* source = guidance == guided::GuidanceKind::kCgan       ? cgan.get()
                                   : guidance == guided::GuidanceKind::kCorridor ? corridor.get()
                                   : guidance == guided::GuidanceKind::kCorridorSe2
                                       ? corridor_se2.get()
                                       : nullptr;
    planners.push_back(runs_row(v) ? std::make_unique<guided::GuidedPlanner>(c, source) : nullptr);
  }
  // The settings each row ran with, for its records.
  const auto options_of = [&](const Variant& v) {
    nlohmann::json options = {{"time_limit_s", o.time_limit},
                              {"scale", o.scale},
                              {"planner", std::string(core::enum_name(v.kind))}};
    if (guided::spec_of(v.kind).guidance != guided::GuidanceKind::kNone) {
      options["inference"] = std::string(core::enum_name(v.mode));
      options["guidance_share"] = o.guidance_share;
    }
    return options;
  };
  RunsByPlanner runs;
  Progress bar("bench", "problems");
  std::size_t done = 0;
  for (const auto& e : entries) {
    const datagen::DatasetSample s = datagen::load_sample(e);
    const datagen::ScaledProblem p =
        datagen::scale_problem(s.map, e.problem, e.optimal_length, o.scale);
    planner::Vehicle vehicle = e.vehicle;  // at the map's scale
    vehicle.turning_radius *= o.scale;
    vehicle.robot_radius *= o.scale;
    for (guided::RegionSource* source : {cgan.get(), corridor.get(), corridor_se2.get()}) {
      if (source != nullptr) source->set_vehicle(vehicle);
    }
    // A car's runs have no target to stop at; the reference comes after them.
    const planner::Termination stop =
        cars ? planner::iterations(std::numeric_limits<std::size_t>::max())
             : planner::cost_below(p.optimal_length * milestones.near);
    planner::RunRecord base;
    base.command = "bench";
    base.problem = {e.file, e.family, static_cast<std::int64_t>(e.index), p.problem, vehicle};
    base.machine = machine;
    base.reference = {p.optimal_length, "exact optimum"};
    std::vector<planner::RunRecord> of_problem;
    for (std::size_t k = 0; k < variants.size(); ++k) {
      if (!planners[k]) continue;
      planners[k]->set_vehicle(vehicle);
      for (int seed = 1; seed <= o.seeds; ++seed) {
        planner::RunRecord rec = base;
        rec.planner = variants[k].name;
        rec.options = options_of(variants[k]);
        rec.seed = static_cast<std::uint64_t>(seed);
        if (cgan) cgan->seed(static_cast<std::uint64_t>(seed) * 7919 + e.index);
        core::Rng rng = core::Rng::for_stream(static_cast<std::uint64_t>(seed), e.index);
        guided::GuidedRun run = planners[k]->plan(p.map, p.problem, stop, o.time_limit, rng);
        rec.result = std::move(run.result);
        rec.guidance_s = run.region ? run.region->guidance_s : 0.0;
        of_problem.push_back(std::move(rec));
      }
    }
    if (cars) {
      double reference = kInf;
      for (const planner::RunRecord& r : of_problem) {
        if (r.result.status == planner::PlanStatus::kSolved) {
          reference = std::min(reference, r.result.length);
        }
      }
      planner::RunRecord lattice = base;
      lattice.planner = "lattice";
      lattice.options = {{"planner", "lattice"}, {"scale", o.scale}};
      lattice.result = lattice_run(p.map, p.problem, vehicle);
      of_problem.push_back(std::move(lattice));
      for (planner::RunRecord& r : of_problem) r.reference = {reference, "best of the runs"};
    }
    for (planner::RunRecord& r : of_problem) runs[r.planner].push_back(std::move(r));
    ++done;
    bar.update(done, entries.size());
  }
  bar.finish();

  nlohmann::json j;
  j["data"] = o.data;
  j["model"] = cgan ? cgan->describe() : "";
  j["corridor_slack"] = o.model.corridor_slack;
  j["samples"] = o.model.samples;
  j["mirrored_samples"] = o.model.mirrored_samples;
  j["region_grow"] = o.model.region_grow;
  j["seeds"] = o.seeds;
  j["scale"] = o.scale;
  j["time_limit_s"] = o.time_limit;
  if (cars) {
    j["region_headings"] = std::string(core::enum_name(o.model.headings));
    j["turning_room"] = o.model.turning_room ? "on" : "off";
    j["turning_radius"] =
        o.turning_radius > 0 ? nlohmann::json(o.turning_radius) : nlohmann::json("each map's own");
  }
  j["reference"] = cars ? "the best cost any run reached on the problem" : "the exact optimum";
  std::vector<std::string> families;
  for (const auto& [f, n] : per_family) families.push_back(f);
  const std::vector<Row> rows = rows_of(runs, families, milestones);
  j["families"] = families_json(rows, milestones);
  std::vector<planner::RunRecord> records;  // docs/records.md, for scripts/report.py
  for (auto& [name, rs] : runs) records.insert(records.end(), rs.begin(), rs.end());
  planner::write_records((out / "records.jsonl").string(), records);
  write_json((out / "bench.json").string(), j);
  const std::string md = bench_table(rows, runs, families, milestones);
  core::write_file_atomic((out / "bench.md").string(), md);
  std::fputs(md.c_str(), stdout);
  spdlog::info("wrote {}/bench.json, bench.md and records.jsonl", o.out);
  return 0;
}

}  // namespace

void setup_bench_command(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* cmd =
      app.add_subcommand("bench",
                         "Table I: CGAN-RRT* vs RRT* against the exact optimum (for a car "
                         "dataset, against a reference cost)");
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
  cmd->add_option("--turning-radius", o->turning_radius,
                  "A car dataset: give every problem's car this turning radius in px (at the "
                  "dataset's scale) instead of its own; its motion, footprint and poses stay")
      ->check(cli::positive());
  cmd->add_option("--out", o->out, "Output directory")->capture_default_str();
  cmd->add_option("--planners", o->planners,
                  "Only these rows (comma-separated; default: every row the dataset has): "
                  "rrtstar, cgan-rrtstar, cgan-rrtstar-overlap, corridor-rrtstar and, on a car "
                  "dataset, corridor-se2-rrtstar, hybrid-astar, cgan-hybrid-astar, "
                  "corridor-hybrid-astar")
      ->delimiter(',');
  cmd->add_option("--region-weight", o->region_weight,
                  "cgan-, corridor-hybrid-astar: the heuristic's weight outside the region "
                  "(plan --region-weight)")
      ->capture_default_str()
      ->check(cli::number());
  cmd->add_flag("--overlap,!--no-overlap", o->overlap,
                "Also run cgan-rrtstar-overlap: the prediction on a second core while planning "
                "starts (plan --inference overlap)")
      ->capture_default_str();
  cmd->add_flag("--corridor,!--no-corridor", o->corridor,
                "Also run corridor-rrtstar: the classical corridor from exact grid distances "
                "(--corridor-slack); on a car dataset also corridor-se2-rrtstar, the "
                "heading-aware corridor")
      ->capture_default_str();
  cmd->add_flag("--cgan,!--no-cgan", o->cgan,
                "Run cgan-rrtstar (and its overlapped form); --no-cgan leaves the model out")
      ->capture_default_str();
  cmd->callback([o] {
    const int rc = with_typed_names([&] { return run_bench(*o); });
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace cganrrt::apps
