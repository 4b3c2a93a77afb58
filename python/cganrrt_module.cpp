// The Python module `cganrrt`: maps as numpy arrays, and planning, prediction and the exact
// optimum through the same library calls as the command line (guided::GuidedPlanner,
// planner::shortest_path). The GIL is released while planning and predicting; bad input raises
// cganrrt.InputError, a ValueError, with the command line's message.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "cganrrt/core/enum.hpp"
#include "cganrrt/core/error.hpp"
#include "cganrrt/core/files.hpp"
#include "cganrrt/core/map_io.hpp"
#include "cganrrt/core/occupancy.hpp"
#include "cganrrt/core/rng.hpp"
#include "cganrrt/evaluation/calibrate.hpp"
#include "cganrrt/evaluation/evaluate.hpp"
#include "cganrrt/guided/field_names.hpp"
#include "cganrrt/guided/guided_planner.hpp"
#include "cganrrt/guided/plan_request.hpp"
#include "cganrrt/guided/sources.hpp"
#include "cganrrt/planner/optimum.hpp"

namespace py = pybind11;

namespace cganrrt::python {
namespace {

using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;
using BoolArray = py::array_t<bool, py::array::c_style | py::array::forcecast>;

// A map argument: a file name (str or os.PathLike) or a 2-D array, True (non-zero) = obstacle.
struct MapArg {
  core::OccupancyGrid grid;
  std::string name;  // the file, or "the array map" in messages
};

MapArg to_map(const py::object& map) {
  if (py::isinstance<py::str>(map) || py::hasattr(map, "__fspath__")) {
    const std::string path = py::str(py::module_::import("os").attr("fspath")(map));
    return {core::load_map(path), path};
  }
  const BoolArray a = BoolArray::ensure(map);
  if (!a || a.ndim() != 2 || a.shape(0) < 1 || a.shape(1) < 1) {
    throw core::InputError(
        "map: expected a file name or a 2-D array of shape (H, W) with True = obstacle, got " +
        std::string(py::str(py::repr(map.get_type()))) +
        (a ? " with " + std::to_string(a.ndim()) + " dimension(s)" : std::string()));
  }
  const int height = static_cast<int>(a.shape(0));
  const int width = static_cast<int>(a.shape(1));
  core::Grid<std::uint8_t> cells(width, height);
  const auto view = a.unchecked<2>();
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) cells(x, y) = view(y, x) ? 1 : 0;
  }
  return {core::OccupancyGrid(cells), "the array map"};
}

py::array_t<bool> to_array(const core::OccupancyGrid& map) {
  py::array_t<bool> out({map.height(), map.width()});
  auto view = out.mutable_unchecked<2>();
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) view(y, x) = map.occupied(x, y);
  }
  return out;
}

// A point argument as the request's numbers; the library checks them.
std::vector<double> to_numbers(const py::object& value, const char* what) {
  try {
    return value.cast<std::vector<double>>();
  } catch (const py::cast_error&) {
    throw core::InputError(std::string(what) + ": expected x,y, a sequence of numbers, got " +
                           std::string(py::str(py::repr(value))));
  }
}

py::array_t<double> to_array(const core::Path& path) {
  py::array_t<double> out({static_cast<py::ssize_t>(path.size()), py::ssize_t{2}});
  auto view = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < path.size(); ++i) {
    view(i, 0) = path[i].x;
    view(i, 1) = path[i].y;
  }
  return out;
}

py::array_t<float> to_array(const core::Grid<float>& grid) {
  py::array_t<float> out({grid.height(), grid.width()});
  std::copy(grid.cells().begin(), grid.cells().end(), out.mutable_data());
  return out;
}

// Loaded generators, one per model file and set of generator options, so that a notebook's
// repeated calls load gen.pt once. A generator runs one prediction at a time (its lock); other
// sources are made per call.
struct CachedSource {
  std::unique_ptr<guided::RegionSource> source;
  std::mutex busy;
};

