#include "datagen_command.hpp"

#include <spdlog/spdlog.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <thread>

#include "cganrrt/core/config.hpp"
#include "cganrrt/core/enum.hpp"
#include "cganrrt/core/error.hpp"
#include "cganrrt/core/files.hpp"
#include "cganrrt/datagen/dataset.hpp"
#include "cganrrt/planner/run_record.hpp"
#include "cganrrt/planner/vehicle_json.hpp"
#include "cli_checks.hpp"
#include "interrupt.hpp"
#include "progress.hpp"

namespace cganrrt::apps {
namespace {

struct DatagenOptions {
  std::string config;
  int maps = -1;
  int size = 0;
  std::string out;
  std::int64_t seed = -1;
  int threads = 0;
  std::string shard;
  std::vector<std::string> splits;
  bool merge = false;
  bool print_config = false;
  bool benchmark = false;
  std::string records;  // --records FILE: a cganrrt.sample/1 record per sample written
};

// A sample's record (docs/records.md): the sample, its truth and each stage's thread time.
nlohmann::json sample_record(const datagen::DatagenConfig& config, const std::string& source,
                             const planner::Machine& machine, int threads, const datagen::Sample& s,
                             const datagen::StageTimes& t, double encode_s) {
  return {{"schema", datagen::kSampleRecordSchema},
          {"command", "datagen"},
          {"config", source},
          {"split", std::string(core::enum_name(s.split))},
          {"family", std::string(core::enum_name(s.family))},
          {"index", s.index},
          {"map", datagen::sample_file(s.index, s.split)},
          {"vehicle", planner::vehicle_json(s.vehicle)},
          {"truth", datagen::describe(config.ground_truth)},
          {"rrt_runs", t.rrt_runs},
          {"paths", s.rrt_lengths.size()},
          {"map_attempts", s.map_attempts},
          {"stage_s",
           {{"map", t.map},
            {"problem", t.problem},
            {"truth", t.truth},
            {"render", t.render},
            {"encode", encode_s}}},
          {"threads", threads},
          {"machine", machine.json()}};
}

// `full`: the config as given, before --maps cut it to the benchmark's slice.
void print_benchmark(const datagen::DatagenConfig& full, const datagen::DatagenConfig& config,
                     const datagen::RunReport& r, int threads) {
  const double n = static_cast<double>(r.written);
  const double per_map = r.seconds / n;  // wall seconds per map with all threads
  const double total = static_cast<double>(datagen::total_samples(full));
  const double train = static_cast<double>(full.splits.train.maps);
  const auto ms = [&](double thread_seconds) { return 1e3 * thread_seconds / n; };
  std::printf(
      "datagen benchmark: %zu maps (train %d, val %d, test_seen %d, test_unseen %d), "
      "%s, %d threads\n",
      r.written, config.splits.train.maps, config.splits.val.maps, config.splits.test_seen.maps,
      config.splits.test_unseen.maps, datagen::describe(config.ground_truth).c_str(), threads);
  const datagen::TruthSource source = config.ground_truth.source;
  const bool rrt = source != datagen::TruthSource::kLattice;
  std::printf("  wall %.2f s: %.1f maps/s", r.seconds, n / r.seconds);
  if (rrt) std::printf(", %.0f RRT runs/s", static_cast<double>(r.times.rrt_runs) / r.seconds);
  std::printf("\n");
  std::printf(
      "  per map, thread-ms: map %.2f, start/goal + oracle %.2f, %s %.2f, drawing %.2f, "
      "PNG encoding %.2f\n",
      ms(r.times.map), ms(r.times.problem),
      source == datagen::TruthSource::kRrt       ? "RRT"
      : source == datagen::TruthSource::kLattice ? "lattice"
                                                 : "RRT + lattice",
      ms(r.times.truth), ms(r.times.render), ms(r.encode_seconds));
  std::printf(
      "  the config's %.0f maps (%.0f training): extrapolated %.1f min (the training maps "
      "%.1f min) with %d threads\n",
      total, train, per_map * total / 60.0, per_map * train / 60.0, threads);
}

std::pair<int, int> parse_shard(const std::string& text) {
  int i = -1;
  int k = -1;
  char extra = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &i, &k, &extra) != 2 || k < 1 || i < 0 || i >= k) {
    throw core::InputError("--shard: expected I/K with 0 <= I < K (e.g. 0/4), got '" + text + "'");
  }
  return {i, k};
}

