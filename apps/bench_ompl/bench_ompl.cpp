// Side-by-side benchmark: our RRT* against OMPL's RRT* (k-nearest default and r-disc), Informed
// RRT* and BIT*, on the same maps, start, goal, range and collision semantics (OMPL's motion
// validator calls our exact segment check), over several seeds. Prints medians and the ratios
// ours / OMPL r-disc. With --data, the maps are a dataset's test problems, pooled by family (the
// same problems `cganrrt bench` takes, for Table I), optionally scaled up (--scale K). With the
// region rows, OMPL's Informed RRT* and BIT* also draw from the generator's region through
// cganrrt::ompl_adaptor (the region is predicted before each run and its time is counted).
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "car_bench.hpp"
#include "cganrrt/core/enum.hpp"
#include "cganrrt/core/error.hpp"
#include "cganrrt/core/geometry.hpp"
#include "cganrrt/datagen/dataset_reader.hpp"
#include "cganrrt/datagen/families.hpp"
#include "cganrrt/datagen/problem.hpp"
#include "cganrrt/guided/cgan_source.hpp"
#include "cganrrt/guided/guided_planner.hpp"
#include "cganrrt/ompl_adaptor/ompl_adaptor.hpp"
#include "cganrrt/planner/optimum.hpp"
#include "cganrrt/planner/tree_planner.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using cganrrt::core::OccupancyGrid;
using cganrrt::core::Point2;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kRange = 6.0;
constexpr double kGoalRadius = 3.0;
constexpr double kGoalBias = 0.05;  // OMPL RRT*'s default, set on both sides

struct BenchMap {
  std::string name;
  OccupancyGrid map;
  Point2 start;
  Point2 goal;
  double optimum = kInf;
};

// Maps whose runs are pooled into one table (one map, or the problems of one family).
struct Group {
  std::string title;
  std::vector<BenchMap> maps;
};

// One run of one planner: the cost (to the exact goal) over time.
struct Run {
  double optimum = kInf;           // of the run's map, to normalise costs
  double iterations_per_s = kInf;  // over the whole run; kInf when the planner has no count
  std::vector<std::pair<double, double>> trace;  // (seconds, cost) of each new solution
  std::vector<double> trace_iterations;          // iterations at each trace entry (RRT* only)
  // OMPL solutions not measured to the goal, or measured unlike the final path (a bench bug)
  int unmatched = 0;
  double first_time() const { return trace.empty() ? kInf : trace.front().first; }
  double first_cost() const { return trace.empty() ? kInf : trace.front().second; }
  double time_within(double target) const {
    for (const auto& [t, c] : trace) {
      if (c <= target) return t;
    }
    return kInf;
  }
  double iterations_within(double target) const {
    for (std::size_t i = 0; i < trace.size() && i < trace_iterations.size(); ++i) {
      if (trace[i].second <= target) return trace_iterations[i];
    }
    return kInf;
  }
};

using cganrrt::ompl_adaptor::to_point;

// OMPL's goal state with its goal radius, remembering every tree state it accepted: OMPL's RRT*
// reports an improved solution without its last node (see the callback in run_ompl), which is then
// found among these.
class RecordingGoal : public ob::GoalState {
 public:
  using ob::GoalState::GoalState;
  bool isSatisfied(const ob::State* st, double* distance) const override {
    const bool inside = ob::GoalState::isSatisfied(st, distance);
    if (inside) accepted.push_back(to_point(st));
    return inside;
  }
  mutable std::vector<Point2> accepted;
};

// The cost to the exact goal of the solution OMPL's RRT* reports to its intermediate-solution
// callback. That path holds neither the start nor the solution's goal-region node g ("do not
// include goal state", RRTstar.cpp), and `cost` is g's exact cost; g is the accepted state at
// distance cost - cost(last) from the path's last node. NaN if no accepted state fits.
double rrt_star_cost_to_goal(const std::vector<Point2>& middle, double cost, const BenchMap& m,
                             const std::vector<Point2>& accepted) {
  cganrrt::core::Path to_last{m.start};
  to_last.insert(to_last.end(), middle.begin(), middle.end());
  const Point2 last = to_last.back();
  const double hop = cost - cganrrt::core::path_length(to_last);  // |last - g|
  double best_gap = 1e-6 * std::max(1.0, cost);
  double result = std::numeric_limits<double>::quiet_NaN();
  for (const Point2& g : accepted) {
    const double gap = std::abs(cganrrt::core::distance(last, g) - hop);
    if (gap > best_gap) continue;
    if (!m.map.segment_free(g, m.goal)) continue;
    best_gap = gap;
    result = cost + cganrrt::core::distance(g, m.goal);
  }
  return result;
}

