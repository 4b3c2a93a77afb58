#include "cganrrt/guided/plan_request.hpp"

#include <nlohmann/json.hpp>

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
#include "cganrrt/planner/vehicle_json.hpp"
#include "json_archive.hpp"
#include "support.hpp"

namespace cganrrt::guided {
namespace {

using Clock = std::chrono::steady_clock;

// "8,32" for the numbers a user gave.
std::string numbers_text(const std::vector<double>& v) {
  std::ostringstream out;
  for (std::size_t i = 0; i < v.size(); ++i) out << (i ? "," : "") << v[i];
  return out.str();
}

constexpr double kDegree = 3.14159265358979323846 / 180;

void check_point_numbers(const std::vector<double>& v, const char* what, bool car) {
  const bool finite = std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
  const std::string got = v.empty() ? std::string("nothing") : "'" + numbers_text(v) + "'";
  if (car && (v.size() != 3 || !finite)) {
    throw core::InputError(std::string(what) +
                           ": a car needs x,y,yaw, three finite numbers (yaw in degrees from +x "
                           "toward +y in pixels, counterclockwise in the world frame), got " +
                           got);
  }
  if (!car && (v.size() != 2 || !finite)) {
    throw core::InputError(std::string(what) +
                           ": expected x,y, two finite numbers (pixels, x = column; metres in "
                           "the world frame), got " +
                           got +
                           (v.size() == 3 ? " (a yaw needs a car: vehicle.motion dubins or "
                                            "reeds-shepp)"
                                          : ""));
  }
}

// A request's yaw (degrees, in its frame) as the pixel frame's radians.
double resolve_yaw(const std::vector<double>& v, const std::optional<core::WorldFrame>& frame) {
  if (v.size() < 3) return 0.0;
  const double yaw = v[2] * kDegree;
  return frame ? frame->to_pixel_yaw(yaw) : yaw;
}

// A car's start or goal pose must leave room for its footprint.
void check_footprint(const planner::FootprintChecker& checker, const core::Point2& p,
                     const std::vector<double>& given, const char* what,
                     const std::string& map_name) {
  if (checker.point_free(p)) return;
  std::ostringstream out;
  out << what << " " << numbers_text(given) << ": the car's footprint (a disc of radius "
      << checker.robot_radius() << " px) touches an obstacle of " << map_name
      << ": the clearance there is " << checker.clearance().at(p)
      << " px; move it or lower vehicle.robot_radius";
  throw core::InputError(out.str());
}

// A request's point on the map, in pixels, checked to lie on it in free space.
core::Point2 resolve_point(const std::vector<double>& v, const char* what,
                           const core::OccupancyGrid& map, const std::string& map_name,
                           const std::optional<core::WorldFrame>& frame) {
  const core::Point2 p{v[0], v[1]};
  if (!frame) {
    core::check_point_on_map(map, p, what, map_name);
    return p;
  }
  const core::Point2 px = frame->to_pixel(p);
  core::check_point_on_map(
      map, px, std::string(what) + " " + numbers_text(v) + " m in the map frame, pixel", map_name);
  return px;
}

// A request's start and goal on the map, in pixels, with a car's yaws.
planner::Problem resolve_problem(const PlanRequest& request, const core::OccupancyGrid& map,
                                 const std::optional<core::WorldFrame>& frame) {
  planner::Problem problem{resolve_point(request.start, "start", map, request.map, frame),
                           resolve_point(request.goal, "goal", map, request.map, frame)};
  problem.start_yaw = resolve_yaw(request.start, frame);
  problem.goal_yaw = resolve_yaw(request.goal, frame);
  return problem;
}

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

nlohmann::json to_json(const core::Path& path) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& p : path) out.push_back({p.x, p.y});
  return out;
}

nlohmann::json to_json(const planner::Milestone& m) {
  return {
      {"time_s", m.time_s}, {"iteration", m.iteration}, {"nodes", m.nodes}, {"length", m.length}};
}

nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nullptr; }