CachedSource& cached_generator(guided::SourceOptions options) {
  static std::mutex cache_mutex;
  static std::map<std::string, std::unique_ptr<CachedSource>> cache;
  if (options.cgan.model.empty()) {
    options.cgan.model = guided::default_model_path(options.vehicle);
  }
  const guided::CganOptions& c = options.cgan;
  const std::string key =
      c.model + "|" + c.device + "|" + std::to_string(c.samples) + "|" +
      std::to_string(c.mirrored) + "|" + std::to_string(c.dropout) + std::to_string(c.batch_stats) +
      "|" + std::string(core::enum_name(c.reduction)) + "|" + std::string(core::enum_name(c.view)) +
      "|" + (c.threshold ? std::to_string(*c.threshold) : std::string("model"));
  const std::lock_guard<std::mutex> lock(cache_mutex);
  std::unique_ptr<CachedSource>& entry = cache[key];
  if (!entry) {
    auto made = std::make_unique<CachedSource>();
    made->source = guided::make_region_source(options);
    entry = std::move(made);
  }
  return *entry;
}

// A request's cached generator, locked for the call; no source (the library makes its own) for
// any other guidance.
struct SourceLease {
  std::unique_lock<std::mutex> lock;
  guided::RegionSource* source = nullptr;
};

SourceLease lease_source(const guided::PlanRequest& request) {
  SourceLease lease;
  const guided::GuidanceKind kind = guided::spec_of(request.planner).guidance;
  if (kind != guided::GuidanceKind::kCgan) return lease;
  guided::SourceOptions options = guided::source_options(kind, request.guidance);
  options.vehicle = request.vehicle;  // the model for it, and its first robot (plan sets each)
  CachedSource& cached = cached_generator(options);
  lease.lock = std::unique_lock<std::mutex>(cached.busy);
  lease.source = cached.source.get();
  return lease;
}

// Ctrl-C during a plan. Python runs its signal handlers on the main thread under the GIL, which
// a plan releases; so the planner polls them every 50 ms, and a KeyboardInterrupt (or any
// exception a handler raises) ends the run and is raised once it returns.
guided::PlanOutputs interruptible(bool& signalled) {
  guided::PlanOutputs outputs;
  outputs.poll_every_s = 0.05;
  outputs.poll = [&signalled](const planner::Progress&) {
    const py::gil_scoped_acquire acquire;
    if (PyErr_CheckSignals() != 0) signalled = true;  // the exception stays set on this thread
    return signalled;
  };
  return outputs;
}

struct PlanOutput {
  std::string status;
  py::array_t<double> path;
  double length = 0.0;
  std::size_t iterations = 0;
  std::size_t nodes = 0;
  double time_s = 0.0;
  std::optional<planner::Milestone> first_solution;
  std::vector<planner::Milestone> improvements;
  std::optional<double> optimal_length;
  std::optional<py::array_t<float>> region;  // the sampled weight of a guided run
  double guidance_s = 0.0;
  std::vector<std::string> warnings;
  std::string json;                               // the report as `cganrrt plan --json` writes it
  std::optional<py::array_t<double>> path_dense;  // a car's: (M, 4) x, y, yaw, gear
};

// The enum value `value` names, or the command line's message for key `key`.
template <class E>
E enum_arg(const std::string& key, const std::string& value) {
  const auto parsed = core::parse_enum<E>(value);
  if (!parsed) {
    throw core::InputError(key + ": expected one of " + core::enum_choices<E>() + ", got '" +
                           value + "'");
  }
  return *parsed;
}

// The guidance keywords of plan and predict, onto the request.
void set_guidance(guided::GuidanceOptions& g, std::optional<std::string> model, int samples,
                  bool deterministic, const std::string& reduction, std::optional<double> threshold,
                  int region_grow, bool region_connect, bool turning_room) {
  if (model) g.model = *model;
  g.samples = samples;
  g.deterministic = deterministic;
  g.reduction = enum_arg<guided::Reduction>("reduction", reduction);
  g.region_threshold = threshold;
  g.region_grow = region_grow;
  g.region_connect = region_connect;
  g.turning_room = turning_room;
}

