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
#include "cganrrt/evaluation/calibrate.hpp"
#include "cganrrt/guided/cgan_source.hpp"
#include "cganrrt/guided/sources.hpp"
#include "cli_checks.hpp"
#include "model_options.hpp"
#include "progress.hpp"
#include "report.hpp"

namespace cganrrt::apps {
namespace {

using evaluation::CalibrationRule;

struct CalibrateOptions {
  evaluation::CalibrateRequest request;
  std::string rule = "connectivity";
  std::string out;
  std::string report = "results/calibrate";
};

int run_calibrate(CalibrateOptions& o) {
  evaluation::CalibrateRequest& r = o.request;
  r.rule = *core::parse_enum<CalibrationRule>(o.rule);
  if (r.split.rfind("test", 0) == 0) {
    throw core::InputError("--split " + r.split +
                           ": a threshold chosen on a test split makes its test scores "
                           "optimistic; calibrate on the validation split (val)");
  }
  core::check_writable(o.out);
  const OutputDir report_dir(o.report, "calibrate.json");
  const std::filesystem::path& report = report_dir.path();
  Progress bar("calibrate", "maps");
  r.progress = [&bar](std::size_t done, std::size_t total) { bar.update(done, total); };
  const evaluation::CalibrateReport result = evaluation::calibrate(r);
  bar.finish();
  const std::string md = result.table();
  core::write_file_atomic((report / "calibrate.json").string(), result.to_json());
  core::write_file_atomic((report / "calibrate.md").string(), md);
  core::write_file_atomic((report / "maps.jsonl").string(), result.maps_jsonl());
  std::fputs(md.c_str(), stdout);
  if (!result.chosen) {
    throw core::InputError(
        "no threshold keeps the region within " + std::to_string(r.max_area_ratio) +
        "x the ground truth's area; nothing written (see " + o.report + "/calibrate.md)");
  }
  result.write_model(o.out);
  const gan::CalibrationRecord record = result.record();
  spdlog::info(
      "threshold {:.2f}: connectivity {:.1f}%, region {:.2f}x the truth's on {} {} maps; "
      "wrote {} and {}/calibrate.md (and calibrate.json, maps.jsonl)",
      result.candidates[*result.chosen].threshold, 100 * record.connectivity, record.region_ratio,
      record.maps, r.split, o.out, o.report);
  return 0;
}

}  // namespace

void setup_calibrate_command(CLI::App& app) {
  auto o = std::make_shared<CalibrateOptions>();
  evaluation::CalibrateRequest& r = o->request;
  CLI::App* cmd = app.add_subcommand(
      "calibrate",
      "Choose a probability-head model's region threshold on a validation split and write gen.pt "
      "with it");
  cmd->add_option("--model", r.model, "gen.pt to calibrate (model.head probability)")->required();
  cmd->add_option("--data", r.data, "Dataset directory (from cganrrt datagen)")->required();
  cmd->add_option("--out", o->out, "gen.pt to write (may be --model itself)")->required();
  cmd->add_option("--split", r.split, "The split swept (never a test split)")
      ->capture_default_str();
  cmd->add_option("--limit", r.limit, "Maps (0 = all)")->check(cli::non_negative());
  cmd->add_option("--thresholds", r.thresholds, "Thresholds tried")
      ->delimiter(',')
      ->capture_default_str()
      ->check(cli::range(0.01, 0.99));
  cmd->add_option("--rule", o->rule,
                  "What the chosen threshold maximises: connectivity (the paper's test; IoU "
                  "breaks ties) or iou (the trainer's rule)")
      ->capture_default_str()
      ->check(cli::one_of<CalibrationRule>());
  cmd->add_option("--max-area-ratio", r.max_area_ratio,
                  "Only thresholds whose mean region area is at most this many times the ground "
                  "truth's")
      ->capture_default_str()
      ->check(cli::positive());
  cmd->add_option("--report", o->report,
                  "Directory for calibrate.md, calibrate.json and maps.jsonl (each threshold's "
                  "maps)")
      ->capture_default_str();
  cmd->add_option("--seed", r.seed, "Seed of the RRT runs and the dropout noise")
      ->capture_default_str();
  add_sample_options(*cmd, r.samples, r.mirrored);
  cli::add_enum_option(*cmd, "--region-headings", r.headings,
                       "A car's headings in the connectivity test, as plan draws them: own (a "
                       "heading model's, else flow), flow (the region's way to the goal) or "
                       "uniform");
  cli::add_switch_option(*cmd, "--turning-room", r.turning_room,
                         "A car, on: the region also holds its turning circles at start and "
                         "goal, as plan's does");
  cmd->callback([o] {
    const int rc = with_typed_names([&] { return run_calibrate(*o); });
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace cganrrt::apps
