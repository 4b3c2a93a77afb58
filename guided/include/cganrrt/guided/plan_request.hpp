#pragma once

// One planning request and its report: what every front end (the command line, Python, a C++
// program) fills in and gets back. The library owns the ranges, the messages and the order of the
// checks, so the same bad input reads the same everywhere; a front end only maps its arguments.
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "cganrrt/core/config.hpp"
#include "cganrrt/core/map_io.hpp"
#include "cganrrt/core/occupancy.hpp"
#include "cganrrt/guided/guided_planner.hpp"
#include "cganrrt/guided/region.hpp"
#include "cganrrt/guided/sources.hpp"
#include "cganrrt/planner/optimum.hpp"
#include "cganrrt/planner/tree_planner.hpp"

namespace cganrrt::guided {

// What start and goal are measured in: map pixels, or metres in a ROS map's frame.
enum class Frame { kPixel, kWorld };
constexpr std::array<std::pair<Frame, std::string_view>, 2> enum_names(Frame) {
  return {{{Frame::kPixel, "pixel"}, {Frame::kWorld, "world"}}};
}

// How a region is made (the cgan and corridor planners, or a region brought along) and shaped.
struct GuidanceOptions {
  std::string model;  // gen.pt; empty: the bundled model (or $CGANRRT_MODEL)
  std::string device = "cpu";
  int samples = 1;                // generator samples (dropout noise) merged per prediction
  bool mirrored_samples = false;  // sample i runs on the i-th mirror image of the input
  Reduction reduction = Reduction::kAny;
  ViewMode model_view = ViewMode::kReduced;
  std::optional<double> region_threshold;  // unset: the model's own (gen.pt)
  // Model pixels the generator's region grows through free space (chosen on validation maps).
  int region_grow = kValidatedGrowPx;
  bool region_connect = true;  // bridge a region that does not join start and goal
  // A car's region holds its turning room at start and goal (add_turning_room).
  bool turning_room = true;
  double corridor_slack = CorridorOptions{}.slack;
  bool deterministic = false;  // dropout and batch statistics off when predicting
  std::string file;            // a region of your own: an 8-bit grayscale PNG of the map's size
  double share = 0.5;          // share of samples drawn from the region
  InferenceMode inference = InferenceMode::kBefore;
  RegionHeadings headings = RegionHeadings::kOwn;  // a car's

  template <class A>
  void serialize(A& a) {
    a.visit("model", model);
    a.visit("device", device);
    a.visit("samples", samples, core::between(1, 64));
    a.visit("mirrored_samples", mirrored_samples);
    a.visit("reduction", reduction);
    a.visit("model_view_mode", model_view);
    a.visit("region_threshold", region_threshold, core::between(0.01, 0.99));
    a.visit("region_grow", region_grow, core::between(0, 64));
    a.visit("region_connect", region_connect);
    a.visit("turning_room", turning_room);
    a.visit("corridor_slack", corridor_slack, core::between(0, 10));
    a.visit("deterministic", deterministic);
    a.visit("guidance", file);
    a.visit("guidance_share", share, core::between(0, 1));
    a.visit("inference", inference);
    a.visit("region_headings", headings);
  }
};

// The ranges of `options` (core::LimitChecker) and their combinations. Throws core::InputError.
void check_guidance(const GuidanceOptions& options);
// The region source `kind` names with these options.
SourceOptions source_options(GuidanceKind kind, const GuidanceOptions& options);
// Growth (the generator's regions only: it corrects their habit of missing obstacle corners) and
// bridging.
RegionShaping region_shaping(GuidanceKind kind, const GuidanceOptions& options);

// The iteration budgets of a request that names none. A car's iteration costs about ten times a
// point's (steering curves and footprint checks, and more neighbours to rewire), so its budget
// ends in about 2 s on one core rather than 20.
inline constexpr std::int64_t kPointIterations = 200000;
inline constexpr std::int64_t kCarIterations = 50000;

// Everything one planning run is configured by. Its fields are flat, so a message names the key
// a user typed ("iterations: expected a number >= 1, got 0").
struct PlanRequest {
  std::string map;  // a map file; for a map already in memory, its name in messages
  Frame frame = Frame::kPixel;
  // x, y: pixels (x = column) or, in the world frame, metres; a car adds its yaw in degrees (from
  // +x toward +y in pixels, so the heading is (cos, sin) there; counterclockwise in the world).
  std::vector<double> start;
  std::vector<double> goal;
  planner::Vehicle vehicle;  // the point robot, or a car
  PlannerKind planner = PlannerKind::kRrtStar;
  planner::PlannerConfig tree;  // step size, goal radius, rewiring
  // The hybrid-astar planners' search: heading bins, penalties, weight, its expansion budget
  // (iterations bound the tree that refines its path).
  planner::SearchConfig search;
  GuidanceOptions guidance;
  double goal_bias = 0.0;  // share of samples that are the goal itself, until the first solution
  UniformKind uniform = UniformKind::kFree;
  std::uint64_t seed = 1;                  // the tree's samples and the generator's dropout noise
  std::optional<std::int64_t> iterations;  // unset: kPointIterations, or kCarIterations for a car
  // Seconds for the whole run: reading the map, the optimum, the region and the planner. A step
  // that cannot be cut short (reading the map, predicting the region) finishes; the planner then
  // stops at once.
  double time_limit = 30.0;
  std::optional<double> stop_within;  // stop once within this many percent of the exact optimum
  double optimum_time_limit = planner::kPlanOptimumSeconds;
  // A car: also run the reference search (planner::reference_search, within optimum_time_limit)
  // for a reference cost; the point robot's reference is always its exact optimum.
  bool reference = false;

