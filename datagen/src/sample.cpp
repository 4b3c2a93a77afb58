// One sample from the config and its index alone: a map, a start and goal (poses for a car),
// the ground truth (RRT runs, a car's lattice corridor, or both), and the pictures.
#include <cmath>
#include <optional>

#include "cganrrt/core/enum.hpp"
#include "cganrrt/core/error.hpp"
#include "cganrrt/core/heading_bins.hpp"
#include "cganrrt/core/render.hpp"
#include "cganrrt/datagen/dataset.hpp"
#include "cganrrt/planner/lattice.hpp"
#include "cganrrt/planner/sampler.hpp"
#include "cganrrt/planner/tree_planner.hpp"
#include "dataset_internal.hpp"
#include "dataset_robot.hpp"

namespace cganrrt::datagen {

using detail::Clock;
using detail::dataset_robot;
using detail::DatasetRobot;
using detail::since;
using detail::split_config;

namespace {

constexpr int kMaxMapAttempts = 100;

Family family_named(const std::string& name) {
  const auto f = core::parse_enum<Family>(name);
  CGANRRT_CHECK(f.has_value(), "unknown family '" << name << "'");
  return *f;
}

// The ground truth of one problem: the paths of the RRT runs that connected (for a car, at 1 px
// of arc), their lengths, and how many runs were made; with a lattice or union truth, the lattice
// corridor's pixels (`cells`, 1 inside) and their heading bins (`headings`, when asked for).
// Empty (no paths, no cells) when the problem must be redrawn.
struct Truth {
  std::vector<core::Path> paths;
  std::vector<double> lengths;
  std::size_t runs = 0;
  core::Grid<float> cells;
  core::Grid<std::uint8_t> headings;
  bool empty() const { return paths.empty() && cells.size() == 0; }
};

// A car's truth from the car lattice: its corridor at `slack`, with its headings as
// core::heading_bits when `headings`; empty where the lattice finds no path from the start pose to
// the goal pose.
void add_lattice_truth(Truth& truth, const core::OccupancyGrid& map,
                       const planner::Problem& problem, const planner::Vehicle& vehicle,
                       double slack, bool headings) {
  const planner::CarLattice lattice(map, vehicle);
  planner::LatticeCorridor c = lattice.corridor(problem.start, problem.goal, slack);
  if (!std::isfinite(c.best_cost)) return;
  if (headings) {
    truth.headings = core::heading_bits(map.width(), map.height(), c.headings, c.histogram);
  }
  truth.cells = std::move(c.weight);
}

// A problem whose robot gives up on it (DatasetRobot::gives_up) gets no paths: the caller draws
// it again.
Truth truth_paths(const core::OccupancyGrid& map, const planner::Problem& problem,
                  const planner::Vehicle& vehicle, const DatasetRobot& robot,
                  const GroundTruthConfig& config, std::uint64_t seed) {
  planner::PlannerConfig pc;
  pc.connection = planner::Connection::kRrt;
  pc.step_size = config.step_size;
  pc.goal_radius = config.goal_radius;
  planner::Guidance uniform;
  uniform.goal_bias = config.goal_bias;
  const std::shared_ptr<planner::Sampler> sampler = planner::make_sampler(map, uniform);
  const planner::Termination stop =
      planner::first_solution() |
      planner::iterations(static_cast<std::size_t>(config.max_iterations));
  Truth truth;
  planner::TreePlanner rrt(map, vehicle, pc);
  for (int r = 0; r < config.rrt_runs; ++r, ++truth.runs) {
    if (robot.gives_up(r, !truth.paths.empty())) break;
    core::Rng run_rng = core::Rng::for_stream(seed, static_cast<std::uint64_t>(r) + 1);
    planner::PlanResult result = rrt.solve(problem, *sampler, run_rng, stop);
    if (result.status != planner::PlanStatus::kSolved) continue;
    truth.lengths.push_back(result.length);
    truth.paths.push_back(robot.truth_path(rrt, result));
  }
  return truth;
}

}  // namespace

Sample make_sample(const DatagenConfig& config, std::size_t index, StageTimes* times) {
  auto t = Clock::now();
  Sample s;
  s.index = index;
  const SplitSlot slot = split_of(config, index);
  s.split = slot.split;
  const SplitConfig& split = split_config(config.splits, slot.split);
  s.family = family_named(split.families[slot.offset % split.families.size()]);
  s.seed = core::Rng::for_stream(config.seed, index)();

  const DatasetRobot& robot = dataset_robot(config.vehicle);
  core::Rng rng(s.seed);
  core::OccupancyGrid map;
  std::optional<SampledProblem> problem;
  Truth truth;
  for (s.map_attempts = 1; s.map_attempts <= kMaxMapAttempts; ++s.map_attempts) {
    t = Clock::now();
    map = generate_map(s.family, config.families, config.size, rng);
    if (times) times->map += since(t);
    t = Clock::now();
    problem = sample_problem(map, config.problem, rng);
    if (problem) s.vehicle = robot.draw(config.vehicle, problem->problem, rng);
    if (times) times->problem += since(t);
    if (!problem) continue;
    t = Clock::now();
    const bool runs = config.ground_truth.source != TruthSource::kLattice;
    const bool corridor = config.ground_truth.source != TruthSource::kRrt;
    truth = runs ? truth_paths(map, problem->problem, s.vehicle, robot, config.ground_truth, s.seed)
                 : Truth{};
    // A union's runs go first: a problem they refuse is redrawn without the lattice's searches.
    if (corridor && (!runs || !truth.paths.empty())) {
      add_lattice_truth(truth, map, problem->problem, s.vehicle, config.ground_truth.lattice_slack,
                        config.ground_truth.headings);
      if (truth.cells.size() == 0) truth.paths.clear();  // the lattice refuses it: redrawn
    }
    if (times) {
      times->truth += since(t);
      times->rrt_runs += truth.runs;
    }
    if (!truth.empty() || !robot.redraws_without_truth()) break;
    problem.reset();
  }
  if (!problem) {
    throw core::ConfigError("family " + std::string(core::enum_name(s.family)) + ": no map of " +
                            std::to_string(kMaxMapAttempts) +
                            " had a valid start and goal; lower problem.min_distance or "
                            "problem.clearance, or thin the family's obstacles" +
                            std::string(robot.redraw_hint()));
  }
  s.problem = problem->problem;
  s.optimal_length = problem->optimum.length;
  s.rrt_lengths = std::move(truth.lengths);
  s.headings = std::move(truth.headings);

  t = Clock::now();
  const core::RgbImage base = core::render_map(map);
  s.input = base;
  s.target = base;
  for (const auto& path : truth.paths) {
    core::draw_polyline(s.target, path, core::colors::kPath, config.ground_truth.stroke);
  }
  for (int y = 0; y < truth.cells.height(); ++y) {
    for (int x = 0; x < truth.cells.width(); ++x) {
      if (truth.cells(x, y) > 0) s.target.set(x, y, core::colors::kPath);
    }
  }
  for (core::RgbImage* image : {&s.input, &s.target}) {
    robot.draw_problem(*image, s.problem, config.render);
  }
  if (times) times->render += since(t);
  return s;
}

}  // namespace cganrrt::datagen