enum class OmplPlanner {
  kRrtStarKNearest,
  kRrtStarRDisc,
  kRrtStarRDiscDiscrete,  // r-disc with OMPL's own discrete motion checks at 1 px
  kInformedRrtStar,
  kBitStar,
  kInformedRrtStarRegion,  // drawing from the CGAN region with the guidance share
  kBitStarRegion
};

bool uses_region(OmplPlanner p) {
  return p == OmplPlanner::kInformedRrtStarRegion || p == OmplPlanner::kBitStarRegion;
}

std::string name_of(OmplPlanner p) {
  switch (p) {
    case OmplPlanner::kRrtStarKNearest:
      return "OMPL RRT* (k-nearest, default)";
    case OmplPlanner::kRrtStarRDisc:
      return "OMPL RRT* (r-disc)";
    case OmplPlanner::kRrtStarRDiscDiscrete:
      return "OMPL RRT* (r-disc, OMPL's 1-px discrete motion checks)";
    case OmplPlanner::kInformedRrtStar:
      return "OMPL Informed RRT*";
    case OmplPlanner::kBitStar:
      return "OMPL BIT*";
    case OmplPlanner::kInformedRrtStarRegion:
      return "OMPL Informed RRT* + CGAN region";
    case OmplPlanner::kBitStarRegion:
      return "OMPL BIT* + CGAN region";
  }
  return "?";
}