  template <class A>
  void serialize(A& a) {
    a.visit("map", map);
    a.visit("frame", frame);
    a.visit("start", start);
    a.visit("goal", goal);
    a.visit("vehicle", vehicle);
    a.visit("planner", planner);
    a.visit("config", tree);
    a.visit("search", search);
    guidance.serialize(a);
    a.visit("goal_bias", goal_bias, core::between(0, 0.99));
    a.visit("uniform", uniform);
    a.visit("seed", seed);
    a.visit("iterations", iterations, core::at_least(1));
    a.visit("time_limit", time_limit, core::positive());
    a.visit("stop_within", stop_within, core::non_negative());
    a.visit("optimum_time_limit", optimum_time_limit, core::positive());
    a.visit("reference", reference);
  }
};

// The checks of a request that need no map, in the order plan() makes them: every range (core::
// LimitChecker), start and goal given as two finite numbers each, one guidance source. Throws
// core::InputError.
void check_request(const PlanRequest& request);

// What a front end wants kept beyond the report's own fields.
struct PlanOutputs {
  bool tree_edges = false;  // PlanReport::tree_edges, for a picture
  // Memory the front end's own outputs take per map pixel (a picture), added to the up-front
  // memory check.
  std::uint64_t extra_bytes_per_pixel = 0;
  // Called by the planner's loop with its progress about every poll_every_s seconds (see
  // planner::polled): a front end prints progress from it, and returns true to end the run
  // (Ctrl-C). The run then ends with status kInterrupted and its best path so far.
  std::function<bool(const planner::Progress&)> poll;
  double poll_every_s = 0.1;
};

// One run: the request as resolved, the problem in pixels, the exact optimum, the region and the
// planner's result, with every time. Results as data: to_json() is `cganrrt plan --json`'s file.
struct PlanReport {
  PlanRequest request;
  // The map planned on, when plan() read it from request.map (null for a map passed in).
  std::shared_ptr<const core::OccupancyGrid> map;
  int map_width = 0;
  int map_height = 0;
  planner::Problem problem;  // in pixels
  std::optional<core::WorldFrame> frame;
  planner::OptimalPath optimum;
  double optimum_time_s = 0.0;
  planner::PlanResult result;
  std::string termination;  // the stop rule, as words
  std::optional<Region> region;
  bool region_empty = false;  // the region had no mass: the run sampled uniformly
  std::size_t guided_from_iteration = 0;
  std::string guidance;       // the region source, as words
  double model_load_s = 0.0;  // loading gen.pt with a warm-up prediction; not in the run's times
  // Opening LibTorch (gan::torch_backend), before model_load_s, the first time a process uses a
  // model; 0 after that. Not in the run's times.
  double libtorch_load_s = 0.0;
  std::vector<core::Segment> tree_edges;  // with PlanOutputs::tree_edges (a car's as short chords)
  std::vector<std::string> warnings;      // what a user should know (printed by the front ends)
  // What the path's length is measured against: the exact optimum for the point robot; for a
  // car with request.reference, the reference search's path length, a drivable path's and so at
  // least the optimum; none otherwise.
  std::optional<double> reference_cost;
  std::string reference_source;
  double reference_s = 0.0;  // the reference search's time

  bool solved() const { return result.status == planner::PlanStatus::kSolved; }
  // The region's pixel count with positive weight (0 without a region).
  std::size_t region_px() const;
  // The length of this robot's exact optimum, when known: the point robot's 2-D optimum, found
  // within its time limit; none for a car, for which that is only a lower bound.
  std::optional<double> optimal_length() const;
  // Each pose of the path as to_json() writes it: x, y and, for a car, its yaw in degrees.
  std::vector<std::vector<double>> path_numbers() const;
  std::string to_json() const;
  // A car's path (solved, or the best so far of an interrupted run) every `spacing` px of arc
  // (or less), a pose at every cusp; empty for the point robot or without a path.
  std::vector<planner::DensePose> dense_path(double spacing = 0.5) const;
};

// The whole flow of one planning run: the request's checks, the map (request.map; a ROS YAML also
// gives the world frame), start and goal on it, the memory check, the exact optimum and
// reachability, the stop rule, the region and the planner. "No path within the budget" is a status
// in the report; bad input is a core::InputError whose message names the value and the fix.
PlanReport plan(const PlanRequest& request, const PlanOutputs& outputs = {});
// The same on a map already in memory (the pixel frame only; request.map names it in messages).
// `source`, when not null, replaces the region source the request names (a front end's cached
// generator); it must match the planner's guidance kind.
PlanReport plan(const PlanRequest& request, const core::OccupancyGrid& map,
                RegionSource* source = nullptr, const PlanOutputs& outputs = {});

// The shaped region a cgan planner of this request would sample from, without planning.
Region predict_region(const PlanRequest& request, const core::OccupancyGrid& map,
                      RegionSource* source = nullptr);

}  // namespace cganrrt::guided
