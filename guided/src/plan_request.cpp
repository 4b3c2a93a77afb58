#include "cganrrt/guided/plan_request.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>
#include <utility>

#include "cganrrt/core/enum.hpp"
#include "cganrrt/core/error.hpp"
#include "cganrrt/core/memory.hpp"
#include "cganrrt/gan/backend.hpp"
#include "plan_robot.hpp"
#include "support.hpp"

namespace cganrrt::guided {
namespace {

using Clock = std::chrono::steady_clock;
using detail::numbers_text;

// The region source of a guided request: `given` (a front end's cached generator), set to the
// request's robot, or one made from the request's options and kept in `owned`.
RegionSource* source_for(const PlanRequest& request, GuidanceKind kind, RegionSource* given,
                         std::unique_ptr<RegionSource>& owned) {
  if (given != nullptr) {
    given->set_vehicle(request.vehicle);
    return given;
  }
  SourceOptions options = source_options(kind, request.guidance);
  options.vehicle = request.vehicle;
  owned = make_region_source(options);
  return owned.get();
}

// The exact optimum as a run's result: solved at the optimum's time, or a timeout over budget.
planner::PlanResult exact_result(const planner::OptimalPath& optimum, double seconds) {
  planner::PlanResult r;
  r.iterations = optimum.expanded;
  r.nodes = optimum.corners + 2;
  r.time_s = seconds;
  if (optimum.exists && !optimum.over_budget) {
    r.status = planner::PlanStatus::kSolved;
    r.path.assign(optimum.path.begin(), optimum.path.end());
    r.length = optimum.length;
    r.first_solution = planner::Milestone{seconds, r.iterations, r.nodes, r.length};
  }
  return r;
}

// Step: the exact optimum, every point robot's reference, and the proof that the goal can be
// reached at all (by a car's footprint too) before anything else runs.
void find_optimum(PlanReport& report, const core::OccupancyGrid& map,
                  const detail::ResolvedProblem& resolved) {
  const PlanRequest& request = report.request;
  const planner::Problem& problem = resolved.problem;
  const std::string& map_name = request.map;
  const auto t0 = Clock::now();
  planner::OptimumBudget budget;
  budget.seconds = request.optimum_time_limit;
  // The optimum's open list may take a quarter of what is available, at most its default cap.
  if (const std::uint64_t available = core::available_memory_bytes(); available > 0) {
    budget.max_open =
        std::min<std::size_t>(budget.max_open, available / 4 / planner::kOptimumOpenEntryBytes);
  }
  report.optimum = planner::shortest_path(map, problem.start.point(), problem.goal.point(), budget);
  report.optimum_time_s = detail::seconds_since(t0);
  const planner::OptimalPath& optimum = report.optimum;
  if (!optimum.exists) {
    throw core::InputError(map_name + ": the goal " + numbers_text(request.goal) +
                           " cannot be reached from the start " + numbers_text(request.start) +
                           " (no collision-free path exists)");
  }
  detail::robot_of(request.vehicle).check_reachable(request, resolved);
  if (optimum.over_budget) {
    std::ostringstream budget_text;
    budget_text << "the exact optimum was not found within optimum_time_limit "
                << request.optimum_time_limit << " s on this map (" << optimum.corners
                << " obstacle corners)";
    if (request.stop_within) {
      throw core::InputError("stop_within needs the exact optimum, but " + budget_text.str() +
                             "; raise optimum_time_limit or use iterations/time_limit");
    }
    report.warnings.push_back(budget_text.str() + (spec_of(request.planner).exact
                                                       ? "; raise optimum_time_limit"
                                                       : "; planning without it"));
  }
}

// The guided planner of a request and the region source it plans with.
struct Planning {
  std::unique_ptr<RegionSource> owned;  // a source made for this run
  RegionSource* source = nullptr;       // `owned`, a front end's, or none (unguided)
  std::unique_ptr<GuidedPlanner> planner;
};

// Step: the region source and the guided planner the request names. `given`: a front end's
// cached source.
Planning make_planning(PlanReport& report, RegionSource* given,
                       const detail::ResolvedProblem& resolved) {
  const PlanRequest& request = report.request;
  const PlannerSpec& spec = spec_of(request.planner);
  Planning p;
  if (spec.guidance == GuidanceKind::kCgan && given == nullptr) {
    const auto open_start = Clock::now();
    gan::torch_backend();  // opened once per process; after that this takes no time
    report.libtorch_load_s = detail::seconds_since(open_start);
  }
  const auto load_start = Clock::now();
  p.source = source_for(request, spec.guidance, given, p.owned);
  GuidedConfig config = guided_config(request.planner, request.guidance.share);
  config.planner = request.tree;
  config.planner.connection = spec.connection;
  config.sampling.goal_bias = request.goal_bias;
  config.sampling.whole_box = request.uniform == UniformKind::kBox;
  config.shaping = region_shaping(spec.guidance, request.guidance);
  config.inference = request.guidance.inference;
  config.headings = request.guidance.headings;
  config.vehicle = request.vehicle;
  config.search_config = request.search;
  // Warms up a worker for overlapped inference.
  p.planner = std::make_unique<GuidedPlanner>(config, p.source);
  p.planner->share_clearance(resolved.clearance);
  if (p.source != nullptr) p.source->seed(request.seed);  // the dropout noise follows the seed too
  report.model_load_s = detail::seconds_since(load_start);
  return p;
}

// Step: the run, within the request's budget and what is left of its time limit, which counts
// from `started`. True when a front end's poll interrupted it.
bool grow(PlanReport& report, Planning& planning, const core::OccupancyGrid& map,
          const PlanOutputs& outputs, Clock::time_point started) {
  const PlanRequest& request = report.request;
  const planner::OptimalPath& optimum = report.optimum;
  planner::Termination stop =
      planner::iterations(static_cast<std::size_t>(detail::iteration_budget(request)));
  if (request.stop_within && !optimum.over_budget) {
    stop = stop | planner::cost_below(optimum.length * (1 + *request.stop_within / 100));
  }
  report.termination = (stop | planner::seconds(request.time_limit)).describe();
  bool interrupted = false;
  if (outputs.poll) {
    stop = stop | planner::polled(
                      [&](const planner::Progress& p) {
                        interrupted = interrupted || outputs.poll(p);
                        return interrupted;
                      },
                      outputs.poll_every_s);
  }
  core::Rng rng(request.seed);
  // The time limit bounds the whole run: what reading the map, the optimum and the set-up took
  // is spent (a step that cannot be cut short finishes first).
  const double time_left = std::max(1e-3, request.time_limit - detail::seconds_since(started));
  GuidedRun guided_run = planning.planner->plan(map, report.problem, stop, time_left, rng);
  report.result = std::move(guided_run.result);
  if (interrupted) report.result.status = planner::PlanStatus::kInterrupted;
  report.region = std::move(guided_run.region);
  report.region_empty = guided_run.region_empty;
  report.guided_from_iteration = guided_run.guided_from_iteration;
  return interrupted;
}

// Step: the report's reference, its guidance and tree, and the warnings that explain its outcome.
void finish(PlanReport& report, const Planning& planning, const core::OccupancyGrid& map,
            const detail::ResolvedProblem& resolved, const PlanOutputs& outputs, bool interrupted) {
  const detail::Robot& robot = detail::robot_of(report.request.vehicle);
  robot.set_reference(report, map, resolved.clearance);
  if (planning.source != nullptr) report.guidance = planning.source->describe();
  if (report.region_empty) {
    report.warnings.push_back(report.guidance + ": the region is empty; sampled uniformly");
  }
  robot.explain_unsolved(report, interrupted);
  if (outputs.tree_edges && planning.planner->grew_tree()) {
    report.tree_edges = planning.planner->last_planner().tree_edges(1.0);
  }
}

// The run: resolve the problem, check the memory budget, find the exact optimum (the whole
// answer of the exact planner), make the guidance and the planner, grow, report.
PlanReport run(const PlanRequest& request, const core::OccupancyGrid& map,
               std::optional<core::WorldFrame> frame, RegionSource* given_source,
               const PlanOutputs& outputs, Clock::time_point started) {
  const PlannerSpec& spec = spec_of(request.planner);
  PlanReport report;
  report.request = request;
  report.request.iterations = detail::iteration_budget(request);
  detail::warn_unused(request, report.warnings);
  report.map_width = map.width();
  report.map_height = map.height();
  report.frame = frame;
  const detail::ResolvedProblem resolved = detail::resolve(request, map, frame);
  report.problem = resolved.problem;
  detail::check_memory_budget(request, map, outputs,
                              spec.guidance != GuidanceKind::kNone ||
                                  !request.guidance.file.empty() || given_source != nullptr);
  find_optimum(report, map, resolved);
  if (spec.exact) {
    report.result = exact_result(report.optimum, report.optimum_time_s);
    detail::robot_of(request.vehicle).set_reference(report, map, resolved.clearance);
    report.termination = "the exact optimum";
    return report;
  }
  Planning planning = make_planning(report, given_source, resolved);
  const bool interrupted = grow(report, planning, map, outputs, started);
  finish(report, planning, map, resolved, outputs, interrupted);
  return report;
}

}  // namespace

SourceOptions source_options(GuidanceKind kind, const GuidanceOptions& o) {
  SourceOptions s;
  s.kind = kind;
  s.cgan.model = o.model;
  s.cgan.device = o.device;
  s.cgan.dropout = !o.deterministic;
  s.cgan.batch_stats = !o.deterministic;
  s.cgan.samples = o.samples;
  s.cgan.mirrored = o.mirrored_samples;
  s.cgan.reduction = o.reduction;
  s.cgan.view = o.model_view;
  s.cgan.threshold = o.region_threshold;
  s.corridor.slack = o.corridor_slack;
  s.file = o.file;
  return s;
}

RegionShaping region_shaping(GuidanceKind kind, const GuidanceOptions& o) {
  RegionShaping s = validated_shaping(kind);
  if (kind == GuidanceKind::kCgan) s.grow_px = o.region_grow;
  s.connect = o.region_connect;
  s.turning_room = o.turning_room;
  return s;
}

PlanReport plan(const PlanRequest& request, const PlanOutputs& outputs) {
  const auto started = Clock::now();
  check_request(request);
  std::optional<core::WorldFrame> frame;
  if (request.frame == Frame::kWorld) {
    frame = core::load_world_frame(request.map, 0);  // before the image: a clear error first
  }
  auto map = std::make_shared<const core::OccupancyGrid>(core::load_map(request.map));
  if (frame) frame->height_px = map->height();
  PlanReport report = run(request, *map, frame, nullptr, outputs, started);
  report.map = std::move(map);
  return report;
}

PlanReport plan(const PlanRequest& request, const core::OccupancyGrid& map, RegionSource* source,
                const PlanOutputs& outputs) {
  const auto started = Clock::now();
  check_request(request);
  if (request.frame == Frame::kWorld) {
    throw core::InputError(request.map +
                           ": the world frame needs a ROS map_server YAML file (its origin and "
                           "resolution); this map has none");
  }
  return run(request, map, std::nullopt, source, outputs, started);
}

Region predict_region(const PlanRequest& request, const core::OccupancyGrid& map,
                      RegionSource* source) {
  check_request(request);
  const planner::Problem problem = detail::resolve_problem(request, map, {});
  std::unique_ptr<RegionSource> owned;
  source = source_for(request, GuidanceKind::kCgan, source, owned);
  GuidedConfig config = guided_config(PlannerKind::kCganRrtStar, request.guidance.share);
  config.shaping = region_shaping(GuidanceKind::kCgan, request.guidance);
  config.vehicle = request.vehicle;
  GuidedPlanner guided_planner(config, source);
  source->seed(request.seed);
  return guided_planner.region(map, problem);
}

}  // namespace cganrrt::guided