// The robot of a request from Python's arguments (checked with the request).
void set_vehicle(planner::Vehicle& v, const std::string& vehicle, double turning_radius,
                 double robot_radius) {
  v.kind = enum_arg<planner::VehicleKind>("vehicle", vehicle);
  v.turning_radius = turning_radius;
  v.robot_radius = robot_radius;
}

PlanOutput plan(const py::object& map_arg, const py::object& start, const py::object& goal,
                const std::string& planner_name, std::uint64_t seed,
                std::optional<std::int64_t> iterations, double time_limit,
                std::optional<double> stop_within, std::optional<std::string> model,
                std::optional<FloatArray> guidance, double guidance_share, double goal_bias,
                double optimum_time_limit, int samples, bool deterministic,
                std::optional<double> threshold, int region_grow, bool region_connect,
                const std::string& vehicle, double turning_radius, double robot_radius,
                bool reference, double goal_radius, double goal_yaw_tolerance,
                const std::string& region_headings, bool turning_room, int heading_bins,
                double reverse_penalty, double gear_change_penalty, double heuristic_weight,
                double region_weight, std::int64_t max_expansions) {
  guided::PlanRequest request;
  request.planner = guided::parse_planner_kind(planner_name);
  request.search.heading_bins = heading_bins;
  request.search.reverse_penalty = reverse_penalty;
  request.search.gear_change_penalty = gear_change_penalty;
  request.search.heuristic_weight = heuristic_weight;
  request.search.region_weight = region_weight;
  request.search.max_expansions = max_expansions;
  request.reference = reference;
  request.tree.goal_radius = goal_radius;
  request.tree.goal_yaw_tolerance = goal_yaw_tolerance;
  set_vehicle(request.vehicle, vehicle, turning_radius, robot_radius);
  request.seed = seed;
  request.iterations = iterations;
  request.time_limit = time_limit;
  request.stop_within = stop_within;
  request.goal_bias = goal_bias;
  request.optimum_time_limit = optimum_time_limit;
  request.guidance.share = guidance_share;
  request.guidance.headings = enum_arg<guided::RegionHeadings>("region_headings", region_headings);
  set_guidance(request.guidance, std::move(model), samples, deterministic, "any", threshold,
               region_grow, region_connect, turning_room);
  request.start = to_numbers(start, "start");
  request.goal = to_numbers(goal, "goal");
  guided::check_request(request);  // before the map is read, as on the command line
  const MapArg map = to_map(map_arg);
  request.map = map.name;

  std::unique_ptr<guided::RegionSource> weight_source;
  if (guidance) {
    // The region brought along, with the planner's own guidance: two sources are refused first.
    guided::SourceOptions brought;
    brought.kind = guided::spec_of(request.planner).guidance;
    brought.weight.emplace();
    guided::check_one_source(brought);
    if (guidance->ndim() != 2 || guidance->shape(0) != map.grid.height() ||
        guidance->shape(1) != map.grid.width()) {
      throw core::InputError(
          "guidance: expected a float array of the map's shape (" +
          std::to_string(map.grid.height()) + ", " + std::to_string(map.grid.width()) + "), got " +
          std::string(py::str(py::repr(py::tuple(py::cast(std::vector<py::ssize_t>(
              guidance->shape(), guidance->shape() + guidance->ndim())))))));
    }
    brought.weight = core::Grid<float>(map.grid.width(), map.grid.height());
    std::copy(guidance->data(), guidance->data() + brought.weight->size(), brought.weight->data());
    weight_source = guided::make_region_source(brought);
  }

  guided::PlanReport report;
  bool signalled = false;
  {
    const py::gil_scoped_release release;
    SourceLease lease = lease_source(request);
    guided::RegionSource* source = weight_source ? weight_source.get() : lease.source;
    report = guided::plan(request, map.grid, source, interruptible(signalled));
  }
  if (signalled) throw py::error_already_set();  // the KeyboardInterrupt

  PlanOutput out;
  const planner::PlanResult& r = report.result;
  out.status = std::string(core::enum_name(r.status));
  // (N, 2): x, y; a car's (N, 3): x, y, yaw in degrees, and its dense path (M, 4): x, y, yaw,
  // gear.
  const std::vector<std::vector<double>> poses = report.path_numbers();
  const auto columns = static_cast<py::ssize_t>(request.start.size());  // checked: 2 or 3
  py::array_t<double> path({static_cast<py::ssize_t>(poses.size()), columns});
  auto view = path.mutable_unchecked<2>();
  for (std::size_t i = 0; i < poses.size(); ++i) {
    for (py::ssize_t c = 0; c < columns; ++c) view(i, c) = poses[i][c];
  }
  out.path = path;
  if (const std::vector<planner::DensePose> dense = report.dense_path(0.5); !dense.empty()) {
    py::array_t<double> d({static_cast<py::ssize_t>(dense.size()), py::ssize_t{4}});
    auto dv = d.mutable_unchecked<2>();
    for (std::size_t i = 0; i < dense.size(); ++i) {
      dv(i, 0) = dense[i].pose.x;
      dv(i, 1) = dense[i].pose.y;
      dv(i, 2) = dense[i].pose.yaw * 180 / 3.14159265358979323846;
      dv(i, 3) = dense[i].gear;
    }
    out.path_dense = d;
  }
  out.length = r.length;
  out.iterations = r.iterations;
  out.nodes = r.nodes;
  out.time_s = r.time_s;
  out.first_solution = r.first_solution;
  out.improvements = r.improvements;
  out.optimal_length = report.optimal_length();
  if (report.region) {
    out.region = to_array(report.region->weight);
    out.guidance_s = report.region->guidance_s;
  }
  for (const std::string& w : report.warnings) {
    out.warnings.push_back(guided::name_fields(w, guided::FieldNaming::kPython));
  }
  out.json = report.to_json();
  return out;
}

