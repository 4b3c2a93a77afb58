// cganrrt-bench-exact: the exact any-angle optimum (planner::shortest_path, the mesh search behind
// `plan --planner exact`) on MovingAI benchmark maps and their scenarios, timed beside the
// visibility graph's A* (planner::visibility_graph_path) on the same problems.
//   cganrrt-bench-exact [--scenarios N] [--baseline N] [--baseline-seconds S] MAP.map...
// Each MAP.map is read with its MAP.map.scen; N scenarios are taken evenly over the file (its
// buckets run from short to the longest problems). Start and goal are the scenario's cells'
// centres. Every answer is checked: a path exists, the exact segment test passes it, and its length
// lies between the straight line and the scenario's 8-connected optimum. The baseline runs on the
// last (longest) --baseline of those problems per map, within --baseline-seconds each, and its
// lengths must equal the mesh's. Exits 1 when any answer fails a check. --records FILE writes
// every answer as a run record (docs/records.md), measured against the mesh's exact optimum.
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cganrrt/core/error.hpp"
#include "cganrrt/core/map_io.hpp"
#include "cganrrt/core/stats.hpp"
#include "cganrrt/planner/optimum.hpp"
#include "cganrrt/planner/run_record.hpp"

namespace {
using namespace cganrrt;

struct Scenario {
  core::Point2 start;
  core::Point2 goal;
  double octile = 0.0;
};

std::vector<Scenario> read_scenarios(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw core::InputError(file + ": cannot open the scenario file");
  std::vector<Scenario> out;
  std::string line;
  std::getline(in, line);  // "version 1"
  while (std::getline(in, line)) {
    std::istringstream f(line);
    int bucket = 0;
    std::string name;
    int w = 0;
    int h = 0;
    int sx = 0;
    int sy = 0;
    int gx = 0;
    int gy = 0;
    double octile = 0.0;
    if (!(f >> bucket >> name >> w >> h >> sx >> sy >> gx >> gy >> octile)) continue;
    out.push_back({{sx + 0.5, sy + 0.5}, {gx + 0.5, gy + 0.5}, octile});
  }
  if (out.empty()) throw core::InputError(file + ": no scenarios");
  return out;
}

template <class F>
double time_ms(F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// One answer as a run record: solved with its one path at `ms`, or stopped by its budget.
planner::RunRecord answer(const std::string& map, std::size_t index, const Scenario& s,
                          const std::string& planner, const planner::OptimalPath& p, double ms,
                          double optimum, const planner::Machine& machine) {
  planner::RunRecord r;
  r.command = "bench-exact";
  r.problem = {map, "", static_cast<std::int64_t>(index), {s.start, s.goal}, planner::Vehicle{}};
  r.planner = planner;
  r.machine = machine;
  r.result.time_s = ms / 1e3;
  const bool solved = p.exists && !p.over_budget;  // over budget: a path exists, its length not
  r.result.status = solved ? planner::PlanStatus::kSolved : planner::PlanStatus::kTimeout;
  if (solved) {
    planner::Milestone m;
    m.time_s = r.result.time_s;
    m.length = p.length;
    r.result.first_solution = m;
    r.result.length = p.length;
  }
  r.reference = {optimum, "exact optimum"};
  return r;
}

std::string base_name(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "The exact any-angle optimum on MovingAI maps: the mesh search against the "
      "visibility graph"};
  std::vector<std::string> maps;
  int scenarios = 50;
  int baseline = 2;
  double baseline_seconds = 10.0;
  app.add_option("maps", maps, "MovingAI .map files (each beside its .map.scen)")->required();
  app.add_option("--scenarios", scenarios, "Scenarios per map, evenly over its file")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--baseline", baseline,
                 "Of those, how many of the longest the visibility graph also solves")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--baseline-seconds", baseline_seconds,
                 "The visibility graph's budget per problem")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  std::string records_file;
  app.add_option("--records", records_file,
                 "Write every answer as a line of JSON Lines (docs/records.md), what "
                 "scripts/report.py renders");
  CLI11_PARSE(app, argc, argv);
  try {
    const planner::Machine machine = planner::Machine::now();
    std::vector<planner::RunRecord> records;
    std::printf(
        "| map | size | corners | problems | mesh median ms | mesh max ms | visibility graph "
        "median ms (solved / run) | speed-up (median of ratios) | max length difference |\n"
        "|---|---|---|---|---|---|---|---|---|\n");
    std::vector<double> all;
    int failures = 0;
    for (const std::string& file : maps) {
      const core::OccupancyGrid map = core::load_movingai_map(file);
      const std::vector<Scenario> scen = read_scenarios(file + ".scen");
      const int n = std::min<int>(scenarios, static_cast<int>(scen.size()));
      std::vector<double> mesh_ms;
      std::vector<double> graph_ms;
      std::vector<double> ratios;
      std::size_t corners = 0;
      double worst_diff = 0.0;
      int graph_run = 0;
      for (int i = 0; i < n; ++i) {
        const std::size_t index = static_cast<std::size_t>(
            (static_cast<long long>(i) * static_cast<long long>(scen.size() - 1)) /
            std::max(1, n - 1));
        const Scenario& s = scen[index];
        planner::OptimalPath p;
        const double ms = time_ms([&] { p = planner::shortest_path(map, s.start, s.goal); });
        records.push_back(answer(file, index, s, "exact (mesh)", p, ms, p.length, machine));
        corners = p.corners;
        mesh_ms.push_back(ms);
        all.push_back(ms);
        const bool ok = p.exists && map.path_free(p.path) &&
                        p.length >= core::distance(s.start, s.goal) - 1e-9 &&
                        p.length <= s.octile * (1 + 1e-5) + 1e-4;  // the file rounds to 5 decimals
        if (!ok) {
          ++failures;
          spdlog::error("{}: scenario {} ({},{}) to ({},{}): length {} against the 8-connected {}",
                        file, i, s.start.x, s.start.y, s.goal.x, s.goal.y, p.length, s.octile);
        }
        if (i >= n - baseline) {
          ++graph_run;
          planner::OptimumBudget budget;
          budget.seconds = baseline_seconds;
          planner::OptimalPath q;
          const double qms =
              time_ms([&] { q = planner::visibility_graph_path(map, s.start, s.goal, budget); });
          records.push_back(answer(file, index, s, "visibility graph", q, qms, p.length, machine));
          if (!q.over_budget && q.exists) {
            graph_ms.push_back(qms);
            ratios.push_back(qms / ms);
            worst_diff = std::max(worst_diff, std::abs(q.length - p.length));
            if (std::abs(q.length - p.length) > 1e-9 * std::max(1.0, p.length)) {
              ++failures;
              spdlog::error(
                  "{}: scenario {}: the visibility graph's length {} is not the mesh's {}", file, i,
                  q.length, p.length);
            }
          }
        }
      }
      char graph[96];
      if (graph_ms.empty()) {
        std::snprintf(graph, sizeof graph, "- (0 / %d within %g s) | - ", graph_run,
                      baseline_seconds);
      } else {
        std::snprintf(graph, sizeof graph, "%.1f (%zu / %d) | %.0fx ", core::median(graph_ms),
                      graph_ms.size(), graph_run, core::median(ratios));
      }
      char row[512];
      std::snprintf(row, sizeof row, "| %s | %dx%d | %zu | %d | %.2f | %.1f | %s| %.1e |\n",
                    base_name(file).c_str(), map.width(), map.height(), corners, n,
                    core::median(mesh_ms), *std::max_element(mesh_ms.begin(), mesh_ms.end()), graph,
                    worst_diff);
      std::fputs(row, stdout);
      std::fflush(stdout);
    }
    const double med = core::median(all);
    const double max = *std::max_element(all.begin(), all.end());
    std::printf(
        "\nOver all %zu problems: median %.2f ms, max %.1f ms; %d answer(s) failed the "
        "checks.\n",
        all.size(), med, max, failures);
    if (!records_file.empty()) {
      planner::write_records(records_file, records);
      spdlog::info("wrote {} ({} answers)", records_file, records.size());
    }
    return failures == 0 ? 0 : 1;
  } catch (const core::InputError& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
}