// The exact optimum as a run's result: solved at the optimum's time, or a timeout over budget.
planner::PlanResult exact_result(const planner::OptimalPath& optimum, double seconds) {
  planner::PlanResult r;
  r.iterations = optimum.expanded;
  r.nodes = optimum.corners + 2;
  r.time_s = seconds;
  if (optimum.exists && !optimum.over_budget) {
    r.status = planner::PlanStatus::kSolved;
    r.path = optimum.path;
    r.length = optimum.length;
    r.first_solution = planner::Milestone{seconds, r.iterations, r.nodes, r.length};
  }
  return r;
}

// The report's reference cost (PlanReport::reference_cost).
void set_reference(PlanReport& report, const core::OccupancyGrid& map,
                   std::shared_ptr<const planner::ClearanceField> clearance) {
  const PlanRequest& request = report.request;
  if (!request.vehicle.is_car()) {
    if (report.optimum.exists && !report.optimum.over_budget) {
      report.reference_cost = report.optimum.length;
      report.reference_source = "the exact optimum";
    }
    return;
  }
  if (!request.reference) {
    report.reference_source = "none (a car has no exact optimum; request the reference search)";
    return;
  }
  const auto t0 = Clock::now();
  planner::HybridAStar search(map, request.vehicle, planner::reference_search(request.vehicle),
                              std::move(clearance));
  const planner::Problem& p = report.problem;
  const planner::PlanResult r = search.solve(planner::start_pose(p), planner::goal_pose(p),
                                             planner::seconds(request.optimum_time_limit));
  report.reference_s = detail::seconds_since(t0);
  const bool proven = r.search && r.search->proven;
  report.reference_source =
      std::string("the reference search's ") +
      (proven ? "shortest path" : "best path within optimum_time_limit (not proven shortest)") +
      " (" + std::to_string(planner::reference_search(request.vehicle).heading_bins) +
      " headings, half-length primitives): a drivable path, so at least the optimum";
  if (r.status == planner::PlanStatus::kSolved) report.reference_cost = r.length;
}

// The options of `request` that do nothing for it, said once rather than ignored silently.
void warn_unused(const PlanRequest& request, std::vector<std::string>& warnings) {
  if (!request.vehicle.is_car()) {
    const planner::Vehicle car;
    std::vector<std::string> unused;
    if (request.vehicle.turning_radius != car.turning_radius) {
      unused.emplace_back("vehicle.turning_radius");
    }
    if (request.vehicle.robot_radius != car.robot_radius)
      unused.emplace_back("vehicle.robot_radius");
    if (request.tree.goal_yaw_tolerance != 0) unused.emplace_back("config.goal_yaw_tolerance");
    if (request.reference) unused.emplace_back("reference");
    if (!unused.empty()) {
      std::string names = unused.front();
      for (std::size_t i = 1; i < unused.size(); ++i) names += ", " + unused[i];
      warnings.push_back(names + ": for a car only; the point robot ignores " +
                         (unused.size() > 1 ? "them" : "it") + " (set vehicle.motion for a car)");
    }
  }
  if (spec_of(request.planner).guidance != GuidanceKind::kCgan && !request.guidance.model.empty()) {
    warnings.push_back("model: only the cgan planners use a model; " +
                       std::string(core::enum_name(request.planner)) + " ignores it");
  }
}