py::array_t<float> predict(const py::object& map_arg, const py::object& start,
                           const py::object& goal, std::optional<std::string> model, int samples,
                           std::uint64_t seed, bool deterministic, const std::string& reduction,
                           std::optional<double> threshold, int region_grow, bool region_connect,
                           const std::string& vehicle, double turning_radius, double robot_radius,
                           bool turning_room) {
  guided::PlanRequest request;
  request.planner = guided::PlannerKind::kCganRrtStar;
  set_vehicle(request.vehicle, vehicle, turning_radius, robot_radius);
  request.seed = seed;
  set_guidance(request.guidance, std::move(model), samples, deterministic, reduction, threshold,
               region_grow, region_connect, turning_room);
  request.start = to_numbers(start, "start");
  request.goal = to_numbers(goal, "goal");
  guided::check_request(request);
  const MapArg map = to_map(map_arg);
  request.map = map.name;
  guided::Region region;
  {
    const py::gil_scoped_release release;
    SourceLease lease = lease_source(request);
    region = guided::predict_region(request, map.grid, lease.source);
  }
  return to_array(region.weight);
}

// The connectivity test over a dataset's splits (cganrrt eval), as eval.json's dict, with
// maps.jsonl's rows as its "maps".
py::object evaluate(const std::string& data, const std::string& guidance,
                    std::optional<std::string> model, std::vector<std::string> splits, int limit,
                    std::uint64_t seed, std::size_t rrt_iterations, int samples, bool deterministic,
                    std::optional<double> threshold, int region_grow, bool turning_room) {
  evaluation::EvalRequest request;
  request.data = data;
  request.guidance = enum_arg<evaluation::EvalRegion>("guidance", guidance);
  request.splits = std::move(splits);
  request.limit = limit;
  request.seed = seed;
  request.rrt_iterations = rrt_iterations;
  set_guidance(request.options, std::move(model), samples, deterministic, "any", threshold,
               region_grow, true, turning_room);
  std::string json;
  std::string maps;
  {
    const py::gil_scoped_release release;
    const evaluation::EvalReport report = evaluation::evaluate(request);
    json = report.to_json();
    maps = report.maps_jsonl();
  }
  const py::object loads = py::module_::import("json").attr("loads");
  py::dict out = loads(json);
  py::list rows;
  for (std::size_t at = 0, end; (end = maps.find('\n', at)) != std::string::npos; at = end + 1) {
    rows.append(loads(maps.substr(at, end - at)));
  }
  out["maps"] = rows;
  return std::move(out);
}