int run(const DatagenOptions& o) {
  datagen::DatagenConfig config;
  if (!o.config.empty()) config = core::ConfigReader::read_file<datagen::DatagenConfig>(o.config);
  if (o.size > 0) config.resize_to(o.size);
  if (o.print_config) {
    std::fputs(core::ConfigWriter::to_yaml(config).c_str(), stdout);
    return 0;
  }
  std::string out = o.out;
  if (o.benchmark) {
    if (o.maps < 0) throw core::InputError("--benchmark: give the slice size with --maps N");
    if (out.empty())
      out = (std::filesystem::temp_directory_path() /
             ("cganrrt-datagen-bench-" + std::to_string(::getpid())))
                .string();
    if (std::filesystem::exists(out)) {
      throw core::InputError(out + ": the benchmark needs a new directory");
    }
  }
  if (out.empty()) throw core::InputError("--out: required (the dataset directory)");
  if (o.merge) {
    const std::size_t n = datagen::merge_shards(out);
    spdlog::info("merged {} samples into {}/manifest.jsonl", n, o.out);
    return 0;
  }
  const datagen::DatagenConfig full = config;
  if (o.maps >= 0) config.scale_to(o.maps);
  if (o.seed >= 0) config.seed = static_cast<std::uint64_t>(o.seed);
  config.validate(o.config.empty() ? "defaults" : o.config);

  datagen::RunOptions run;
  run.out = out;
  run.threads = o.threads > 0 ? o.threads : static_cast<int>(std::thread::hardware_concurrency());
  if (!o.shard.empty()) std::tie(run.shard_index, run.shard_count) = parse_shard(o.shard);
  for (const std::string& name : o.splits)
    run.splits.push_back(*core::parse_enum<datagen::Split>(name));
  run.should_stop = [] { return interrupted(); };
  Progress bar("datagen", "maps");
  run.progress = [&bar](std::size_t done, std::size_t total) { bar.update(done, total); };
  // Written whole at the end (a stopped run's samples too).
  std::vector<nlohmann::ordered_json> records;
  if (!o.records.empty()) {
    core::check_writable(o.records);
    const planner::Machine machine = planner::Machine::now();
    const std::string source = o.config.empty() ? "defaults" : o.config;
    run.sample_written = [&, machine, source](const datagen::Sample& s,
                                              const datagen::StageTimes& t, double encode_s) {
      records.emplace_back(sample_record(config, source, machine, run.threads, s, t, encode_s));
    };
  }
  const datagen::RunReport r = [&] {
    const InterruptScope polled_while_generating;
    return datagen::run_datagen(config, run);
  }();
  bar.finish();
  if (!o.records.empty()) planner::write_json_lines(o.records, records);
  if (o.benchmark && r.complete) {
    print_benchmark(full, config, r, run.threads);
    if (o.out.empty()) std::filesystem::remove_all(out);
    return 0;
  }
  if (!r.complete) {
    spdlog::warn(
        "stopped after {} new samples ({} of {} complete); run the same command again to "
        "resume",
        r.written, r.written + r.skipped, r.total);
    return kExitInterrupted;
  }
  spdlog::info("{}: {} samples ({} new, {} kept from an earlier run) in {:.1f} s", o.out, r.total,
               r.written, r.skipped, r.seconds);
  if (run.shard_count > 1) {
    spdlog::info("shard {}/{} done; when every shard is done: cganrrt datagen --merge --out {}",
                 run.shard_index, run.shard_count, o.out);
  }
  return 0;
}

}  // namespace

void setup_datagen_command(CLI::App& app) {
  auto o = std::make_shared<DatagenOptions>();
  CLI::App* cmd =
      app.add_subcommand("datagen", "Build the dataset: maps, start/goal, 50-RRT truth");
  cmd->add_option("--config", o->config, "YAML dataset config (defaults: the paper preset)");
  cmd->add_option("--size", o->size,
                  "Map side in pixels, every length of the config scaled with it (e.g. 1024: the "
                  "same layouts at 4x the resolution)")
      ->check(CLI::Range(16, 4096));
  cmd->add_option("--maps", o->maps, "Training maps; the other splits keep their ratio")
      ->check(cli::positive());
  cmd->add_option("--out", o->out, "Dataset directory (pix2pix aligned layout)");
  cmd->add_option("--seed", o->seed, "Dataset seed (overrides the config)")
      ->check(cli::non_negative());
  cmd->add_option("--threads", o->threads, "Worker threads (default: all cores)")
      ->check(cli::positive());
  cmd->add_option("--shard", o->shard, "Write only shard I of K (I/K), e.g. one job of an array");
  cmd->add_option("--splits", o->splits,
                  "Write only these splits (e.g. val,test_seen,test_unseen to evaluate a model "
                  "without its training maps); a later run with more completes the same dataset")
      ->delimiter(',')
      ->check(cli::one_of<datagen::Split>());
  cmd->add_flag("--merge", o->merge, "Join the shard manifests in --out into manifest.jsonl");
  cmd->add_flag("--print-config", o->print_config, "Print the resolved config and exit");
  cmd->add_option("--records", o->records,
                  "Write a record per sample written (docs/records.md, cganrrt.sample/1: its "
                  "split, family, truth and each stage's time) to this JSON Lines file");
  cmd->add_flag("--benchmark", o->benchmark,
                "Time a slice of --maps N training maps (plus the other splits' share) and "
                "extrapolate to the config's full size");
  cmd->callback([o] {
    const int rc = run(*o);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace cganrrt::apps
