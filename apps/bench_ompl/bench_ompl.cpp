// Side-by-side benchmark: our RRT* against OMPL's RRT* (k-nearest default and r-disc), Informed
// RRT* and BIT*, on the same maps, start, goal, range and collision semantics (OMPL's motion
// validator calls our exact segment check), over several seeds. Prints medians and the ratios
// ours / OMPL r-disc. With --data, the maps are a dataset's test problems, pooled by family (the
// same problems `cganrrt bench` takes, for Table I), optionally scaled up (--scale K). With the
// region rows, OMPL's Informed RRT* and BIT* also draw from the generator's region through
// cganrrt::ompl_adaptor (the region is predicted before each run and its time is counted).
#include <ompl/util/Console.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "bench_maps.hpp"
#include "car_bench.hpp"
#include "cganrrt/core/enum.hpp"
#include "cganrrt/core/files.hpp"
#include "cganrrt/guided/cgan_source.hpp"
#include "cganrrt/guided/guided_planner.hpp"
#include "cganrrt/planner/run_record.hpp"
#include "ompl_runs.hpp"

using namespace cganrrt::bench;

namespace {

std::string fmt_ms(double s) {
  if (!std::isfinite(s)) return "not reached";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f ms", s * 1e3);
  return buf;
}

// Prints to stdout and keeps the text: the JSON records carry the printed table too.
class Printer {
 public:
  __attribute__((format(printf, 2, 3))) void operator()(const char* format, ...) {
    char buf[1024];
    va_list args;
    va_start(args, format);
    std::vsnprintf(buf, sizeof buf, format, args);
    va_end(args);
    std::fputs(buf, stdout);
    text_ += buf;
  }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

}  // namespace

int main(int argc, char** argv) {
  // Progress to stderr: stdout is the tables (scripts redirect it into results/*.md).
  spdlog::set_default_logger(spdlog::stderr_color_mt("cganrrt-bench-ompl"));
  CLI::App app{"Our RRT* against OMPL's planners, side by side"};
  int seeds = 10;
  double seconds = 1.0;
  app.add_option("--seeds", seeds, "Seeds per map and planner")->check(CLI::PositiveNumber);
  app.add_option("--seconds", seconds, "Time limit per run (runs stop early within 1%)")
      ->check(CLI::PositiveNumber);
  bool ours_only = false;
  app.add_flag("--ours-only", ours_only, "Run only our planner (for profiling)");
  std::string data;
  std::vector<std::string> splits{"test_seen", "test_unseen"};
  int problems = 20;
  app.add_option("--data", data, "A dataset: benchmark its test problems, pooled by family");
  app.add_option("--splits", splits, "Splits to take problems from (with --data)")->delimiter(',');
  app.add_option("--problems", problems, "Problems per family (with --data)")
      ->check(CLI::PositiveNumber);
  double scale = 1.0;
  app.add_option("--scale", scale,
                 "With --data: replicate each map's pixels K times (start, goal and optimum "
                 "scaled and recomputed), e.g. 4 for 1024x1024 maps")
      ->check(CLI::Range(1, 32));
  std::string model;
  double guidance_share = 0.5;
  app.add_option("--model", model, "gen.pt of the region rows (default: the bundled model)");
  app.add_option("--guidance-share", guidance_share,
                 "Share of the region rows' samples drawn from the region")
      ->check(CLI::Range(0.0, 1.0));
  std::vector<std::string> only_maps;
  std::vector<std::string> only_planners;
  app.add_option("--maps", only_maps, "Only maps whose title contains one of these texts")
      ->delimiter(',');
  app.add_option("--planners", only_planners,
                 "Only planners whose name contains one of these texts (e.g. 'whole-box,r-disc)')")
      ->delimiter(',');
  // Cars: Table I in SE(2) (car_bench.hpp).
  std::string vehicle = "holonomic";
  cganrrt::bench::CarBenchOptions car;
  app.add_option("--vehicle", vehicle,
                 "holonomic (the point robot, the maps above) or a car, dubins or reeds-shepp: "
                 "Table I for cars on generated maps of the paper preset's five families")
      ->check(CLI::IsMember({"holonomic", "dubins", "reeds-shepp"}));
  app.add_option("--turning-radii", car.turning_radii, "Cars: the turning radii (px)")
      ->delimiter(',');
  app.add_option("--robot-radius", car.robot_radius, "Cars: the disc footprint's radius (px)");
  app.add_option("--reference-seconds", car.reference_seconds,
                 "Cars: the long run that sets each problem's reference cost");
  app.add_option("--problem-seed", car.seed, "Cars: the seed of the maps and problems");
  app.add_option("--heuristic-weight", car.search.heuristic_weight,
                 "Cars: the hybrid-astar rows' heuristic weight")
      ->check(CLI::Range(0.0, 100.0));
  app.add_option("--json", car.json,
                 "Write every run's record and the settings as one JSON report (--records "
                 "writes the same runs as run records)");
  app.add_option("--records", car.records,
                 "Write every run as a line of JSON Lines (docs/records.md), what "
                 "scripts/report.py renders");
  CLI11_PARSE(app, argc, argv);
  if (vehicle != "holonomic") {
    try {
      car.vehicle = *cganrrt::core::parse_enum<cganrrt::planner::VehicleKind>(vehicle);
      car.seeds = seeds;
      car.seconds = seconds;
      car.problems = problems;
      car.planners = only_planners;
      car.model = model;
      car.guidance_share = guidance_share;
      return cganrrt::bench::run_car_bench(car);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "error: %s\n", e.what());
      return 1;
    }
  }
  const auto selected = [](const std::string& name, const std::vector<std::string>& texts) {
    return texts.empty() || std::any_of(texts.begin(), texts.end(), [&](const std::string& t) {
             return name.find(t) != std::string::npos;
           });
  };
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);

  nlohmann::json records = nlohmann::json::array();
  std::vector<cganrrt::planner::RunRecord> runs_out;  // --records
  const cganrrt::planner::Machine machine = cganrrt::planner::Machine::now();
  Printer say;
  try {
    if (!car.json.empty()) cganrrt::core::check_writable(car.json);
    if (!car.records.empty()) cganrrt::core::check_writable(car.records);
    const std::vector<Group> groups =
        data.empty() ? make_maps() : dataset_groups(data, splits, problems, scale);
    // The region rows' source: the generator, its region shaped as CGAN-RRT* shapes it.
    std::unique_ptr<cganrrt::guided::CganSource> cgan;
    std::unique_ptr<cganrrt::guided::GuidedPlanner> shaper;
    const bool region_rows =
        !ours_only && (selected(name_of(OmplPlanner::kBitStarRegion), only_planners) ||
                       selected(name_of(OmplPlanner::kInformedRrtStarRegion), only_planners));
    if (region_rows) {
      cganrrt::guided::CganOptions options;
      options.model = model;
      cgan = std::make_unique<cganrrt::guided::CganSource>(options);
      shaper = std::make_unique<cganrrt::guided::GuidedPlanner>(
          cganrrt::guided::guided_config(cganrrt::guided::PlannerKind::kCganRrtStar), cgan.get());
    }
    const auto region_for = [&](const BenchMap& m, int seed) {
      cgan->seed(static_cast<std::uint64_t>(seed));
      return shaper->region(m.map, {m.start, m.goal});
    };
    // LibTorch sets itself up on the first prediction (~100 ms): not in a timed run.
    if (region_rows && !groups.empty() && !groups.front().maps.empty()) {
      region_for(groups.front().maps.front(), 0);
    }
    say("# cganrrt RRT* vs OMPL 1.5, range %.0f, goal radius %.0f, goal bias %.2f (both "
        "sides; BIT* has none), %d seeds, %.1f s limit\n",
        kRange, kGoalRadius, kGoalBias, seeds, seconds);
    say("OMPL planners use our exact segment check as their motion validator unless the\n"
        "row says otherwise; every run stops early once within 1%% of the optimum.\n");
    say("Medians over seeds; 'not reached' when fewer than half the runs got there.\n");
    say("Iterations/s are counted up to within 5%% (over the whole run when never), so that\n"
        "every planner is timed over trees of similar size.\n");
    say("The planners take turns on every map and seed (ours, then each OMPL planner).\n");
    say("Times to within 5%% / 1%% of the exact optimum; costs to the exact goal point.\n");
    for (const auto& group : groups) {
      if (!selected(group.title, only_maps)) continue;
      say("\n## %s\n\n", group.title.c_str());
      say("| planner | iterations/s to 5%% | first solution | first cost / opt | to 5%% | to 1%% | "
          "iterations to 5%% |\n");
      say("|---|---|---|---|---|---|---|\n");
      struct Summary {
        double ips, t5, t1, i1;  // medians: iterations/s, times to 5% and 1%, samples to 1%
      };
      std::map<std::string, Summary> summary;
      const auto report = [&](const std::string& name, const std::vector<Run>& runs) {
        std::vector<double> ips, first_t, first_c, t5, t1, i5, i1;
        for (const auto& r : runs) {
          // The rate over the same work for every planner: up to within 5% (the whole run when
          // never), since an iteration gets dearer as the tree grows.
          const auto w5 = r.within(1.05);
          const auto w1 = r.within(1.01);
          const double i = w5 ? w5->count : kInf;
          const double t = w5 ? w5->time_s : kInf;
          ips.push_back(std::isfinite(i) && std::isfinite(r.iterations_per_s) && t > 0
                            ? i / t
                            : r.iterations_per_s);
          first_t.push_back(r.first_time());
          first_c.push_back(r.first_cost() / r.optimum);
          t5.push_back(t);
          t1.push_back(w1 ? w1->time_s : kInf);
          i5.push_back(i);
          i1.push_back(w1 ? w1->count : kInf);
        }
        const double med_ips = cganrrt::core::median(ips);
        char ips_text[32] = "n/a";
        if (std::isfinite(med_ips))
          std::snprintf(ips_text, sizeof ips_text, "%.0f k", med_ips / 1e3);
        const double med_i5 = cganrrt::core::median(i5);
        char i5_text[32] = "n/a";
        if (std::isfinite(med_i5)) std::snprintf(i5_text, sizeof i5_text, "%.0f", med_i5);
        say("| %s | %s | %s | %.3f | %s | %s | %s |\n", name.c_str(), ips_text,
            fmt_ms(cganrrt::core::median(first_t)).c_str(), cganrrt::core::median(first_c),
            fmt_ms(cganrrt::core::median(t5)).c_str(), fmt_ms(cganrrt::core::median(t1)).c_str(),
            i5_text);
        summary[name] = {med_ips, cganrrt::core::median(t5), cganrrt::core::median(t1),
                         cganrrt::core::median(i1)};
        int unmatched = 0;
        for (const auto& r : runs) unmatched += r.unmatched;
        if (unmatched > 0) {
          spdlog::warn("{}: {} solutions could not be measured to the goal (see run_ompl)", name,
                       unmatched);
        }
      };
      // The planners take turns on every map and seed, so that a slower or faster spell of the
      // machine falls on all of them alike instead of on one planner's block of runs.
      std::vector<std::pair<std::string, std::function<Run(const BenchMap&, int)>>> planners{
          {kOurs,
           [&](const BenchMap& m, int s) {
             return run_ours(m, static_cast<std::uint64_t>(s), seconds, false);
           }},
          {kOursBox, [&](const BenchMap& m, int s) {
             return run_ours(m, static_cast<std::uint64_t>(s), seconds, true);
           }}};
      if (!ours_only) {
        for (OmplPlanner p : {OmplPlanner::kRrtStarKNearest, OmplPlanner::kRrtStarRDisc,
                              OmplPlanner::kRrtStarRDiscDiscrete, OmplPlanner::kInformedRrtStar,
                              OmplPlanner::kInformedRrtStarRegion, OmplPlanner::kBitStar,
                              OmplPlanner::kBitStarRegion}) {
          planners.emplace_back(name_of(p), [&, p](const BenchMap& m, int s) {
            if (!uses_region(p)) {
              return run_ompl(m, p, static_cast<unsigned>(s), seconds, nullptr, 0.0);
            }
            const cganrrt::guided::Region region = region_for(m, s);
            return run_ompl(m, p, static_cast<unsigned>(s), seconds, &region, guidance_share);
          });
        }
      }
      planners.erase(
          std::remove_if(planners.begin(), planners.end(),
                         [&](const auto& p) { return !selected(p.first, only_planners); }),
          planners.end());
      std::vector<std::vector<Run>> runs(planners.size());
      for (const auto& m : group.maps) {
        for (int s = 1; s <= seeds; ++s) {
          for (std::size_t k = 0; k < planners.size(); ++k) {
            runs[k].push_back(planners[k].second(m, s));
            Run& run = runs[k].back();
            run.optimum = m.optimum;
            // The record of the run: enough to redo every figure of the table from it.
            nlohmann::json trace = nlohmann::json::array();
            for (const cganrrt::core::TracePoint& p : run.trace) {
              nlohmann::json point = {p.time_s, p.cost};
              if (!std::isnan(p.count)) point.push_back(p.count);
              trace.push_back(std::move(point));
            }
            records.push_back({{"group", group.title},
                               {"map", m.name},
                               {"planner", planners[k].first},
                               {"seed", s},
                               {"optimum", m.optimum},
                               {"iterations_per_s", std::isfinite(run.iterations_per_s)
                                                        ? nlohmann::json(run.iterations_per_s)
                                                        : nlohmann::json()},
                               {"unmatched", run.unmatched},
                               {"trace", std::move(trace)}});
            cganrrt::planner::RunRecord rec;
            rec.command = "bench-ompl";
            rec.problem.map = m.name;
            rec.problem.family = group.title.substr(0, group.title.find(':'));
            rec.problem.problem = {m.start, m.goal};
            rec.planner = planners[k].first;
            rec.options = {{"seconds", seconds},
                           {"range", kRange},
                           {"goal_radius", kGoalRadius},
                           {"goal_bias", kGoalBias},
                           {"stop", "within 1% of the optimum"}};
            rec.seed = static_cast<std::uint64_t>(s);
            rec.machine = machine;
            const auto stopped = run.within(1.01);
            rec.result = cganrrt::planner::result_of_trace(
                run.trace, cganrrt::planner::TraceCount::kIterations,
                stopped ? stopped->time_s : seconds);
            rec.result.iterations = run.iterations;
            rec.reference = {m.optimum, "exact optimum"};
            runs_out.push_back(std::move(rec));
          }
        }
      }
      for (std::size_t k = 0; k < planners.size(); ++k) report(planners[k].first, runs[k]);
      if (ours_only) continue;
      // Like for like first: our RRT* sampling the whole box as OMPL does; then our default
      // (free-space sampling) against OMPL's r-disc RRT*.
      const auto ratio = [&](const std::string& ours, const std::string& theirs) {
        if (summary.count(ours) == 0 || summary.count(theirs) == 0) return;
        const auto& us = summary[ours];
        const auto& them = summary[theirs];
        const double speed = them.t5 / us.t5;
        char t5_text[48] = "n/a (not reached by both)";
        if (std::isfinite(speed)) std::snprintf(t5_text, sizeof t5_text, "%.1fx faster", speed);
        say("\n%s / %s: iterations/s %.1fx, time to 5%% %s", ours.c_str(), theirs.c_str(),
            us.ips / them.ips, t5_text);
      };
      // A region row against its plain row: samples and time (inference included) to 1%.
      const auto region_ratio = [&](OmplPlanner guided, OmplPlanner plain) {
        if (summary.count(name_of(guided)) == 0 || summary.count(name_of(plain)) == 0) return;
        const Summary& g = summary[name_of(guided)];
        const Summary& p = summary[name_of(plain)];
        const auto times = [](double a, double b) {
          if (!std::isfinite(a) || !std::isfinite(b) || !(b > 0))
            return std::string("n/a (not reached by both)");
          char text[32];
          std::snprintf(text, sizeof text, "%.2fx", a / b);
          return std::string(text);
        };
        say("\n%s / %s: samples to 1%% %s, time to 1%% %s (inference included)",
            name_of(guided).c_str(), name_of(plain).c_str(), times(g.i1, p.i1).c_str(),
            times(g.t1, p.t1).c_str());
      };
      region_ratio(OmplPlanner::kBitStarRegion, OmplPlanner::kBitStar);
      region_ratio(OmplPlanner::kInformedRrtStarRegion, OmplPlanner::kInformedRrtStar);
      for (OmplPlanner p : {OmplPlanner::kRrtStarRDisc, OmplPlanner::kRrtStarRDiscDiscrete,
                            OmplPlanner::kRrtStarKNearest}) {
        ratio(kOursBox, name_of(p));
      }
      ratio(kOurs, name_of(OmplPlanner::kRrtStarRDisc));
      say("\n");
    }
    if (!car.json.empty()) {
      const nlohmann::json out = {
          {"vehicle", "holonomic"},
          {"seeds", seeds},
          {"seconds", seconds},
          {"range", kRange},
          {"goal_radius", kGoalRadius},
          {"goal_bias", kGoalBias},
          {"stop", "within 1% of the optimum"},
          {"trace", "per run: [seconds, cost to the exact goal, iterations] of each solution"},
          {"runs", records}};
      cganrrt::core::write_file_atomic(car.json, out.dump(1) + "\n");
      spdlog::info("wrote {} ({} runs)", car.json, records.size());
    }
    if (!car.records.empty()) {
      cganrrt::planner::write_records(car.records, runs_out);
      spdlog::info("wrote {} ({} runs)", car.records, runs_out.size());
    }
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  return 0;
}