// The threshold sweep of cganrrt calibrate, as calibrate.json's dict; with `out`, the model
// with the chosen threshold is written there too.
py::object calibrate(const std::string& model, const std::string& data,
                     std::optional<std::string> out, const std::string& split, int limit,
                     std::optional<std::vector<double>> thresholds, const std::string& rule,
                     double max_area_ratio, std::uint64_t seed, int samples, bool mirrored) {
  evaluation::CalibrateRequest request;
  request.model = model;
  request.data = data;
  request.split = split;
  request.limit = limit;
  if (thresholds) request.thresholds = *thresholds;
  request.rule = enum_arg<evaluation::CalibrationRule>("rule", rule);
  request.max_area_ratio = max_area_ratio;
  request.seed = seed;
  request.samples = samples;
  request.mirrored = mirrored;
  if (out) core::check_writable(*out);
  std::string json;
  {
    const py::gil_scoped_release release;
    const evaluation::CalibrateReport report = evaluation::calibrate(request);
    if (out) report.write_model(*out);
    json = report.to_json();
  }
  return py::module_::import("json").attr("loads")(json);
}

py::tuple optimum(const py::object& map_arg, const py::object& start, const py::object& goal,
                  double time_limit) {
  if (!(time_limit > 0)) {
    throw core::InputError("time_limit: expected a positive number of seconds, got " +
                           std::to_string(time_limit));
  }
  guided::PlanRequest request;
  request.planner = guided::PlannerKind::kExact;
  request.start = to_numbers(start, "start");
  request.goal = to_numbers(goal, "goal");
  guided::check_request(request);
  const MapArg map = to_map(map_arg);
  const planner::Problem problem{{request.start[0], request.start[1]},
                                 {request.goal[0], request.goal[1]}};
  core::check_point_on_map(map.grid, problem.start.point(), "start", map.name);
  core::check_point_on_map(map.grid, problem.goal.point(), "goal", map.name);
  planner::OptimalPath best;
  {
    const py::gil_scoped_release release;
    planner::OptimumBudget budget;
    budget.seconds = time_limit;
    best = planner::shortest_path(map.grid, problem.start.point(), problem.goal.point(), budget);
  }
  if (best.over_budget) {
    throw core::InputError("the exact optimum was not found within time_limit " +
                           std::to_string(time_limit) + " s on this map (" +
                           std::to_string(best.corners) + " obstacle corners); raise it");
  }
  return py::make_tuple(best.length, to_array(best.path));
}

}  // namespace
}  // namespace cganrrt::python

