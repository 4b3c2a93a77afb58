#include "calibrate_command.hpp"

#include <spdlog/spdlog.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <memory>
#include <sstream>

#include "cganrrt/core/enum.hpp"
#include "cganrrt/core/error.hpp"
#include "cganrrt/core/files.hpp"
#include "cganrrt/datagen/dataset_reader.hpp"
#include "cganrrt/evaluation/region_scoring.hpp"
#include "cganrrt/gan/predictor.hpp"
#include "cganrrt/guided/cgan_source.hpp"
#include "cganrrt/guided/sources.hpp"
#include "cli_checks.hpp"
#include "model_options.hpp"
#include "progress.hpp"
#include "report.hpp"

namespace cganrrt::apps {
namespace {

using evaluation::RegionsFor;
using evaluation::Scores;
using evaluation::ScoringOptions;
using evaluation::Tally;

// What the chosen threshold maximises, among those whose region stays within the area cap.
enum class CalibrationRule { kConnectivity, kIou };
constexpr std::array<std::pair<CalibrationRule, std::string_view>, 2> enum_names(CalibrationRule) {
  return {{{CalibrationRule::kConnectivity, "connectivity"}, {CalibrationRule::kIou, "iou"}}};
}

struct CalibrateOptions {
  std::string model;
  std::string data;
  std::string split = "val";
  int limit = 0;
  std::vector<double> thresholds{0.3,  0.35, 0.4,  0.45, 0.5,  0.55, 0.6,
                                 0.65, 0.7,  0.75, 0.8,  0.85, 0.9};
  std::string rule = "connectivity";
  double max_area_ratio = 1.5;
  std::string out;
  std::string report = "results/calibrate";
  std::uint64_t seed = 1;
  int samples = 1;
  bool mirrored = false;
};

struct Candidate {
  double threshold = 0;
  Scores scores;
  const Tally& all() const { return scores.by_split.begin()->second; }
  bool within(double cap) const { return all().area_ratio() <= cap; }
  double score(CalibrationRule rule) const {
    const Tally& t = all();
    const double iou = t.mean(t.iou);
    // Connectivity first; IoU breaks its ties (the tighter region).
    return rule == CalibrationRule::kIou ? iou : t.connectivity() + 1e-6 * iou;
  }
};

std::string table(const std::vector<Candidate>& candidates, std::size_t chosen, double cap) {
  std::ostringstream md;
  md << "| threshold | connectivity";
  const auto& families = candidates.front().scores.by_family;
  for (const auto& [family, t] : families) md << " | " << family;
  md << " | optimal path inside | region / truth | IoU |\n|---|---";
  for (std::size_t i = 0; i < families.size() + 3; ++i) md << "|---";
  md << "|\n";
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const Candidate& c = candidates[i];
    const Tally& t = c.all();
    char buf[128];
    std::snprintf(buf, sizeof buf, "| %s%.2f%s | %.1f%%", i == chosen ? "**" : "", c.threshold,
                  i == chosen ? "**" : "", 100 * t.connectivity());
    md << buf;
    for (const auto& [family, f] : c.scores.by_family) {
      std::snprintf(buf, sizeof buf, " | %.1f%%", 100 * f.connectivity());
      md << buf;
    }
    std::snprintf(buf, sizeof buf, " | %.1f%% | %.2fx%s | %.3f |\n", 100 * t.mean(t.share),
                  t.area_ratio(), c.within(cap) ? "" : " (over)", t.mean(t.iou));
    md << buf;
  }
  return md.str();
}

int run_calibrate(const CalibrateOptions& o) {
  const std::vector<datagen::DatasetEntry> entries =
      datagen::read_dataset(o.data, {o.split}, o.limit);
  if (entries.empty()) throw core::InputError(o.data + ": the split " + o.split + " has no maps");
  datagen::check_images(entries);
  if (o.split.rfind("test", 0) == 0) {
    spdlog::warn(
        "calibrating on {}: a threshold chosen there makes its test scores optimistic; "
        "use the validation split",
        o.split);
  }
  core::check_writable(o.out);
  const std::filesystem::path report = prepare_output_dir(o.report, "calibrate.json");
  const CalibrationRule rule = *core::parse_enum<CalibrationRule>(o.rule);

  // One prediction per map, cut at every threshold (the same dropout noise for all of them).
  ModelOptions m;
  m.model = o.model;
  m.region_threshold = o.thresholds.front();  // refuses the rgb head before any map is read
  m.samples = o.samples;
  m.mirrored_samples = o.mirrored;
  guided::CganSource cgan(
      source_options(guided::GuidanceKind::kCgan, m, /*deterministic=*/false).cgan,
      entries.front().vehicle);
  const RegionsFor sweep = [&](const core::OccupancyGrid& map, const planner::Problem& problem,
                               const planner::Vehicle& vehicle, std::uint64_t seed) {
    cgan.set_vehicle(vehicle);
    cgan.seed(seed);
    return cgan.regions_at(map, problem, o.thresholds);
  };
  ScoringOptions scoring;
  scoring.seed = o.seed;
  Progress bar("calibrate", "maps");
  scoring.progress = [&bar](std::size_t done, std::size_t total) { bar.update(done, total, done); };
  std::vector<Scores> scores = evaluation::score_region_variants(
      entries, sweep, o.thresholds.size(), region_shaping(guided::GuidanceKind::kCgan, m), scoring);
  bar.finish();
  std::vector<Candidate> candidates;
  for (std::size_t i = 0; i < o.thresholds.size(); ++i) {
    candidates.push_back({o.thresholds[i], std::move(scores[i])});
  }
  std::size_t chosen = candidates.size();
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    if (!candidates[i].within(o.max_area_ratio)) continue;
    if (chosen == candidates.size() || candidates[i].score(rule) > candidates[chosen].score(rule)) {
      chosen = i;
    }
  }