// `started`: when the command began (before its map was read), from which request.time_limit
// counts.
PlanReport run(const PlanRequest& request, const core::OccupancyGrid& map,
               std::optional<core::WorldFrame> frame, RegionSource* given_source,
               const PlanOutputs& outputs, Clock::time_point started) {
  PlanReport report;
  report.request = request;
  report.request.iterations = request.iteration_budget();
  warn_unused(request, report.warnings);
  report.map_width = map.width();
  report.map_height = map.height();
  report.frame = frame;
  const std::string& map_name = request.map;
  const planner::Problem problem = resolve_problem(request, map, frame);
  report.problem = problem;
  const planner::Vehicle& vehicle = request.vehicle;
  // A car's clearance field, built once for the start and goal checks, the planner and the
  // reference lattice.
  std::shared_ptr<const planner::ClearanceField> clearance;
  if (vehicle.is_car()) {
    const int side = std::max(map.width(), map.height());
    if (vehicle.turning_radius > side) {
      std::ostringstream out;
      out << "vehicle.turning_radius: " << vehicle.turning_radius << " px is too large for the "
          << map.width() << "x" << map.height() << " map " << map_name
          << " (a car that turns no tighter cannot turn on it); at most " << side << " px";
      throw core::InputError(out.str());
    }
    clearance = std::make_shared<const planner::ClearanceField>(map);
    const planner::FootprintChecker checker(clearance, vehicle.robot_radius);
    check_footprint(checker, problem.start, request.start, "start", map_name);
    check_footprint(checker, problem.goal, request.goal, "goal", map_name);
  }
  // A car may turn on the spot: the same point with another heading is a problem of its own.
  if (core::distance(problem.start, problem.goal) < 1e-9 &&
      (!vehicle.is_car() ||
       std::fabs(planner::wrap_angle(problem.goal_yaw - problem.start_yaw)) < 1e-9)) {
    throw core::InputError("start and goal are the same " +
                           std::string(vehicle.is_car() ? "pose" : "point") + " (" +
                           numbers_text(request.start) + "); there is nothing to plan");
  }
  const PlannerKind kind = request.planner;
  const PlannerSpec& spec = spec_of(kind);
  const GuidanceKind guidance_kind = spec.guidance;
  const bool guided = guidance_kind != GuidanceKind::kNone || !request.guidance.file.empty() ||
                      given_source != nullptr;

  // Refuse what would not fit, before the planner grows its tree into the out-of-memory killer.
  const std::uint64_t pixels = static_cast<std::uint64_t>(map.width()) * map.height();
  const std::uint64_t nodes = static_cast<std::uint64_t>(request.iteration_budget()) + 2;
  std::uint64_t need = pixels * (core::bytes_per::kMapPixel + outputs.extra_bytes_per_pixel);
  // A car's node also keeps its heading, the curve from its parent and its heading bin
  // (about three times the bytes).
  if (!spec.exact) {
    need += nodes * core::bytes_per::kTreeNode * (vehicle.is_car() ? 3 : 1);
  }
  if (guided) {
    need += pixels * (core::bytes_per::kHeatmapPixel +
                      (vehicle.is_car() && request.guidance.headings == RegionHeadings::kFlow
                           ? core::bytes_per::kFlowHeadingPixel
                           : 0));
  }
  core::check_memory(
      need,
      std::to_string(pixels) + " map pixels and up to " + std::to_string(nodes) + " tree nodes",
      "lower iterations, the picture's scale or the map size");

  const auto t0 = Clock::now();
  planner::OptimumBudget budget;
  budget.seconds = request.optimum_time_limit;
  // The optimum's open list may take a quarter of what is available, at most its default cap.
  if (const std::uint64_t available = core::available_memory_bytes(); available > 0) {
    budget.max_open =
        std::min<std::size_t>(budget.max_open, available / 4 / planner::kOptimumOpenEntryBytes);
  }
  report.optimum = planner::shortest_path(map, problem.start, problem.goal, budget);
  report.optimum_time_s = detail::seconds_since(t0);
  const planner::OptimalPath& optimum = report.optimum;
  if (!optimum.exists) {
    throw core::InputError(map_name + ": the goal " + numbers_text(request.goal) +
                           " cannot be reached from the start " + numbers_text(request.start) +
                           " (no collision-free path exists)");
  }
  if (vehicle.is_car() &&
      !planner::footprint_may_join(planner::footprint_cells(*clearance, vehicle.robot_radius, 2),
                                   problem.start, problem.goal)) {
    std::ostringstream out;
    out << map_name << ": no way as wide as the car's footprint (a disc of radius "
        << vehicle.robot_radius << " px) joins the start " << numbers_text(request.start)
        << " and the goal " << numbers_text(request.goal)
        << ": a gap between them is narrower than it; lower vehicle.robot_radius or move them";
    throw core::InputError(out.str());
  }
  if (optimum.over_budget) {
    std::ostringstream budget_text;
    budget_text << "the exact optimum was not found within optimum_time_limit "
                << request.optimum_time_limit << " s on this map (" << optimum.corners
                << " obstacle corners)";
    if (request.stop_within) {
      throw core::InputError("stop_within needs the exact optimum, but " + budget_text.str() +
                             "; raise optimum_time_limit or use iterations/time_limit");
    }
    report.warnings.push_back(
        budget_text.str() + (spec.exact ? "; raise optimum_time_limit" : "; planning without it"));
  }
  if (spec.exact) {
    report.result = exact_result(optimum, report.optimum_time_s);
    set_reference(report, map, clearance);
    report.termination = "the exact optimum";
    return report;
  }

  // Guidance: a region source (the generator, the corridor, a file) and the guided planner.
  if (guidance_kind == GuidanceKind::kCgan && given_source == nullptr) {
    const auto open_start = Clock::now();
    gan::torch_backend();  // opened once per process; after that this takes no time
    report.libtorch_load_s = detail::seconds_since(open_start);
  }
  const auto load_start = Clock::now();
  std::unique_ptr<RegionSource> owned;
  RegionSource* source = source_for(request, guidance_kind, given_source, owned);
  GuidedConfig config = guided_config(kind, request.guidance.share);
  config.planner = request.tree;
  config.planner.connection = spec.connection;
  config.sampling.goal_bias = request.goal_bias;
  config.sampling.whole_box = request.uniform == UniformKind::kBox;
  config.shaping = region_shaping(guidance_kind, request.guidance);
  config.inference = request.guidance.inference;
  config.headings = request.guidance.headings;
  config.vehicle = vehicle;
  config.search_config = request.search;
  GuidedPlanner guided_planner(config, source);  // warms up a worker for overlapped inference
  guided_planner.share_clearance(clearance);
  if (source != nullptr) source->seed(request.seed);  // the dropout noise follows the seed too
  report.model_load_s = detail::seconds_since(load_start);

  planner::Termination stop =
      planner::iterations(static_cast<std::size_t>(request.iteration_budget()));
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
  GuidedRun guided_run = guided_planner.plan(map, problem, stop, time_left, rng);
  report.result = std::move(guided_run.result);
  if (interrupted) report.result.status = planner::PlanStatus::kInterrupted;
  set_reference(report, map, clearance);
  report.region = std::move(guided_run.region);
  report.region_empty = guided_run.region_empty;
  report.guided_from_iteration = guided_run.guided_from_iteration;
  if (source != nullptr) report.guidance = source->describe();
  if (report.region_empty) {
    report.warnings.push_back(report.guidance + ": the region is empty; sampled uniformly");
  }
  if (vehicle.is_car() && report.result.status == planner::PlanStatus::kExhausted) {
    report.warnings.push_back(
        "the search expanded every pose its motions reach without reaching the goal: the turning "
        "radius may make the problem unsolvable" +
        std::string(vehicle.kind == planner::VehicleKind::kDubins
                        ? " for a car that cannot reverse (try vehicle.motion reeds-shepp)"
                        : "") +
        ", or more heading bins may solve it");
  } else if (vehicle.is_car() && !report.solved() && !interrupted) {
    std::ostringstream out;
    out << "the car found no path within the budget, though a point robot can reach the goal"
        << (optimum.over_budget
                ? std::string()
                : " (its shortest path is " + std::to_string(optimum.length) + " px)")
        << ": the turning radius or the footprint may make the problem unsolvable"
        << (vehicle.kind == planner::VehicleKind::kDubins
                ? " for a car that cannot reverse (try vehicle.motion reeds-shepp)"
                : "")
        << ", or a larger budget may solve it";
    report.warnings.push_back(out.str());
  }
  if (outputs.tree_edges && guided_planner.grew_tree()) {
    report.tree_edges = guided_planner.last_planner().tree_edges(1.0);
  }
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

void check_guidance(const GuidanceOptions& options) {
  GuidanceOptions copy = options;
  core::LimitChecker::check(copy);
  if (options.mirrored_samples && options.samples < 2) {
    throw core::InputError("mirrored_samples: needs samples > 1 (one sample has nothing to merge)");
  }
}

void check_request(const PlanRequest& request) {
  const bool car = request.vehicle.is_car();
  check_point_numbers(request.start, "start", car);
  check_point_numbers(request.goal, "goal", car);
  PlanRequest copy = request;
  core::LimitChecker::check(copy);
  check_guidance(request.guidance);
  if (spec_of(request.planner).exact && !request.guidance.file.empty()) {
    throw core::InputError("guidance " + request.guidance.file +
                           ": the exact planner samples nothing; use the file with rrt, rrtstar "
                           "or informed-rrtstar");
  }
  check_one_source(source_options(spec_of(request.planner).guidance, request.guidance));
  if (car && spec_of(request.planner).exact) {
    throw core::InputError(
        "planner exact: the exact optimum is the point robot's; a car has none (use rrt, "
        "rrtstar, informed-rrtstar or a guided planner)");
  }
  if (!car && spec_of(request.planner).guidance == GuidanceKind::kCorridorSe2) {
    throw core::InputError("planner " + std::string(core::enum_name(request.planner)) +
                           ": the heading-aware corridor needs a car (vehicle dubins or "
                           "reeds-shepp); the point robot's is the corridor planners'");
  }
  if (!car && spec_of(request.planner).search != SearchStage::kNone) {
    throw core::InputError("planner " + std::string(core::enum_name(request.planner)) +
                           ": the Hybrid-A* search plans for a car (vehicle dubins or "
                           "reeds-shepp); for the point robot use exact");
  }
  if (spec_of(request.planner).search == SearchStage::kOnly && !request.guidance.file.empty()) {
    throw core::InputError("guidance " + request.guidance.file +
                           ": hybrid-astar samples nothing; use the file with "
                           "hybrid-astar-rrtstar, whose refining tree samples from it");
  }
  if (car && request.stop_within) {
    throw core::InputError(
        "stop_within: a car has no exact optimum to measure against; use iterations or "
        "time_limit");
  }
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
  const planner::Problem problem = resolve_problem(request, map, {});
  std::unique_ptr<RegionSource> owned;
  source = source_for(request, GuidanceKind::kCgan, source, owned);
  GuidedConfig config = guided_config(PlannerKind::kCganRrtStar, request.guidance.share);
  config.shaping = region_shaping(GuidanceKind::kCgan, request.guidance);
  config.vehicle = request.vehicle;
  GuidedPlanner guided_planner(config, source);
  source->seed(request.seed);
  return guided_planner.region(map, problem);
}

std::vector<planner::DensePose> PlanReport::dense_path(double spacing) const {
  if (!request.vehicle.is_car() || result.path.empty()) return {};
  const planner::CarSteering steering(request.vehicle.motion(), request.vehicle.turning_radius);
  return planner::dense_path(steering, result, spacing);
}

std::size_t PlanReport::region_px() const {
  if (!region) return 0;
  return static_cast<std::size_t>(std::count_if(
      region->weight.cells().begin(), region->weight.cells().end(), [](float v) { return v > 0; }));
}

std::string PlanReport::to_json() const {
  using nlohmann::json;
  const planner::PlanResult& r = result;
  json improvements = json::array();
  for (const auto& m : r.improvements) improvements.push_back(guided::to_json(m));
  json j = {{"status", std::string(core::enum_name(r.status))},
            {"path", guided::to_json(r.path)},
            {"length", finite_or_null(r.length)},
            {"iterations", r.iterations},
            {"nodes", r.nodes},
            {"time_s", r.time_s},
            {"first_solution", r.first_solution ? guided::to_json(*r.first_solution) : json()},
            {"improvements", improvements}};
  const bool car = request.vehicle.is_car();
  // The exact optimum is the point robot's: for a car it is only a lower bound.
  const bool known = optimum.exists && !optimum.over_budget && !car;
  j["optimal_length"] = known ? json(optimum.length) : json();
  j["reference_cost"] = reference_cost ? finite_or_null(*reference_cost) : json();
  j["reference_source"] = reference_source;
  if (car && request.reference) j["reference_s"] = reference_s;
  j["optimal_path"] = guided::to_json(optimum.path);
  j["optimum_over_budget"] = optimum.over_budget;
  j["optimum_time_s"] = optimum_time_s;
  j["seed"] = request.seed;
  j["planner"] = std::string(core::enum_name(request.planner));
  j["map"] = request.map;
  j["start"] = {problem.start.x, problem.start.y};
  j["goal"] = {problem.goal.x, problem.goal.y};
  j["termination"] = termination;
  if (r.search) {
    const planner::SearchStats& st = *r.search;
    j["search"] = {{"expansions", st.expansions},
                   {"heuristic_s", st.heuristic_s},
                   {"search_s", st.search_s},
                   {"analytic_tries", st.analytic_tries},
                   {"primitive_length", st.primitive_length}};
  }
  if (car) {
    j["vehicle"] = planner::vehicle_json(request.vehicle);
    const auto deg = [](double rad) { return rad / kDegree; };
    json path = json::array();
    for (std::size_t i = 0; i < r.path.size(); ++i) {
      path.push_back({r.path[i].x, r.path[i].y, deg(r.headings[i])});
    }
    j["path"] = path;
    json dense = json::array();
    for (const planner::DensePose& d : dense_path()) {
      dense.push_back({d.pose.x, d.pose.y, deg(d.pose.yaw), d.gear});
    }
    j["path_dense"] = dense;
    j["start"] = {problem.start.x, problem.start.y, deg(problem.start_yaw)};
    j["goal"] = {problem.goal.x, problem.goal.y, deg(problem.goal_yaw)};
    j["lower_bound_2d"] = optimum.exists && !optimum.over_budget ? json(optimum.length) : json();
  }
  j["frame"] = std::string(core::enum_name(request.frame));
  if (frame) {
    core::Path in_metres;
    for (const core::Point2& q : r.path) in_metres.push_back(frame->to_world(q));
    j["path_world"] = guided::to_json(in_metres);
    if (car) {
      for (std::size_t i = 0; i < r.headings.size(); ++i) {
        j["path_world"][i].push_back(frame->to_world_yaw(r.headings[i]) / kDegree);
      }
    }
    j["length_world"] = r.path.empty() ? json() : json(r.length * frame->resolution);
    j["optimal_length_world"] = known ? json(optimum.length * frame->resolution) : json();
    j["resolution"] = frame->resolution;
    j["origin"] = {frame->origin_x, frame->origin_y, frame->yaw};
  }
  j["config"] = detail::JsonArchive::to_json(request.tree);
  j["goal_bias"] = request.goal_bias;
  j["uniform"] = std::string(core::enum_name(request.uniform));
  const GuidanceOptions& g = request.guidance;
  if (region) {
    j["guidance"] = guidance;
    j["guidance_s"] = region->guidance_s;
    j["inference"] = std::string(core::enum_name(g.inference));
    j["guided_from_iteration"] = guided_from_iteration;
    j["guidance_share"] = g.share;
    j["region_connect"] = g.region_connect ? "on" : "off";
    if (request.vehicle.is_car()) j["turning_room"] = g.turning_room ? "on" : "off";
    j["region_bridge_px"] = region->bridge_px;
    j["region_px"] = region_px();
    if (spec_of(request.planner).guidance == GuidanceKind::kCgan) {
      j["inference_s"] = region->guidance_s;   // the generator's share of guidance_s
      j["model_load_s"] = model_load_s;        // loading gen.pt and a warm-up; not in time_s
      j["libtorch_load_s"] = libtorch_load_s;  // opening LibTorch first; not in time_s
      j["model"] = guidance;
      j["samples"] = g.samples;
      j["mirrored_samples"] = g.mirrored_samples;
      j["region_grow"] = g.region_grow;
      j["reduction"] = std::string(core::enum_name(g.reduction));
      j["model_view_mode"] = std::string(core::enum_name(g.model_view));
      if (region->view) {
        const ModelView& v = *region->view;
        j["model_view"] = {{"size", v.size}, {"scale", v.scale}, {"padding", {v.pad_x, v.pad_y}}};
      }
    }
  }
  if (spec_of(request.planner).guidance == GuidanceKind::kCorridor ||
      spec_of(request.planner).guidance == GuidanceKind::kCorridorSe2) {
    j["corridor_slack"] = g.corridor_slack;
  }
  j["warnings"] = warnings;
  j["request"] = detail::JsonArchive::to_json(request);
  return j.dump(2) + "\n";
}

}  // namespace cganrrt::guided