// `region`: the shaped region of a region row (its time is added to every traced time), else null.
Run run_ompl(const BenchMap& m, OmplPlanner which, unsigned seed, double seconds,
             const cganrrt::guided::Region* region, double guidance_share) {
  ompl::RNG::setSeed(seed);
  const ob::SpaceInformationPtr si = cganrrt::ompl_adaptor::make_space_information(
      m.map, which == OmplPlanner::kRrtStarRDiscDiscrete ? 1.0 : 0.0);
  const ob::StateSpacePtr& space = si->getStateSpace();

  ob::ScopedState<> start(space);
  ob::ScopedState<> goal(space);
  start[0] = m.start.x;
  start[1] = m.start.y;
  goal[0] = m.goal.x;
  goal[1] = m.goal.y;
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->addStartState(start);
  auto recording_goal = std::make_shared<RecordingGoal>(si);
  recording_goal->setState(goal);
  recording_goal->setThreshold(kGoalRadius);
  pdef->setGoal(recording_goal);
  std::shared_ptr<ob::PathLengthOptimizationObjective> objective;
  if (region != nullptr) {
    objective = std::make_shared<cganrrt::ompl_adaptor::RegionObjective>(si, region->weight,
                                                                         guidance_share);
  } else {
    objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  }
  const double region_s = region != nullptr ? region->guidance_s : 0.0;
  // Stop once within 1% measured to the exact goal: OMPL stops on the cost of its goal-region
  // node, at most the goal radius short of that.
  objective->setCostThreshold(ob::Cost(m.optimum * 1.01 - kGoalRadius));
  pdef->setOptimizationObjective(objective);

  Run run;
  using Clock = std::chrono::steady_clock;
  Clock::time_point t0;
  og::RRTstar* rrt_star = nullptr;
  og::BITstar* bit_star = nullptr;
  pdef->setIntermediateSolutionCallback([&](const ob::Planner*,
                                            const std::vector<const ob::State*>& states,
                                            const ob::Cost& reported) {
    // Costs are measured to the exact goal point, as for our planner.
    std::vector<Point2> pts;
    for (auto it = states.rbegin(); it != states.rend(); ++it) pts.push_back(to_point(*it));
    double cost = kInf;
    if (rrt_star != nullptr) {
      // RRT* and Informed RRT*: the path without its ends, goal side first (reversed above).
      cost = rrt_star_cost_to_goal(pts, reported.value(), m, recording_goal->accepted);
      if (std::isnan(cost)) {
        ++run.unmatched;
        return;
      }
    } else {
      // BIT*: the whole path, from the goal (its exact point) to the start.
      if (pts.empty()) return;
      if (pts.front() == m.goal) std::reverse(pts.begin(), pts.end());
      cost = cganrrt::core::path_length(pts);
      if (pts.back() != m.goal) {
        if (!m.map.segment_free(pts.back(), m.goal)) return;
        cost += cganrrt::core::distance(pts.back(), m.goal);
      }
    }
    // Every reported solution is traced, even a dearer one: OMPL ranks its goal-region nodes by
    // their own cost, so a new best can be longer to the exact goal than the one before.
    const double t = std::chrono::duration<double>(Clock::now() - t0).count() + region_s;
    run.trace.emplace_back(t, cost);
    if (rrt_star != nullptr) {
      run.trace_iterations.push_back(static_cast<double>(rrt_star->numIterations()));
    } else if (bit_star != nullptr) {
      // BIT*'s samples: a batch of samples per batch, drawn in the informed set.
      run.trace_iterations.push_back(static_cast<double>(bit_star->numBatches()) *
                                     bit_star->getSamplesPerBatch());
    }
  });

  std::shared_ptr<ob::Planner> planner;
  switch (which) {
    case OmplPlanner::kRrtStarKNearest:
    case OmplPlanner::kRrtStarRDisc:
    case OmplPlanner::kRrtStarRDiscDiscrete: {
      auto p = std::make_shared<og::RRTstar>(si);
      p->setRange(kRange);
      p->setGoalBias(kGoalBias);
      p->setKNearest(which == OmplPlanner::kRrtStarKNearest);
      rrt_star = p.get();
      planner = p;
      break;
    }
    case OmplPlanner::kInformedRrtStar:
    case OmplPlanner::kInformedRrtStarRegion: {
      auto p = std::make_shared<og::InformedRRTstar>(si);
      p->setRange(kRange);
      p->setGoalBias(kGoalBias);
      rrt_star = p.get();
      planner = p;
      break;
    }
    case OmplPlanner::kBitStar:
    case OmplPlanner::kBitStarRegion: {
      auto p = std::make_shared<og::BITstar>(si);
      bit_star = p.get();
      planner = p;
      break;
    }
  }
  planner->setProblemDefinition(pdef);
  planner->setup();
  t0 = Clock::now();
  planner->solve(ob::timedPlannerTerminationCondition(seconds));
  const double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
  if (rrt_star != nullptr) run.iterations_per_s = rrt_star->numIterations() / (elapsed + region_s);
  // Self-check of the callback's measurement: the final solution path is complete (start to goal
  // or goal-region node), and its cost to the exact goal is the last traced cost.
  if (pdef->hasExactSolution() && !run.trace.empty()) {
    const auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
    std::vector<Point2> pts;
    for (unsigned i = 0; i < path->getStateCount(); ++i) pts.push_back(to_point(path->getState(i)));
    const double cost =
        cganrrt::core::path_length(pts) + cganrrt::core::distance(pts.back(), m.goal);
    if (pts.front() != m.start || std::abs(cost - run.trace.back().second) > 1e-6 * cost)
      ++run.unmatched;
  }
  return run;
}

// Our RRT* with its default sampler (uniform over the free space) and with OMPL's (uniform over
// the whole box, obstacles included: the same sampling distribution as the OMPL planners).
const std::string kOurs = "cganrrt RRT*";
const std::string kOursBox = "cganrrt RRT* (whole-box sampling, as OMPL)";

Run run_ours(const BenchMap& m, std::uint64_t seed, double seconds, bool whole_box) {
  cganrrt::planner::PlannerConfig config;
  config.step_size = kRange;
  config.goal_radius = kGoalRadius;
  cganrrt::planner::TreePlanner planner(m.map, config);
  cganrrt::planner::Guidance guidance;
  guidance.goal_bias = kGoalBias;
  guidance.whole_box = whole_box;
  const auto sampler = cganrrt::planner::make_sampler(m.map, guidance);
  cganrrt::core::Rng rng(seed);
  const auto r = planner.solve(
      {m.start, m.goal}, *sampler, rng,
      cganrrt::planner::seconds(seconds) | cganrrt::planner::cost_below(m.optimum * 1.01));
  Run run;
  run.iterations_per_s = static_cast<double>(r.iterations) / r.time_s;
  if (r.first_solution) {
    run.trace.emplace_back(r.first_solution->time_s, r.first_solution->length);
    run.trace_iterations.push_back(static_cast<double>(r.first_solution->iteration));
  }
  for (const auto& imp : r.improvements) {
    run.trace.emplace_back(imp.time_s, imp.length);
    run.trace_iterations.push_back(static_cast<double>(imp.iteration));
  }
  return run;
}

