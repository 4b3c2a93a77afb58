#include "plan_command.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <numeric>
#include <optional>

#include "cganrrt/core/config.hpp"
#include "cganrrt/core/error.hpp"
#include "cganrrt/core/files.hpp"
#include "cganrrt/core/render.hpp"
#include "cganrrt/guided/field_names.hpp"
#include "cganrrt/guided/plan_request.hpp"
#include "cli_checks.hpp"
#include "interrupt.hpp"
#include "model_options.hpp"
#include "plan_picture.hpp"
#include "point_arg.hpp"

namespace cganrrt::apps {
namespace {

// The command line's own options; everything else maps onto the library's request.
struct PlanOptions {
  guided::PlanRequest request;
  std::string start;
  std::string goal;
  std::string planner = "rrtstar";
  std::string config;
  std::string json;
  std::string image;
  int image_scale = 3;
  std::string heatmap;
  bool quiet = false;
  // Over the --config file's planner section.
  std::optional<double> goal_radius;
  std::optional<double> goal_yaw_tolerance;
};

// A file with an optional `planner:` section (see PlannerConfig).
struct PlanFileConfig {
  planner::PlannerConfig planner;
  template <class A>
  void serialize(A& a) {
    a.visit("planner", planner);
  }
};

void log_report(const guided::PlanReport& report, const std::string& planner_name) {
  for (const std::string& w : report.warnings) {
    spdlog::warn("{}", guided::name_fields(w, guided::FieldNaming::kCommandLine));
  }
  const planner::OptimalPath& optimum = report.optimum;
  if (!optimum.over_budget) {
    spdlog::info("map {}x{}, exact optimum {:.3f} px ({} corners, {:.1f} ms)", report.map_width,
                 report.map_height, optimum.length, optimum.corners, report.optimum_time_s * 1e3);
  }
  if (report.region) {
    const guided::Region& region = *report.region;
    spdlog::info(
        "{}: region of {:.0f} px in {:.1f} ms{}{}", report.guidance,
        std::accumulate(region.weight.cells().begin(), region.weight.cells().end(), 0.0),
        region.guidance_s * 1e3,
        region.bridge_px > 0 ? fmt::format(", bridged by {} px", region.bridge_px) : std::string(),
        report.request.guidance.inference == guided::InferenceMode::kOverlap
            ? fmt::format(", while planning (guided from iteration {})",
                          report.guided_from_iteration)
            : std::string());
  }
  const planner::PlanResult& result = report.result;
  if (report.solved()) {
    const std::string above =
        optimum.over_budget || optimum.length <= 0
            ? std::string("optimum unknown")
            : fmt::format("{:.2f}% above {}", 100 * (result.length / optimum.length - 1),
                          report.optimal_length() ? "optimum" : "the point robot's optimum");
    spdlog::info(
        "{}: solved, length {:.3f} ({}), {} iterations, {} nodes, "
        "{:.3f} s; first solution {:.3f} at {:.4f} s",
        planner_name, result.length, above, result.iterations, result.nodes, result.time_s,
        result.first_solution->length, result.first_solution->time_s);
  } else {
    spdlog::warn("{}: {} after {} iterations and {:.3f} s{}", planner_name,
                 core::enum_name(result.status), result.iterations, result.time_s,
                 result.path.empty() ? std::string()
                                     : fmt::format("; best length so far {:.3f}", result.length));
  }
  if (result.search) {
    const planner::SearchStats& st = *result.search;
    spdlog::info("search: {} expansions, {} analytic tries; heuristic {:.1f} ms, search {:.1f} ms",
                 st.expansions, st.analytic_tries, st.heuristic_s * 1e3, st.search_s * 1e3);
  }
}

int run_plan(PlanOptions o) {
  guided::PlanRequest& request = o.request;
  request.planner = guided::parse_planner_kind(o.planner);
  if (!o.config.empty()) {
    request.tree = core::ConfigReader::read_file<PlanFileConfig>(o.config).planner;
  }
  if (o.goal_radius) request.tree.goal_radius = *o.goal_radius;
  if (o.goal_yaw_tolerance) request.tree.goal_yaw_tolerance = *o.goal_yaw_tolerance;
  request.start = parse_pose(o.start, "--start");
  request.goal = parse_pose(o.goal, "--goal");
  // Every output can be written, and none replaces an input or another output.
  const bool json_to_stdout = o.json == "-";
  if (!o.json.empty() && !json_to_stdout) core::check_writable(o.json);
  if (!o.image.empty()) core::check_writable(o.image);
  if (!o.heatmap.empty()) core::check_writable(o.heatmap);
  core::check_distinct_paths(
      {{"--map", request.map}, {"--config", o.config}, {"--guidance", request.guidance.file}},
      {{"--json", o.json}, {"--image", o.image}, {"--heatmap", o.heatmap}});

  guided::PlanOutputs outputs;
  outputs.tree_edges = !o.image.empty();
  if (!o.image.empty()) {
    // The picture: 3 bytes per picture pixel, image_scale^2 picture pixels per map pixel (the
    // map's size is not known before it is read; the library adds this per map pixel).
    outputs.extra_bytes_per_pixel = 3 * static_cast<std::uint64_t>(o.image_scale * o.image_scale);
  }
  // A run longer than a second prints its progress once a second; Ctrl-C ends it with its best
  // path so far, which is written as usual.
  using Clock = std::chrono::steady_clock;
  Clock::time_point next_line = Clock::now() + std::chrono::seconds(1);
  outputs.poll = [&](const planner::Progress& p) {
    if (!o.quiet && p.iterations > 0 && Clock::now() >= next_line) {
      next_line = Clock::now() + std::chrono::seconds(1);
      spdlog::info(
          "{}: {} iterations, {} nodes, best length {}, {:.1f} s", o.planner, p.iterations, p.nodes,
          std::isfinite(p.best_cost) ? fmt::format("{:.3f}", p.best_cost) : "none yet", p.seconds);
    }
    return interrupted();
  };
  const guided::PlanReport report = [&] {
    const InterruptScope polled_while_planning;
    return with_typed_names([&] { return guided::plan(request, outputs); });
  }();
  log_report(report, o.planner);

  if (json_to_stdout) {
    std::cout << report.to_json() << std::flush;
  } else if (!o.json.empty()) {
    core::write_file_atomic(o.json, report.to_json());
  }
  if (!o.heatmap.empty()) {
    std::vector<std::uint8_t> gray(static_cast<std::size_t>(report.map_width) * report.map_height,
                                   0);
    if (report.region) {
      for (std::size_t i = 0; i < gray.size(); ++i) {
        gray[i] =
            static_cast<std::uint8_t>(255.0f * std::min(1.0f, report.region->weight.cells()[i]));
      }
    } else {
      spdlog::warn("--heatmap: {} samples uniformly; the heatmap is all zero", o.planner);
    }
    core::save_gray_png(o.heatmap, report.map_width, report.map_height, gray);
  }
  if (!o.image.empty()) write_plan_picture(o.image, *report.map, report, o.image_scale);
  if (report.result.status == planner::PlanStatus::kInterrupted) return kExitInterrupted;
  return report.solved() ? 0 : 3;
}

}  // namespace

void setup_plan_command(CLI::App& app) {
  auto options = std::make_shared<PlanOptions>();
  guided::PlanRequest& r = options->request;
  CLI::App* cmd = app.add_subcommand("plan", "Plan a path on one map and report the run");
  cmd->add_option("--map", r.map, "Map: PNG/JPEG image, ROS map YAML, or MovingAI .map")
      ->required();
  cmd->add_option("--start", options->start,
                  "Start X,Y: pixels (x = column) or, with --frame world, metres; a car's start "
                  "pose X,Y,YAW with the yaw in degrees (from +x toward +y in pixels, "
                  "counterclockwise in the world frame)")
      ->required();
  cmd->add_option("--goal", options->goal, "Goal X,Y or X,Y,YAW (as --start)")->required();
  cli::add_enum_option(*cmd, "--vehicle", r.vehicle.kind,
                       "The robot: holonomic (a point, any-angle motion), dubins (a car driving "
                       "forward only) or reeds-shepp (a car with reverse)");
  cmd->add_option("--turning-radius", r.vehicle.turning_radius,
                  "A car's minimum turning radius in pixels")
      ->capture_default_str()
      ->check(cli::number());
  cmd->add_option("--robot-radius", r.vehicle.robot_radius,
                  "A car's footprint, a disc of this radius in pixels")
      ->capture_default_str()
      ->check(cli::number());
  cmd->add_option("--goal-radius", options->goal_radius,
                  "A node this close to the goal (px) tries the exact connection to it (default "
                  "3; over --config)")
      ->check(cli::number());
  cmd->add_option("--goal-yaw-tolerance", options->goal_yaw_tolerance,
                  "A car: a node within --goal-radius whose heading is within this many degrees "
                  "of the goal's reaches the goal as it is (default 0: a path ends exactly at the "
                  "goal pose; over --config)")
      ->check(cli::number());
  cmd->add_option("--heading-bins", r.search.heading_bins,
                  "hybrid-astar planners: heading bins of the search's cells")
      ->capture_default_str()
      ->check(cli::integer());
  cmd->add_option("--reverse-penalty", r.search.reverse_penalty,
                  "hybrid-astar planners: cost per px of reverse driving (>= 1; 1: length only)")
      ->capture_default_str()
      ->check(cli::number());
  cmd->add_option("--gear-change-penalty", r.search.gear_change_penalty,
                  "hybrid-astar planners: cost (px) of every change between forward and reverse")
      ->capture_default_str()
      ->check(cli::number());
  cmd->add_option("--heuristic-weight", r.search.heuristic_weight,
                  "hybrid-astar planners: f = g + WEIGHT h; 1 is A* (the search's shortest path), "
                  "more expands less for paths up to WEIGHT times longer")
      ->capture_default_str()
      ->check(cli::number());
  cmd->add_option("--region-weight", r.search.region_weight,
                  "hybrid-astar with a region (cgan-, corridor-hybrid-astar, --guidance): the "
                  "heuristic's weight outside the region")
      ->capture_default_str()
      ->check(cli::number());
  cmd->add_option("--max-expansions", r.search.max_expansions,
                  "hybrid-astar planners: the search's expansion budget (--iterations bound the "
                  "tree that refines its path)")
      ->capture_default_str()
      ->check(cli::integer());
  cmd->add_flag("--reference", r.reference,
                "A car: also run the reference search (a fine Hybrid-A* to its optimum, within "
                "--optimum-time-limit) for a reference cost, a drivable path's length; the "
                "JSON's reference_cost, beside the point robot's exact one");
  cli::add_enum_option(*cmd, "--frame", r.frame,
                       "pixel: --start/--goal in pixels; world: in metres in a ROS map's frame "
                       "(its YAML's origin and resolution); the JSON then adds path_world and "
                       "length_world");
  cmd->add_option("--planner", options->planner,
                  core::enum_choices<guided::PlannerKind>() +
                      " (exact: the exact any-angle optimum itself, the planner to use on 2-D "
                      "maps; hybrid-astar: a car's Hybrid-A* search, the car's first pick; "
                      "hybrid-astar-rrtstar: its path, then RRT* improving it; cgan-, "
                      "corridor-hybrid-astar: the search preferring the region's poses)")
      ->capture_default_str();
  add_model_options(*cmd, r.guidance);
  cmd->add_option(
      "--guidance", r.guidance.file,
      "Bring your own region: an 8-bit grayscale PNG of the map's size (0 = never "
      "sampled, otherwise the weight) guides rrt, rrtstar or informed-rrtstar, and weighs "
      "hybrid-astar's heuristic as --region-weight says");
  cmd->add_option("--guidance-share", r.guidance.share,
                  "Share of samples drawn from the region (cgan, corridor or --guidance)")
      ->capture_default_str()
      ->check(cli::number());
  cmd->add_option(
         "--goal-bias", r.goal_bias,
         "Share of samples that are the goal itself, until the first solution (OMPL's RRT* uses "
         "0.05)")
      ->capture_default_str()
      ->check(cli::number());
  cmd->add_option("--heatmap", options->heatmap,
                  "Write the sampling weight map (8-bit grayscale PNG, 0 = never sampled)")
      ->check(cli::file_name());
  cmd->add_flag("--quiet", options->quiet,
                "No progress lines (a plan that runs longer than a second prints one each second "
                "on stderr: iterations, nodes, best length)");
  cmd->add_flag("--deterministic", r.guidance.deterministic,
                "Predict with dropout and batch statistics off (the paper keeps them on)");
  cli::add_enum_option(*cmd, "--inference", r.guidance.inference,
                       "before: predict, then plan (the paper; repeatable); overlap: plan with "
                       "uniform samples while the generator runs on a second core, guided once "
                       "it is ready (faster; not repeatable)");
  cli::add_enum_option(*cmd, "--uniform", r.uniform,
                       "The uniform samples: over the free space, or over the whole map box with "
                       "obstacles (as OMPL samples)");
  cmd->add_option("--config", options->config, "YAML file with a planner: section");
  cmd->add_option("--seed", r.seed, "Random seed")->capture_default_str();
  cmd->add_option_function<std::int64_t>(
         "--iterations", [&r](std::int64_t n) { r.iterations = n; },
         "Iteration budget (default: " + std::to_string(guided::kPointIterations) +
             " for the point robot, " + std::to_string(guided::kCarIterations) +
             " for a car, about 2 s)")
      ->check(cli::integer());
  cmd->add_option("--time-limit", r.time_limit, "Time budget in seconds")
      ->capture_default_str()
      ->check(cli::number());
  cmd->add_option_function<double>(
         "--stop-within", [&r](double pct) { r.stop_within = pct; },
         "Stop once the path is within PCT percent of the exact optimum")
      ->check(cli::number());
  cmd->add_option("--json", options->json,
                  "Write the run's record as JSON (- : to standard output)")
      ->check(cli::file_name());
  cmd->add_option("--optimum-time-limit", r.optimum_time_limit,
                  "Seconds for the exact optimum; beyond it, plan without one")
      ->capture_default_str()
      ->check(cli::number());
  cmd->add_option("--image", options->image, "Write a picture of map, tree, path and optimum")
      ->check(cli::file_name());
  cmd->add_option("--image-scale", options->image_scale, "Picture pixels per map pixel")
      ->capture_default_str()
      ->check(cli::range(1, 8));
  cmd->callback([options] {
    const int rc = run_plan(*options);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace cganrrt::apps
