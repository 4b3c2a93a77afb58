#include "plan_command.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <memory>
#include <numeric>
#include <optional>
#include <sstream>

#include "cganrrt/core/config.hpp"
#include "cganrrt/core/error.hpp"
#include "cganrrt/core/files.hpp"
#include "cganrrt/core/map_io.hpp"
#include "cganrrt/core/memory.hpp"
#include "cganrrt/core/render.hpp"
#include "cganrrt/guided/guided_planner.hpp"
#include "cganrrt/planner/optimum.hpp"
#include "cganrrt/planner/tree_planner.hpp"
#include "cli_checks.hpp"
#include "json_archive.hpp"
#include "model_options.hpp"
#include "point_arg.hpp"
#include "report.hpp"

namespace cganrrt::apps {
namespace {

struct PlanOptions {
  ModelOptions model;
  std::string map;
  std::string start;
  std::string goal;
  std::string planner = "rrtstar";
  std::string config;
  std::uint64_t seed = 1;
  std::size_t iterations = 200000;
  double time_limit = 30.0;
  double stop_within = -1.0;
  double optimum_time_limit = planner::kPlanOptimumSeconds;
  std::string json;
  std::string image;
  int image_scale = 3;
  double guidance_share = 0.5;
  double goal_bias = 0.0;
  std::string heatmap;
  std::string guidance_file;
  bool deterministic = false;
  std::string inference = "before";
  std::string uniform = "free";
  std::string frame = "pixel";
};

// A file with an optional `planner:` section (see PlannerConfig).
struct PlanFileConfig {
  planner::PlannerConfig planner;
  template <class A>
  void serialize(A& a) {
    a.visit("planner", planner);
  }
};

core::Path scaled(const core::Path& path, double s) {
  core::Path out;
  out.reserve(path.size());
  for (const auto& p : path) out.push_back(s * p);
  return out;
}

void write_picture(const std::string& file, const core::OccupancyGrid& map,
                   const planner::TreePlanner& tree_planner, const planner::PlanResult& result,
                   const planner::OptimalPath& optimum, const planner::Problem& problem,
                   const core::Grid<float>* region, int scale) {
  const double s = scale;
  core::RgbImage image = core::render_map(map);
  if (region != nullptr) core::overlay_mask(image, *region, core::colors::kRegion);
  if (scale > 1) {
    core::RgbImage big(map.width() * scale, map.height() * scale);
    for (int y = 0; y < big.height; ++y) {
      for (int x = 0; x < big.width; ++x) big.set(x, y, image.at(x / scale, y / scale));
    }
    image = std::move(big);
  }
  std::vector<core::Segment> edges = tree_planner.tree_edges();
  for (auto& [a, b] : edges) {
    a = s * a;
    b = s * b;
  }
  core::draw_segments(image, edges, core::colors::kTree, 1, true);
  if (!optimum.path.empty()) {
    core::draw_polyline(image, scaled(optimum.path, s), {255, 140, 0}, std::max(1, scale / 2),
                        true);
  }
  core::draw_polyline(image, scaled(result.path, s), core::colors::kOptimal, std::max(2, scale),
                      true);
  core::draw_disc(image, s * problem.start, 5 * s / 2, core::colors::kStart);
  core::draw_disc(image, s * problem.goal, 5 * s / 2, core::colors::kGoal);
  core::save_png(file, image);
}

int run_plan(const PlanOptions& o) {
  PlanFileConfig file_config;
  if (!o.config.empty()) file_config = core::ConfigReader::read_file<PlanFileConfig>(o.config);
  planner::PlannerConfig config = file_config.planner;
  const guided::PlannerKind kind = guided::parse_planner_kind(o.planner);
  config.connection = guided::connection_of(kind);
  if (!o.json.empty()) core::check_writable(o.json);
  if (!o.image.empty()) core::check_writable(o.image);
  if (!o.heatmap.empty()) core::check_writable(o.heatmap);

  const bool world = o.frame == "world";
  // World coordinates (metres in a ROS map's frame) or pixels.
  std::optional<core::WorldFrame> frame;
  if (world) frame = core::load_world_frame(o.map, 0);  // before the image: a clear error first
  const core::OccupancyGrid map = core::load_map(o.map);
  if (frame) frame->height_px = map.height();
  const auto point = [&](const std::string& text, const char* what) {
    const core::Point2 p = parse_point(text, what);
    if (!frame) {
      core::check_point_on_map(map, p, what, o.map);
      return p;
    }
    const core::Point2 px = frame->to_pixel(p);
    core::check_point_on_map(map, px, fmt::format("{} {} m in the map frame, pixel", what, text),
                             o.map);
    return px;
  };
  const planner::Problem problem{point(o.start, "--start"), point(o.goal, "--goal")};
  if (core::distance(problem.start, problem.goal) < 1e-9) {
    throw core::InputError("--start and --goal are the same point (" + o.start +
                           "); there is nothing to plan");
  }

  // Refuse what would not fit, before the planner grows its tree into the out-of-memory killer.
  const std::uint64_t pixels = static_cast<std::uint64_t>(map.width()) * map.height();
  const std::uint64_t nodes = static_cast<std::uint64_t>(o.iterations) + 2;
  std::uint64_t need = pixels * core::bytes_per::kMapPixel + nodes * core::bytes_per::kTreeNode;
  if (guided::guidance_of(kind) != guided::GuidanceKind::kNone || !o.guidance_file.empty()) {
    need += pixels * core::bytes_per::kHeatmapPixel;
  }
  if (!o.image.empty()) {
    need += pixels * 3 * static_cast<std::uint64_t>(o.image_scale * o.image_scale);
  }
  core::check_memory(
      need,
      std::to_string(pixels) + " map pixels and up to " + std::to_string(nodes) + " tree nodes",
      "lower --iterations, --image-scale or the map size");

  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  planner::OptimumBudget budget;
  budget.seconds = o.optimum_time_limit;
  // The optimum's open list may take a quarter of what is available, at most its default cap.
  if (const std::uint64_t available = core::available_memory_bytes(); available > 0) {
    budget.max_open = std::min<std::size_t>(budget.max_open, available / 4 / 24);
  }
  const planner::OptimalPath optimum =
      planner::shortest_path(map, problem.start, problem.goal, budget);
  const double optimum_time = std::chrono::duration<double>(Clock::now() - t0).count();
  if (!optimum.exists) {
    throw core::InputError(o.map + ": the goal " + o.goal + " cannot be reached from the start " +
                           o.start + " (no collision-free path exists)");
  }
  if (optimum.over_budget) {
    if (o.stop_within >= 0) {
      throw core::InputError(
          "--stop-within needs the exact optimum, which was not found within "
          "--optimum-time-limit " +
          std::to_string(o.optimum_time_limit) + " s on this map (" +
          std::to_string(optimum.corners) +
          " obstacle corners); raise it or use --iterations/--time-limit");
    }
    spdlog::warn(
        "map {}x{}: the exact optimum was not found within {:.1f} s ({} obstacle "
        "corners); planning without it (optimal_length: null)",
        map.width(), map.height(), optimum_time, optimum.corners);
  } else {
    spdlog::info("map {}x{}, exact optimum {:.3f} px ({} corners, {:.1f} ms)", map.width(),
                 map.height(), optimum.length, optimum.corners, optimum_time * 1e3);
  }

  // Guidance: a region source (the generator, the corridor, a file) and the guided planner.
  const guided::GuidanceKind guidance_kind = guided::guidance_of(kind);
  const auto load_start = Clock::now();
  const std::unique_ptr<guided::RegionSource> source = guided::make_region_source(
      source_options(guidance_kind, o.model, o.deterministic, o.guidance_file));
  guided::GuidedConfig guided_config = guided::guided_config(kind, o.guidance_share);
  guided_config.planner = config;
  guided_config.sampling.goal_bias = o.goal_bias;
  guided_config.sampling.whole_box =
      *core::parse_enum<guided::UniformKind>(o.uniform) == guided::UniformKind::kBox;
  guided_config.shaping = region_shaping(guidance_kind, o.model);
  guided_config.inference = *core::parse_enum<guided::InferenceMode>(o.inference);
  guided::GuidedPlanner guided_planner(guided_config, source.get());  // warms up a worker
  if (source) source->seed(o.seed);  // the dropout noise follows --seed too
  const double model_load_s = std::chrono::duration<double>(Clock::now() - load_start).count();

  planner::Termination stop = planner::iterations(o.iterations);
  if (o.stop_within >= 0) {
    stop = stop | planner::cost_below(optimum.length * (1 + o.stop_within / 100));
  }
  core::Rng rng(o.seed);
  const guided::GuidedRun run = guided_planner.plan(map, problem, stop, o.time_limit, rng);
  const planner::PlanResult& result = run.result;
  const std::optional<guided::Region>& region = run.region;
  if (region) {
    if (run.region_empty)
      spdlog::warn("{}: the region is empty; sampled uniformly", source->describe());
    spdlog::info(
        "{}: region of {:.0f} px in {:.1f} ms{}{}", source->describe(),
        std::accumulate(region->weight.cells().begin(), region->weight.cells().end(), 0.0),
        region->guidance_s * 1e3,
        region->bridge_px > 0 ? fmt::format(", bridged by {} px", region->bridge_px)
                              : std::string(),
        guided_config.inference == guided::InferenceMode::kOverlap
            ? fmt::format(", while planning (guided from iteration {})", run.guided_from_iteration)
            : std::string());
  }

  if (result.status == planner::PlanStatus::kSolved) {
    const std::string above =
        optimum.over_budget || optimum.length <= 0
            ? std::string("optimum unknown")
            : fmt::format("{:.2f}% above optimum", 100 * (result.length / optimum.length - 1));
    spdlog::info(
        "{}: solved, length {:.3f} ({}), {} iterations, {} nodes, "
        "{:.3f} s; first solution {:.3f} at {:.4f} s",
        o.planner, result.length, above, result.iterations, result.nodes, result.time_s,
        result.first_solution->length, result.first_solution->time_s);
  } else {
    spdlog::warn("{}: {} after {} iterations and {:.3f} s", o.planner,
                 core::enum_name(result.status), result.iterations, result.time_s);
  }

  if (!o.json.empty()) {
    nlohmann::json j = to_json(result);
    j["optimal_length"] = optimum.over_budget ? nlohmann::json() : nlohmann::json(optimum.length);
    j["optimal_path"] = to_json(optimum.path);
    j["optimum_over_budget"] = optimum.over_budget;
    j["optimum_time_s"] = optimum_time;
    j["seed"] = o.seed;
    j["planner"] = o.planner;
    j["map"] = o.map;
    j["start"] = {problem.start.x, problem.start.y};
    j["goal"] = {problem.goal.x, problem.goal.y};
    j["termination"] = stop.describe();
    j["frame"] = o.frame;
    if (frame) {
      core::Path in_metres;
      for (const core::Point2& q : result.path) in_metres.push_back(frame->to_world(q));
      j["path_world"] = to_json(in_metres);
      j["length_world"] = result.status == planner::PlanStatus::kSolved
                              ? nlohmann::json(result.length * frame->resolution)
                              : nlohmann::json();
      j["optimal_length_world"] = optimum.over_budget
                                      ? nlohmann::json()
                                      : nlohmann::json(optimum.length * frame->resolution);
      j["resolution"] = frame->resolution;
      j["origin"] = {frame->origin_x, frame->origin_y, frame->yaw};
    }
    j["config"] = JsonArchive::to_json(config);
    j["goal_bias"] = o.goal_bias;
    j["uniform"] = o.uniform;
    if (region) {
      j["guidance"] = source->describe();
      j["guidance_s"] = region->guidance_s;
      j["inference"] = o.inference;
      j["guided_from_iteration"] = run.guided_from_iteration;
      j["guidance_share"] = o.guidance_share;
      j["region_connect"] = o.model.region_connect;
      j["region_bridge_px"] = region->bridge_px;
      j["region_px"] = std::count_if(region->weight.cells().begin(), region->weight.cells().end(),
                                     [](float v) { return v > 0; });
    }
    if (guidance_kind == guided::GuidanceKind::kCgan && region) {
      j["inference_s"] = region->guidance_s;  // the generator's share of guidance_s
      j["model_load_s"] = model_load_s;  // loading gen.pt and a warm-up prediction; not in time_s
      j["model"] = source->describe();
      j["samples"] = o.model.samples;
      j["mirrored_samples"] = o.model.mirrored;
      j["region_grow"] = o.model.region_grow;
      j["reduction"] = o.model.reduction;
      j["model_view_mode"] = o.model.view;
      const guided::ModelView& v = *region->view;
      j["model_view"] = {{"size", v.size}, {"scale", v.scale}, {"padding", {v.pad_x, v.pad_y}}};
    }
    if (guidance_kind == guided::GuidanceKind::kCorridor)
      j["corridor_slack"] = o.model.corridor_slack;
    write_json(o.json, j);
  }
  if (!o.heatmap.empty()) {
    std::vector<std::uint8_t> gray(static_cast<std::size_t>(map.width()) * map.height(), 0);
    if (region) {
      for (std::size_t i = 0; i < gray.size(); ++i) {
        gray[i] = static_cast<std::uint8_t>(255.0f * std::min(1.0f, region->weight.cells()[i]));
      }
    } else {
      spdlog::warn("--heatmap: {} samples uniformly; the heatmap is all zero", o.planner);
    }
    core::save_gray_png(o.heatmap, map.width(), map.height(), gray);
  }
  if (!o.image.empty()) {
    write_picture(o.image, map, guided_planner.last_planner(), result, optimum, problem,
                  region ? &region->weight : nullptr, o.image_scale);
  }
  return result.status == planner::PlanStatus::kSolved ? 0 : 3;
}

}  // namespace

void setup_plan_command(CLI::App& app) {
  auto options = std::make_shared<PlanOptions>();
  CLI::App* cmd = app.add_subcommand("plan", "Plan a path on one map and report the run");
  cmd->add_option("--map", options->map, "Map: PNG/JPEG image, ROS map YAML, or MovingAI .map")
      ->required();
  cmd->add_option("--start", options->start,
                  "Start point X,Y: pixels (x = column) or, with --frame world, metres")
      ->required();
  cmd->add_option("--goal", options->goal, "Goal point X,Y (as --start)")->required();
  cmd->add_option("--frame", options->frame,
                  "pixel: --start/--goal in pixels; world: in metres in a ROS map's frame (its "
                  "YAML's origin and resolution); the JSON then adds path_world and length_world")
      ->capture_default_str()
      ->check(CLI::IsMember({"pixel", "world"}));
  cmd->add_option("--planner", options->planner, core::enum_choices<guided::PlannerKind>())
      ->capture_default_str();
  add_model_options(*cmd, options->model);
  cmd->add_option("--guidance", options->guidance_file,
                  "Bring your own region: an 8-bit grayscale PNG of the map's size (0 = never "
                  "sampled, otherwise the weight) guides rrt, rrtstar or informed-rrtstar");
  cmd->add_option("--guidance-share", options->guidance_share,
                  "Share of samples drawn from the region (cgan, corridor or --guidance)")
      ->capture_default_str()
      ->check(cli::range(0.0, 1.0));
  cmd->add_option(
         "--goal-bias", options->goal_bias,
         "Share of samples that are the goal itself, until the first solution (OMPL's RRT* uses "
         "0.05)")
      ->capture_default_str()
      ->check(cli::range(0.0, 0.99));
  cmd->add_option("--heatmap", options->heatmap,
                  "Write the sampling weight map (8-bit grayscale PNG, 0 = never sampled)");
  cmd->add_flag("--deterministic", options->deterministic,
                "Predict with dropout and batch statistics off (the paper keeps them on)");
  cmd->add_option("--inference", options->inference,
                  "before: predict, then plan (the paper; repeatable); overlap: plan with uniform "
                  "samples while the generator runs on a second core, guided once it is ready "
                  "(faster; not repeatable)")
      ->capture_default_str()
      ->check(cli::one_of<guided::InferenceMode>());
  cmd->add_option("--uniform", options->uniform,
                  "The uniform samples: over the free space, or over the whole map box with "
                  "obstacles (as OMPL samples)")
      ->capture_default_str()
      ->check(cli::one_of<guided::UniformKind>());
  cmd->add_option("--config", options->config, "YAML file with a planner: section");
  cmd->add_option("--seed", options->seed, "Random seed")->capture_default_str();
  cmd->add_option("--iterations", options->iterations, "Iteration budget")
      ->capture_default_str()
      ->check(cli::positive());
  cmd->add_option("--time-limit", options->time_limit, "Time budget in seconds")
      ->capture_default_str()
      ->check(cli::positive());
  cmd->add_option("--stop-within", options->stop_within,
                  "Stop once the path is within PCT percent of the exact optimum")
      ->check(cli::non_negative());
  cmd->add_option("--json", options->json, "Write the run's record as JSON");
  cmd->add_option("--optimum-time-limit", options->optimum_time_limit,
                  "Seconds for the exact optimum; beyond it, plan without one")
      ->capture_default_str()
      ->check(cli::positive());
  cmd->add_option("--image", options->image, "Write a picture of map, tree, path and optimum");
  cmd->add_option("--image-scale", options->image_scale, "Picture pixels per map pixel")
      ->capture_default_str()
      ->check(cli::range(1, 8));
  cmd->callback([options] {
    const int rc = run_plan(*options);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace cganrrt::apps