  std::string md = table(candidates, chosen, o.max_area_ratio);
  if (o.samples > 1) {
    md = "The mean path probability of " + std::to_string(o.samples) + " generator samples" +
         (o.mirrored ? " on the mirrored inputs" : "") + " per map, thresholded.\n\n" + md;
  }
  nlohmann::json j;
  j["model"] = o.model;
  j["data"] = o.data;
  j["split"] = o.split;
  j["rule"] = o.rule;
  j["max_area_ratio"] = o.max_area_ratio;
  j["samples"] = o.samples;
  j["mirrored_samples"] = o.mirrored;
  for (const Candidate& c : candidates) {
    nlohmann::json row = c.all().json();
    row["threshold"] = c.threshold;
    row["area_ratio"] = c.all().area_ratio();
    for (const auto& [family, t] : c.scores.by_family) row["families"][family] = t.json();
    j["candidates"].push_back(row);
  }
  if (chosen < candidates.size()) j["chosen"] = candidates[chosen].threshold;
  write_json((report / "calibrate.json").string(), j);
  core::write_file_atomic((report / "calibrate.md").string(), md);
  std::fputs(md.c_str(), stdout);
  if (chosen == candidates.size()) {
    throw core::InputError(
        "no threshold keeps the region within " + std::to_string(o.max_area_ratio) +
        "x the ground truth's area; nothing written (see " + o.report + "/calibrate.md)");
  }

  const Candidate& c = candidates[chosen];
  gan::CalibrationRecord record;
  std::ostringstream text;
  text << "cganrrt calibrate: the best " << o.rule << " with the region within " << o.max_area_ratio
       << "x the ground truth's area, of " << o.thresholds.size() << " thresholds from "
       << o.thresholds.front() << " to " << o.thresholds.back();
  record.rule = text.str();
  record.data = o.data;
  record.split = o.split;
  record.maps = c.all().n;
  record.connectivity = c.all().connectivity();
  record.region_ratio = c.all().area_ratio();
  record.samples = o.samples;
  record.mirrored = o.mirrored;
  gan::write_calibrated(o.model, o.out, c.threshold, record);
  spdlog::info(
      "threshold {:.2f}: connectivity {:.1f}%, region {:.2f}x the truth's on {} {} maps; "
      "wrote {} and {}/calibrate.md",
      c.threshold, 100 * record.connectivity, record.region_ratio, record.maps, o.split, o.out,
      o.report);
  return 0;
}

}  // namespace

void setup_calibrate_command(CLI::App& app) {
  auto o = std::make_shared<CalibrateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "calibrate",
      "Choose a probability-head model's region threshold on a validation split and write gen.pt "
      "with it");
  cmd->add_option("--model", o->model, "gen.pt to calibrate (model.head probability)")->required();
  cmd->add_option("--data", o->data, "Dataset directory (from cganrrt datagen)")->required();
  cmd->add_option("--out", o->out, "gen.pt to write (may be --model itself)")->required();
  cmd->add_option("--split", o->split, "The split swept (never a test split)")
      ->capture_default_str();
  cmd->add_option("--limit", o->limit, "Maps (0 = all)")->check(cli::non_negative());
  cmd->add_option("--thresholds", o->thresholds, "Thresholds tried")
      ->delimiter(',')
      ->capture_default_str()
      ->check(cli::range(0.01, 0.99));
  cmd->add_option("--rule", o->rule,
                  "What the chosen threshold maximises: connectivity (the paper's test; IoU "
                  "breaks ties) or iou (the trainer's rule)")
      ->capture_default_str()
      ->check(cli::one_of<CalibrationRule>());
  cmd->add_option("--max-area-ratio", o->max_area_ratio,
                  "Only thresholds whose mean region area is at most this many times the ground "
                  "truth's")
      ->capture_default_str()
      ->check(cli::positive());
  cmd->add_option("--report", o->report, "Directory for calibrate.md and calibrate.json")
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "Seed of the RRT runs and the dropout noise")
      ->capture_default_str();
  add_sample_options(*cmd, o->samples, o->mirrored);
  cmd->callback([o] {
    const int rc = run_calibrate(*o);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace cganrrt::apps