double median(std::vector<double> v) {
  if (v.empty()) return kInf;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::vector<Group> make_maps() {
  using namespace cganrrt;
  std::vector<BenchMap> maps;
  datagen::FamiliesConfig families;
  families.rectangles.count_min = families.rectangles.count_max = 20;
  families.maze.cells = 8;
  families.maze.wall = 4;
  families.maze.extra_openings = 0.0;
  {
    core::Rng rng(2024);
    BenchMap m{"rectangles (20 random)",
               datagen::generate_map(datagen::Family::kRectangles, families, 256, rng),
               {},
               {}};
    datagen::ProblemConfig pc;
    pc.min_distance = 200;
    const auto problem = datagen::sample_problem(m.map, pc, rng);
    CGANRRT_CHECK(problem.has_value(), "no problem on the rectangles map");
    m.start = problem->problem.start;
    m.goal = problem->problem.goal;
    maps.push_back(std::move(m));
  }
  {
    BenchMap m{"narrow gap (8 px)", OccupancyGrid(256, 256), {20.5, 128.5}, {235.5, 128.5}};
    m.map.fill_rect(124, 0, 132, 256, true);
    m.map.fill_rect(124, 180, 132, 188, false);
    m.map.update_clearance();
    maps.push_back(std::move(m));
  }
  {
    core::Rng rng(7);
    BenchMap m{"maze (8x8, 28 px corridors)",
               datagen::generate_map(datagen::Family::kMaze, families, 256, rng),
               {16.5, 16.5},
               {239.5, 239.5}};
    maps.push_back(std::move(m));
  }
  std::vector<Group> groups;
  for (auto& m : maps) {
    const auto opt = planner::shortest_path(m.map, m.start, m.goal);
    CGANRRT_CHECK(opt.exists, "benchmark map " << m.name << " has no path");
    m.optimum = opt.length;
    char title[160];
    std::snprintf(title, sizeof title, "%s: start (%.1f, %.1f), goal (%.1f, %.1f), optimum %.2f px",
                  m.name.c_str(), m.start.x, m.start.y, m.goal.x, m.goal.y, m.optimum);
    groups.push_back({title, {}});
    groups.back().maps.push_back(std::move(m));
  }
  return groups;
}

// The first `problems` problems of each family in the given splits, in index order.
std::vector<Group> dataset_groups(const std::string& dir, const std::vector<std::string>& splits,
                                  int problems, double scale) {
  using namespace cganrrt;
  std::map<std::string, Group> by_family;
  for (const auto& e : datagen::read_dataset(dir, splits, 0)) {
    Group& g = by_family[e.family];
    if (static_cast<int>(g.maps.size()) >= problems) continue;
    const datagen::DatasetSample s = datagen::load_sample(e);
    datagen::ScaledProblem p = datagen::scale_problem(s.map, e.problem, e.optimal_length, scale);
    g.maps.push_back(
        {e.family, std::move(p.map), p.problem.start, p.problem.goal, p.optimal_length});
  }
  std::vector<Group> groups;
  for (auto& [family, g] : by_family) {
    g.title = family + ": " + std::to_string(g.maps.size()) + " problems of " + dir;
    if (scale != 1.0) {
      g.title += " scaled x" + std::to_string(static_cast<int>(scale)) + " (" +
                 std::to_string(g.maps.front().map.width()) + " px)";
    }
    groups.push_back(std::move(g));
  }
  return groups;
}

std::string fmt_ms(double s) {
  if (!std::isfinite(s)) return "not reached";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f ms", s * 1e3);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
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
  app.add_option("--json", car.json, "Cars: write every run's record and the table as JSON");
  CLI11_PARSE(app, argc, argv);
  if (vehicle != "holonomic") {
    try {
      car.vehicle = *cganrrt::core::parse_enum<cganrrt::planner::VehicleKind>(vehicle);
      car.seeds = seeds;
      car.seconds = seconds;
      car.problems = problems;
      car.planners = only_planners;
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

  try {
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
    std::printf(
        "# cganrrt RRT* vs OMPL 1.5, range %.0f, goal radius %.0f, goal bias %.2f (both "
        "sides; BIT* has none), %d seeds, %.1f s limit\n",
        kRange, kGoalRadius, kGoalBias, seeds, seconds);
    std::printf(
        "OMPL planners use our exact segment check as their motion validator unless the\n"
        "row says otherwise; every run stops early once within 1%% of the optimum.\n");
    std::printf("Medians over seeds; 'not reached' when fewer than half the runs got there.\n");
    std::printf(
        "Iterations/s are counted up to within 5%% (over the whole run when never), so that\n"
        "every planner is timed over trees of similar size.\n");
    std::printf("The planners take turns on every map and seed (ours, then each OMPL planner).\n");
    std::printf("Times to within 5%% / 1%% of the exact optimum; costs to the exact goal point.\n");
    for (const auto& group : groups) {
      if (!selected(group.title, only_maps)) continue;
      std::printf("\n## %s\n\n", group.title.c_str());
      std::printf(
          "| planner | iterations/s to 5%% | first solution | first cost / opt | to 5%% | to 1%% | "
          "iterations to 5%% |\n");
      std::printf("|---|---|---|---|---|---|---|\n");
      struct Summary {
        double ips, t5, t1, i1;  // medians: iterations/s, times to 5% and 1%, samples to 1%
      };
      std::map<std::string, Summary> summary;
      const auto report = [&](const std::string& name, const std::vector<Run>& runs) {
        std::vector<double> ips, first_t, first_c, t5, t1, i5, i1;
        for (const auto& r : runs) {
          // The rate over the same work for every planner: up to within 5% (the whole run when
          // never), since an iteration gets dearer as the tree grows.
          const double i = r.iterations_within(r.optimum * 1.05);
          const double t = r.time_within(r.optimum * 1.05);
          ips.push_back(std::isfinite(i) && std::isfinite(r.iterations_per_s) && t > 0
                            ? i / t
                            : r.iterations_per_s);
          first_t.push_back(r.first_time());
          first_c.push_back(r.first_cost() / r.optimum);
          t5.push_back(r.time_within(r.optimum * 1.05));
          t1.push_back(r.time_within(r.optimum * 1.01));
          i5.push_back(r.iterations_within(r.optimum * 1.05));
          i1.push_back(r.iterations_within(r.optimum * 1.01));
        }
        const double med_ips = median(ips);
        char ips_text[32] = "n/a";
        if (std::isfinite(med_ips))
          std::snprintf(ips_text, sizeof ips_text, "%.0f k", med_ips / 1e3);
        const double med_i5 = median(i5);
        char i5_text[32] = "n/a";
        if (std::isfinite(med_i5)) std::snprintf(i5_text, sizeof i5_text, "%.0f", med_i5);
        std::printf("| %s | %s | %s | %.3f | %s | %s | %s |\n", name.c_str(), ips_text,
                    fmt_ms(median(first_t)).c_str(), median(first_c), fmt_ms(median(t5)).c_str(),
                    fmt_ms(median(t1)).c_str(), i5_text);
        summary[name] = {med_ips, median(t5), median(t1), median(i1)};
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
            runs[k].back().optimum = m.optimum;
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
        std::printf("\n%s / %s: iterations/s %.1fx, time to 5%% %s", ours.c_str(), theirs.c_str(),
                    us.ips / them.ips, t5_text);
      };
      // A region row against its plain row: samples and time (inference included) to 1%.
      const auto region_ratio = [&](OmplPlanner guided, OmplPlanner plain) {
        if (summary.count(name_of(guided)) == 0 || summary.count(name_of(plain)) == 0) return;
        const Summary& g = summary[name_of(guided)];
        const Summary& p = summary[name_of(plain)];
        const auto times = [](double a, double b) {
          if (!std::isfinite(a) || !std::isfinite(b))
            return std::string("n/a (not reached by both)");
          char text[32];
          std::snprintf(text, sizeof text, "%.2fx", a / b);
          return std::string(text);
        };
        std::printf("\n%s / %s: samples to 1%% %s, time to 1%% %s (inference included)",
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
      std::printf("\n");
    }
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  return 0;
}
