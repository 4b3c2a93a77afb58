#include "cganrrt/evaluation/evaluate.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <memory>
#include <sstream>

#include "cganrrt/core/enum.hpp"
#include "cganrrt/core/error.hpp"
#include "cganrrt/core/render.hpp"
#include "cganrrt/datagen/dataset.hpp"
#include "cganrrt/datagen/dataset_reader.hpp"

namespace cganrrt::evaluation {

namespace {

// The guidance whose region is scored; the truth is shaped as the generator's region.
guided::GuidanceKind guidance_kind(EvalRegion region) {
  switch (region) {
    case EvalRegion::kCorridor:
      return guided::GuidanceKind::kCorridor;
    case EvalRegion::kCorridorSe2:
      return guided::GuidanceKind::kCorridorSe2;
    case EvalRegion::kCgan:
    case EvalRegion::kTruth:
    case EvalRegion::kFree:
      break;
  }
  return guided::GuidanceKind::kCgan;
}

}  // namespace

EvalMaps read_maps(const EvalRequest& request) {
  EvalMaps maps;
  // The truth's settings must be readable before any map is.
  if (request.guidance == EvalRegion::kTruth) {
    maps.dataset = datagen::read_dataset_config(request.data);
  }
  EvalRequest copy = request;
  core::LimitChecker::check(copy);
  guided::check_guidance(request.options);  // and the combinations the limits cannot say
  maps.entries = datagen::read_dataset(request.data, request.splits, request.limit);
  datagen::check_images(maps.entries);
  return maps;
}

EvalReport evaluate(const EvalRequest& request) { return evaluate(request, read_maps(request)); }

EvalReport evaluate(const EvalRequest& request, const EvalMaps& maps) {
  const std::vector<datagen::DatasetEntry>& entries = maps.entries;
  const guided::GuidanceKind kind = guidance_kind(request.guidance);
  ScoringOptions scoring;
  scoring.scale = request.scale;
  scoring.rrt_iterations = request.rrt_iterations;
  scoring.seed = request.seed;
  scoring.grid_per_family = request.grid_per_family;
  scoring.headings = request.options.headings;
  scoring.heading_share = request.options.share;
  scoring.progress = request.progress;
  const guided::RegionShaping shaping = guided::region_shaping(kind, request.options);
  EvalReport report;
  report.request = request;
  report.machine = planner::Machine::now();
  if (request.guidance == EvalRegion::kTruth) {
    const datagen::DatagenConfig dataset =
        maps.dataset ? *maps.dataset : datagen::read_dataset_config(request.data);
    report.source = "the dataset's truth";
    report.truth = datagen::describe(dataset.ground_truth);
    // The start and goal discs, drawn over the truth, are put back inside the region.
    report.scores = score_truth(entries, dataset.render.disc_radius, shaping, scoring);
    return report;
  }
  if (request.guidance == EvalRegion::kFree) {
    report.source = "the whole free space";
    report.scores = score_free_space(entries, shaping, scoring);
    return report;
  }
  guided::SourceOptions options = guided::source_options(kind, request.options);
  if (!entries.empty()) options.vehicle = entries.front().vehicle;  // each map sets its own
  const std::unique_ptr<guided::RegionSource> source = guided::make_region_source(options);
  report.source = source->describe();
  report.scores = score_regions(entries, *source, shaping, scoring);
  return report;
}

nlohmann::json EvalReport::settings() const {
  const guided::GuidanceOptions& g = request.options;
  nlohmann::json j;
  j["guidance"] = std::string(core::enum_name(request.guidance));
  j["scale"] = request.scale;
  j["rrt_iterations"] = request.rrt_iterations;
  j["seed"] = request.seed;
  j["region_headings"] = std::string(core::enum_name(g.headings));
  j["deterministic"] = g.deterministic;
  j["samples"] = g.samples;
  j["mirrored_samples"] = g.mirrored_samples;
  j["region_grow"] = g.region_grow;
  if (scores.cars) j["turning_room"] = g.turning_room ? "on" : "off";
  if (g.region_threshold) j["region_threshold"] = *g.region_threshold;
  return j;
}

std::string EvalReport::to_json() const {
  nlohmann::json j = settings();
  j["data"] = request.data;
  j["source"] = source;
  if (!truth.empty()) j["truth"] = truth;
  // What optimal_path_share measures the share of, and which robot the connectivity test drives.
  j["reference_path"] = scores.cars ? "the car lattice's best paths (heading-aware corridor at "
                                      "slack 0)"
                                    : "the exact optimum";
  j["robot"] = scores.cars ? "each map's car (its RRT inside the region grown by its footprint)"
                           : "the point robot";
  for (const auto& [k, t] : scores.by_split) j["splits"][k] = t.json();
  for (const auto& [k, t] : scores.by_family) j["families"][k] = t.json();
  for (const auto& [k, t] : scores.by_motion) j["motions"][k] = t.json();
  return j.dump(2) + "\n";
}

std::string EvalReport::maps_jsonl() const {
  return map_records(scores.maps, {{"schema", kMapRecordSchema},
                                   {"command", "eval"},
                                   {"data", request.data},
                                   {"source", source},
                                   {"options", settings()},
                                   {"machine", machine.json()}});
}

std::string EvalReport::table() const {
  std::ostringstream md;
  const char* reference = scores.cars ? "car reference path" : "optimal path";
  md << "| set | maps | connectivity | bridged | IoU | Dice | " << reference
     << " inside (mean) | maps with >= 90% inside | region / free space | ground truth / free "
        "space | guidance ms |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  const auto row = [&](const std::string& name, const Tally& t) {
    const nlohmann::json v = t.json();
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "| %s | %d | %.1f%% | %.1f%% | %.3f | %.3f | %.1f%% | %.1f%% | %.1f%% | %.1f%% | "
                  "%.1f |\n",
                  name.c_str(), t.n, 100 * v["connectivity"].get<double>(),
                  100 * v["connectivity_bridged"].get<double>(), v["iou"].get<double>(),
                  v["dice"].get<double>(), 100 * v["optimal_path_share"].get<double>(),
                  100 * v["maps_with_90pct_of_optimum_inside"].get<double>(),
                  100 * v["region_area"].get<double>(), 100 * v["truth_area"].get<double>(),
                  v["guidance_ms"].get<double>());
    md << buf;
  };
  for (const auto& [k, t] : scores.by_split) row(k, t);
  for (const auto& [k, t] : scores.by_family) row("family " + k, t);
  for (const auto& [k, t] : scores.by_motion) row("motion " + k, t);
  return md.str();
}

core::RgbImage EvalReport::grid() const {
  std::vector<core::RgbImage> rows;
  for (const auto& [family, r] : scores.grid_rows) rows.insert(rows.end(), r.begin(), r.end());
  return rows.empty() ? core::RgbImage() : core::vstack(rows);
}

}  // namespace cganrrt::evaluation
