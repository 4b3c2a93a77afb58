#include "cganrrt/evaluation/calibrate.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <sstream>

#include "cganrrt/core/enum.hpp"
#include "cganrrt/core/error.hpp"
#include "cganrrt/datagen/dataset_reader.hpp"
#include "cganrrt/guided/cgan_source.hpp"
#include "cganrrt/guided/plan_request.hpp"

namespace cganrrt::evaluation {

double CalibrationCandidate::score(CalibrationRule rule) const {
  const Tally& t = all();
  const double iou = t.mean(t.iou);
  // Connectivity first; IoU breaks its ties (the tighter region).
  return rule == CalibrationRule::kIou ? iou : t.connectivity() + 1e-6 * iou;
}

CalibrateReport calibrate(const CalibrateRequest& request) {
  const planner::Machine machine = planner::Machine::now();
  CalibrateRequest checked = request;
  core::LimitChecker::check(checked);
  if (request.thresholds.empty()) throw core::InputError("thresholds: expected at least one");
  const std::vector<datagen::DatasetEntry> entries =
      datagen::read_dataset(request.data, {request.split}, request.limit);
  if (entries.empty()) {
    throw core::InputError(request.data + ": the split " + request.split + " has no maps");
  }
  datagen::check_images(entries);

  // One prediction per map, cut at every threshold (the same dropout noise for all of them).
  guided::GuidanceOptions g;
  g.model = request.model;
  g.region_threshold = request.thresholds.front();  // refuses the rgb head before any map
  g.samples = request.samples;
  g.mirrored_samples = request.mirrored;
  g.turning_room = request.turning_room;
  guided::CganSource cgan(guided::source_options(guided::GuidanceKind::kCgan, g).cgan,
                          entries.front().vehicle);
  const RegionsFor sweep = [&](const core::OccupancyGrid& map, const planner::Problem& problem,
                               const planner::Vehicle& vehicle, const core::Grid<float>&,
                               std::uint64_t seed) {
    cgan.set_vehicle(vehicle);
    cgan.seed(seed);
    return cgan.regions_at(map, problem, request.thresholds);
  };
  ScoringOptions scoring;
  scoring.seed = request.seed;
  scoring.headings = request.headings;
  scoring.progress = request.progress;
  std::vector<Scores> scores =
      score_region_variants(entries, sweep, request.thresholds.size(),
                            guided::region_shaping(guided::GuidanceKind::kCgan, g), scoring);
  CalibrateReport report;
  report.request = request;
  report.machine = machine;
  for (std::size_t i = 0; i < request.thresholds.size(); ++i) {
    report.candidates.push_back({request.thresholds[i], std::move(scores[i])});
  }
  for (std::size_t i = 0; i < report.candidates.size(); ++i) {
    const CalibrationCandidate& c = report.candidates[i];
    if (!c.within(request.max_area_ratio)) continue;
    if (!report.chosen ||
        c.score(request.rule) > report.candidates[*report.chosen].score(request.rule)) {
      report.chosen = i;
    }
  }
  return report;
}

std::string CalibrateReport::maps_jsonl() const {
  std::string out;
  for (const CalibrationCandidate& c : candidates) {
    char label[32];
    std::snprintf(label, sizeof label, "threshold %.2f", c.threshold);
    const nlohmann::json options = {
        {"guidance", "cgan"},
        {"model", request.model},
        {"region_threshold", c.threshold},
        {"samples", request.samples},
        {"mirrored_samples", request.mirrored},
        {"region_headings", std::string(core::enum_name(request.headings))},
        {"turning_room", request.turning_room ? "on" : "off"},
        {"seed", request.seed}};
    out += map_records(c.scores.maps, {{"schema", kMapRecordSchema},
                                       {"command", "calibrate"},
                                       {"label", label},
                                       {"data", request.data},
                                       {"source", request.model},
                                       {"options", options},
                                       {"machine", machine.json()}});
  }
  return out;
}

std::string CalibrateReport::table() const {
  std::ostringstream md;
  if (request.samples > 1) {
    md << "The mean path probability of " << request.samples << " generator samples"
       << (request.mirrored ? " on the mirrored inputs" : "") << " per map, thresholded.\n\n";
  }
  md << "| threshold | connectivity";
  const auto& families = candidates.front().scores.by_family;
  for (const auto& [family, t] : families) md << " | " << family;
  md << " | optimal path inside | region / truth | IoU |\n|---|---";
  for (std::size_t i = 0; i < families.size() + 3; ++i) md << "|---";
  md << "|\n";
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const CalibrationCandidate& c = candidates[i];
    const Tally& t = c.all();
    const bool bold = chosen && *chosen == i;
    char buf[128];
    std::snprintf(buf, sizeof buf, "| %s%.2f%s | %.1f%%", bold ? "**" : "", c.threshold,
                  bold ? "**" : "", 100 * t.connectivity());
    md << buf;
    for (const auto& [family, f] : c.scores.by_family) {
      std::snprintf(buf, sizeof buf, " | %.1f%%", 100 * f.connectivity());
      md << buf;
    }
    std::snprintf(buf, sizeof buf, " | %.1f%% | %.2fx%s | %.3f |\n", 100 * t.mean(t.share),
                  t.area_ratio(), c.within(request.max_area_ratio) ? "" : " (over)", t.mean(t.iou));
    md << buf;
  }
  return md.str();
}

std::string CalibrateReport::to_json() const {
  nlohmann::json j;
  j["model"] = request.model;
  j["data"] = request.data;
  j["split"] = request.split;
  j["rule"] = std::string(core::enum_name(request.rule));
  j["max_area_ratio"] = request.max_area_ratio;
  j["samples"] = request.samples;
  j["mirrored_samples"] = request.mirrored;
  j["region_headings"] = std::string(core::enum_name(request.headings));
  j["turning_room"] = request.turning_room ? "on" : "off";
  for (const CalibrationCandidate& c : candidates) {
    nlohmann::json row = c.all().json();
    row["threshold"] = c.threshold;
    row["area_ratio"] = c.all().area_ratio();
    for (const auto& [family, t] : c.scores.by_family) row["families"][family] = t.json();
    j["candidates"].push_back(row);
  }
  if (chosen) j["chosen"] = candidates[*chosen].threshold;
  return j.dump(2) + "\n";
}

gan::CalibrationRecord CalibrateReport::record() const {
  if (!chosen) {
    std::ostringstream out;
    out << "no threshold keeps the region within " << request.max_area_ratio
        << "x the ground truth's area";
    throw core::InputError(out.str());
  }
  const CalibrationCandidate& c = candidates[*chosen];
  gan::CalibrationRecord record;
  std::ostringstream text;
  text << "cganrrt calibrate: the best " << core::enum_name(request.rule)
       << " with the region within " << request.max_area_ratio << "x the ground truth's area, of "
       << request.thresholds.size() << " thresholds from " << request.thresholds.front() << " to "
       << request.thresholds.back();
  record.rule = text.str();
  record.data = request.data;
  record.split = request.split;
  record.maps = c.all().n;
  record.connectivity = c.all().connectivity();
  record.region_ratio = c.all().area_ratio();
  record.samples = request.samples;
  record.mirrored = request.mirrored;
  return record;
}

void CalibrateReport::write_model(const std::string& out) const {
  const gan::CalibrationRecord r = record();
  guided::write_calibrated(request.model, out, candidates[*chosen].threshold, r);
}

}  // namespace cganrrt::evaluation