PYBIND11_MODULE(cganrrt, m) {
  using namespace cganrrt;
  using namespace cganrrt::python;
  namespace pa = pybind11::literals;
  using pa::operator""_a;
  m.doc() =
      "cganrrt: learned sampling-based path planning (CGAN-RRT*). Maps are (H, W) bool arrays, "
      "True = obstacle; points are (x, y) in pixels, x = column, origin at the top-left corner.";

  static py::exception<core::InputError> input_error(m, "InputError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const core::InputError& e) {
      const std::string message = guided::name_fields(e.what(), guided::FieldNaming::kPython);
      PyErr_SetString(input_error.ptr(), message.c_str());
    } catch (const core::ConfigError& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    }
  });

  std::vector<std::string> planners;
  for (const auto& [kind, name] : enum_names(guided::PlannerKind{})) planners.emplace_back(name);
  m.attr("PLANNERS") = py::tuple(py::cast(planners));

  py::class_<planner::Milestone>(m, "Milestone", "The first solution or a later improvement")
      .def_readonly("time_s", &planner::Milestone::time_s)
      .def_readonly("iteration", &planner::Milestone::iteration)
      .def_readonly("nodes", &planner::Milestone::nodes)
      .def_readonly("length", &planner::Milestone::length)
      .def("__repr__", [](const planner::Milestone& s) {
        return "Milestone(length=" + std::to_string(s.length) +
               ", time_s=" + std::to_string(s.time_s) +
               ", iteration=" + std::to_string(s.iteration) + ")";
      });

  py::class_<PlanOutput>(m, "PlanResult", "One planning run")
      .def_readonly("status", &PlanOutput::status, "solved, timeout, invalid_start or invalid_goal")
      .def_readonly("path", &PlanOutput::path,
                    "float64 (N, 2), start first, goal last; a car's (N, 3): x, y, yaw in "
                    "degrees")
      .def_readonly("path_dense", &PlanOutput::path_dense,
                    "a car's path every 0.5 px of arc or less, float64 (M, 4): x, y, yaw in "
                    "degrees, gear (+1 forward, -1 reverse); None for the point robot")
      .def_readonly("length", &PlanOutput::length)
      .def_readonly("iterations", &PlanOutput::iterations)
      .def_readonly("nodes", &PlanOutput::nodes)
      .def_readonly("time_s", &PlanOutput::time_s,
                    "planning time, the region's time included for guided runs")
      .def_readonly("first_solution", &PlanOutput::first_solution)
      .def_readonly("improvements", &PlanOutput::improvements)
      .def_readonly("optimal_length", &PlanOutput::optimal_length,
                    "the exact optimum, None when it was not found within 10 s or for a car")
      .def_readonly("region", &PlanOutput::region,
                    "float32 (H, W) sampling weight of a guided run, else None")
      .def_readonly("guidance_s", &PlanOutput::guidance_s)
      .def_readonly("warnings", &PlanOutput::warnings, "what a user should know, as lines")
      .def_readonly("json", &PlanOutput::json,
                    "the run's record, the JSON text `cganrrt plan --json` writes")
      .def("__repr__", [](const PlanOutput& r) {
        return "PlanResult(status='" + r.status + "', length=" + std::to_string(r.length) +
               ", iterations=" + std::to_string(r.iterations) +
               ", nodes=" + std::to_string(r.nodes) + ", time_s=" + std::to_string(r.time_s) + ")";
      });

  m.def(
      "load_map",
      [](const py::object& path) {
        const MapArg map = to_map(py::str(py::module_::import("os").attr("fspath")(path)));
        return to_array(map.grid);
      },
      "path"_a,
      "A map file (PNG/JPEG image, ROS map_server YAML, MovingAI .map) as a bool (H, W) array, "
      "True = obstacle");
  m.def("plan", &plan, "map"_a, "start"_a, "goal"_a, py::kw_only(), "planner"_a = "rrtstar",
        "seed"_a = 1, "iterations"_a = py::none(), "time_limit"_a = 30.0,
        "stop_within"_a = py::none(), "model"_a = py::none(), "guidance"_a = py::none(),
        "guidance_share"_a = 0.5, "goal_bias"_a = 0.0,
        "optimum_time_limit"_a = planner::kPlanOptimumSeconds, "samples"_a = 1,
        "deterministic"_a = false, "threshold"_a = py::none(),
        "region_grow"_a = guided::kValidatedGrowPx, "region_connect"_a = true,
        "vehicle"_a = "holonomic", "turning_radius"_a = planner::Vehicle{}.turning_radius,
        "robot_radius"_a = planner::Vehicle{}.robot_radius, "reference"_a = false,
        "goal_radius"_a = planner::PlannerConfig{}.goal_radius,
        "goal_yaw_tolerance"_a = planner::PlannerConfig{}.goal_yaw_tolerance,
        "region_headings"_a = "own", "turning_room"_a = true,
        "heading_bins"_a = planner::SearchConfig{}.heading_bins,
        "reverse_penalty"_a = planner::SearchConfig{}.reverse_penalty,
        "gear_change_penalty"_a = planner::SearchConfig{}.gear_change_penalty,
        "heuristic_weight"_a = planner::SearchConfig{}.heuristic_weight,
        "region_weight"_a = planner::SearchConfig{}.region_weight,
        "max_expansions"_a = planner::SearchConfig{}.max_expansions,
        "Plan on a map (an array or a file) through the library's plan request, with the command "
        "line's ranges and messages. planner: one of PLANNERS ('exact' returns the exact "
        "optimum); stop_within: stop within "
        "this many percent of the exact optimum; model: gen.pt for the cgan planners (default: "
        "the bundled model or $CGANRRT_MODEL); guidance: a float (H, W) sampling weight of your "
        "own for rrt, rrtstar or informed-rrtstar, drawn from with probability guidance_share; "
        "reference: a car also gets the reference "
        "search's path length (an upper bound of the optimum) as the JSON's reference_cost; "
        "region_headings: a "
        "car's headings in the region, 'own' (the region's own, else flow), 'flow' (the region's "
        "way to the goal) or 'uniform'; turning_room: a car's region also holds its turning "
        "circles at start and "
        "goal; heading_bins, reverse_penalty, gear_change_penalty, heuristic_weight, "
        "region_weight, max_expansions: the hybrid-astar planners' search.");
  m.def("predict", &predict, "map"_a, "start"_a, "goal"_a, py::kw_only(), "model"_a = py::none(),
        "samples"_a = 1, "seed"_a = 1, "deterministic"_a = false, "reduction"_a = "any",
        "threshold"_a = py::none(), "region_grow"_a = guided::kValidatedGrowPx,
        "region_connect"_a = true, "vehicle"_a = "holonomic",
        "turning_radius"_a = planner::Vehicle{}.turning_radius,
        "robot_radius"_a = planner::Vehicle{}.robot_radius, "turning_room"_a = true,
        "The generator's region as the planner samples it: float32 (H, W) weight, 0 = never "
        "sampled (the same as `cganrrt plan --heatmap` for the same seed and options; a car model "
        "takes the car and start and goal poses as plan does). "
        "threshold: the probability head's region threshold (default: the one in gen.pt).");
  m.def("evaluate", &evaluate, "data"_a, py::kw_only(), "guidance"_a = "cgan",
        "model"_a = py::none(), "splits"_a = std::vector<std::string>{"test_seen", "test_unseen"},
        "limit"_a = 0, "seed"_a = 1, "rrt_iterations"_a = 20000, "samples"_a = 1,
        "deterministic"_a = false, "threshold"_a = py::none(),
        "region_grow"_a = guided::kValidatedGrowPx, "turning_room"_a = true,
        "The paper's connectivity test and the region scores over a dataset's splits, as "
        "`cganrrt eval` writes them (its eval.json as a dict, and under 'maps' its maps.jsonl: "
        "each map's scores). guidance: 'cgan' (the generator, model or the bundled one), "
        "'corridor' (the classical baseline), 'corridor-se2' (on a car dataset, the heading-aware "
        "corridor), 'truth' (the dataset's own truth, shaped as the generator's region) or 'free' "
        "(the whole free space, the ceiling of any region).");
  m.def("calibrate", &calibrate, "model"_a, "data"_a, py::kw_only(), "out"_a = py::none(),
        "split"_a = "val", "limit"_a = 0, "thresholds"_a = py::none(), "rule"_a = "connectivity",
        "max_area_ratio"_a = 1.5, "seed"_a = 1, "samples"_a = 1, "mirrored"_a = false,
        "A probability-head model's region threshold swept on a dataset split, as `cganrrt "
        "calibrate` does (its calibrate.json as a dict; 'chosen' is the threshold kept, absent "
        "when none keeps the region within max_area_ratio x the truth's area). out: also write "
        "the model with the chosen threshold there (ValueError when none was chosen).");
  m.def("optimum", &optimum, "map"_a, "start"_a, "goal"_a, py::kw_only(),
        "time_limit"_a = planner::kPlanOptimumSeconds,
        "The exact shortest collision-free path: (length, float64 (N, 2) path); (inf, empty) "
        "when the goal cannot be reached.");
}
