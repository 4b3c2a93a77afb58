#include "train_command.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "cganrrt/core/config.hpp"
#include "cganrrt/core/enum.hpp"
#include "cganrrt/core/error.hpp"
#include "cganrrt/core/files.hpp"
#include "cganrrt/core/map_io.hpp"
#include "cganrrt/gan/backend.hpp"
#include "cganrrt/gan/distributed.hpp"
#include "cganrrt/gan/metrics.hpp"
#include "cganrrt/guided/region.hpp"
#include "cganrrt/planner/run_record.hpp"
#include "cli_checks.hpp"
#include "interrupt.hpp"
#include "progress.hpp"

namespace cganrrt::apps {
namespace {

struct TrainCommandOptions {
  int benchmark_steps = 0;
  std::string records;  // --records FILE: the run's or the benchmark's cganrrt.timing/1 records
  std::string config;
  std::string data;
  std::string out = "runs/train";
  bool resume = false;
  std::string init;
  std::string device = "cpu";
  double checkpoint_minutes = 10.0;
};

// The benchmark's timing record of one implementation (docs/records.md).
nlohmann::ordered_json speed_record(const std::string& config_file, const std::string& row,
                                    const gan::GanConfig& config, int threads,
                                    double seconds_per_sample, double inference_ms,
                                    double first_inference_ms) {
  nlohmann::ordered_json stages = {{"training a sample", 1e3 * seconds_per_sample},
                                   {"inference", inference_ms}};
  if (first_inference_ms > 0) stages["first inference"] = first_inference_ms;
  return planner::timing_record("train --benchmark", config_file + ": " + row,
                                {{"config", config_file}}, std::move(stages),
                                {{"batch", config.train.batch_size}, {"threads", threads}});
}

// A training run's timing record (docs/records.md): the wall time a training sample took over
// the run's epochs (those of a run it resumed included) and, for a data-parallel run, rank 0's
// time in training steps and the collectives' share of it.
nlohmann::ordered_json run_record(const std::string& config_file, const gan::GanConfig& config,
                                  const gan::TrainReport& r, int ranks) {
  double seconds = 0.0;
  double samples = 0.0;
  for (const auto& e : r.epochs) {
    seconds += e.seconds;
    samples += e.samples_per_s * e.seconds;
  }
  nlohmann::ordered_json stages = {{"a sample", 1e3 * seconds / samples}};
  if (ranks > 1) {
    stages["training steps"] = 1e3 * r.training_s;
    stages["collectives"] = 1e3 * r.communication_s;
    stages["waiting for the slowest rank"] = 1e3 * r.waiting_s;
    stages["transfer"] = 1e3 * (r.communication_s - r.waiting_s);
  }
  const int threads = config.train.threads;
  return planner::timing_record(
      "train", fmt::format("{}: ranks {}, threads {}", config_file, ranks, threads),
      {{"config", config_file}}, std::move(stages),
      {{"ranks", ranks},
       {"threads", threads},
       {"batch", config.train.batch_size},
       {"samples", std::llround(samples)},
       {"gradient kB a step", r.gradient_bytes_per_step / 1000}});
}

// C++ training throughput and inference latency next to the Python reference (same libtorch,
// same architecture and batch) when Debian's python3-torch is installed; with `records`, both as
// timing records there.
int run_benchmark(const gan::GanConfig& config, const TrainCommandOptions& o) {
  if (!o.records.empty()) core::check_writable(o.records);
  const int steps = o.benchmark_steps;
  const gan::SpeedReport r = gan::torch_backend().measure_speed(config.model, config.train, steps);
  std::vector<nlohmann::ordered_json> lines{
      speed_record(o.config, "C++", config, r.threads, r.seconds_per_sample, r.inference_ms_median,
                   r.inference_ms_first)};
  const auto write = [&] {
    if (!o.records.empty()) planner::write_json_lines(o.records, lines);
  };
  std::printf(
      "model: %d px, ngf %d, ndf %d, %d levels, batch %d, %d threads, %.2f M generator "
      "parameters\n",
      config.model.image_size, config.model.ngf, config.model.ndf, config.model.levels,
      config.train.batch_size, r.threads, static_cast<double>(r.generator_parameters) / 1e6);
  std::printf(
      "C++    training %.4f s/sample (%.1f samples/s); inference median %.1f ms (first "
      "call %.1f ms)\n",
      r.seconds_per_sample, 1.0 / r.seconds_per_sample, r.inference_ms_median,
      r.inference_ms_first);
  const std::string script = std::string(CGANRRT_SOURCE_DIR) + "/bench/train_reference.py";
  if (std::system("/usr/bin/python3 -c 'import torch' >/dev/null 2>&1") != 0) {
    std::printf(
        "Python reference skipped: /usr/bin/python3 has no torch (apt-get install "
        "python3-torch)\n");
    write();
    return 0;
  }
  const gan::ModelConfig& m = config.model;
  const gan::TrainConfig& t = config.train;
  char cmd[1024];
  std::snprintf(cmd, sizeof cmd,
                "OPENBLAS_NUM_THREADS=1 /usr/bin/python3 %s --image-size %d --ngf %d --ndf %d "
                "--levels %d --d-layers %d --batch %d --threads %d --steps %d --in-channels %d "
                "--head %s --lambda-gan %.17g --lambda-l1 %.17g --pos-weight %.17g "
                "--lambda-dice %.17g",
                script.c_str(), m.image_size, m.ngf, m.ndf, m.levels, m.d_layers, t.batch_size,
                r.threads, steps, m.in_channels(), std::string(core::enum_name(m.head)).c_str(),
                t.lambda_gan, t.lambda_l1, t.bce_pos_weight, t.lambda_dice);
  FILE* pipe = popen(cmd, "r");
  if (pipe == nullptr) throw core::Error("cannot run the Python reference");
  char line[512] = {0};
  double py = 0.0;
  double py_ms = 0.0;
  while (std::fgets(line, sizeof line, pipe) != nullptr) {
    std::sscanf(line, "python seconds_per_sample=%lf inference_ms_median=%lf", &py, &py_ms);
  }
  pclose(pipe);
  if (py <= 0) throw core::Error("the Python reference printed no timing: " + std::string(cmd));
  std::printf("Python training %.4f s/sample (%.1f samples/s); inference median %.1f ms\n", py,
              1.0 / py, py_ms);
  std::printf("ratio  C++ / Python throughput: %.2fx; inference %.1f ms\n",
              py / r.seconds_per_sample, r.inference_ms_median);
  lines.push_back(speed_record(o.config, "Python", config, r.threads, py, py_ms, 0));
  write();
  if (m.discriminator != gan::DiscriminatorKind::kPatch || t.lambda_cldice > 0) {
    std::printf(
        "note   the Python reference trains with a PatchGAN and without clDice; this config "
        "trains something else, so the ratio compares different work\n");
  }
  return 0;
}

int run_train(const TrainCommandOptions& o) {
  gan::GanConfig config = core::ConfigReader::read_file<gan::GanConfig>(o.config);
  if (o.benchmark_steps > 0) return run_benchmark(config, o);
  if (!o.records.empty()) core::check_writable(o.records);
  if (!o.data.empty()) config.train.data = o.data;
  gan::TrainOptions options;
  options.out = o.out;
  options.resume = o.resume;
  options.init_from = o.init;
  if (!o.init.empty()) spdlog::info("starting from the weights of {}", o.init);
  options.device = o.device;
  options.source = o.config;
  options.checkpoint_every_s = 60.0 * o.checkpoint_minutes;
  options.distributed = gan::distributed_env_from_environment();
  const gan::DistributedEnv& dist = options.distributed;
  if (dist.active()) {
    spdlog::set_pattern(fmt::format("[%l] rank {}/{}: %v", dist.rank, dist.world_size));
    spdlog::info("data-parallel training: rendezvous at {}:{}, collective timeout {:.0f} s",
                 dist.master_addr, dist.master_port, dist.timeout_s);
  }
  options.should_stop = [] { return interrupted(); };
  // The paper's connectivity test on each validation prediction (RRT in the predicted region).
  const double disc_radius = config.model.disc_radius;
  options.validation_check = [disc_radius](const core::RgbImage& input, const core::RgbImage&,
                                           const core::RgbImage& output) {
    const auto problem = guided::problem_from_image(input);
    if (!problem) return false;
    const core::OccupancyGrid map = core::occupancy_from_image(input);
    const core::OccupancyGrid region =
        guided::region_map(map, gan::region_weights(output, map), *problem, disc_radius);
    return guided::connects_in_region(region, *problem, 20000, 1);
  };
  // One progress bar per epoch, so its rate and ETA are the epoch's.
  std::unique_ptr<Progress> bar;
  int current_epoch = 0;
  options.on_step = [&](int epoch, int step, int steps, double) {
    if (dist.rank != 0) return;  // one progress bar, rank 0's
    if (epoch != current_epoch || !bar) {
      if (bar) bar->finish();
      bar = std::make_unique<Progress>("train epoch " + std::to_string(epoch), "steps");
      current_epoch = epoch;
    }
    bar->update(static_cast<std::size_t>(step), static_cast<std::size_t>(steps));
  };
  const gan::TrainReport r = [&] {
    const InterruptScope polled_while_training;
    return gan::torch_backend().train(config, options);
  }();
  if (bar) bar->finish();
  for (const auto& e : r.epochs) {
    spdlog::info(
        "epoch {}: loss D {:.4f}, G gan {:.4f}, G L1 {:.4f}, val IoU {:.4f}, Dice "
        "{:.4f}, lr {:.2e}, {:.1f} samples/s",
        e.epoch, e.loss_d, e.loss_g_gan, e.loss_g_l1, e.val_iou, e.val_dice, e.lr, e.samples_per_s);
    if (e.threshold >= 0) spdlog::info("epoch {}: region threshold {:.1f}", e.epoch, e.threshold);
    if (e.val_heading_hit >= 0) {
      spdlog::info("epoch {}: headings right on {:.1f}% of the validation targets' pixels", e.epoch,
                   100 * e.val_heading_hit);
    }
  }
  spdlog::info("weights fnv1a {:016x}", r.weights_hash);
  if (dist.active()) {
    const auto share = [&](double s) { return r.training_s > 0 ? 100.0 * s / r.training_s : 0.0; };
    spdlog::info(
        "all-reduced {:.2f} MB of gradients per step; {:.1f} s of {:.1f} s in training steps "
        "were collectives ({:.1f}%: {:.1f}% waiting for the slowest rank, {:.1f}% transfer)",
        static_cast<double>(r.gradient_bytes_per_step) / 1e6, r.communication_s, r.training_s,
        share(r.communication_s), share(r.waiting_s), share(r.communication_s - r.waiting_s));
  }
  if (!r.complete) {
    spdlog::warn("stopped; checkpoint written to {}/checkpoint.pt; continue with --resume", o.out);
    return kExitInterrupted;
  }
  spdlog::info(
      "done: best validation score {:.4f} (train.select_by); generator exported to {}/gen.pt",
      r.best_score, o.out);
  if (!o.records.empty() && dist.rank == 0) {
    planner::write_json_lines(o.records, {run_record(o.config, config, r, dist.world_size)});
  }
  return 0;
}

}  // namespace

void setup_train_command(CLI::App& app) {
  auto o = std::make_shared<TrainCommandOptions>();
  CLI::App* cmd = app.add_subcommand("train", "Train the conditional GAN and export gen.pt");
  cmd->add_option("--config", o->config, "YAML training config (configs/cpu.yaml, paper.yaml)")
      ->required();
  cmd->add_option("--data", o->data, "Dataset directory (overrides train.data)");
  cmd->add_option("--out", o->out, "Run directory")->capture_default_str();
  cmd->add_flag("--resume", o->resume, "Continue the run in --out from its checkpoint");
  cmd->add_option("--init", o->init,
                  "Start a new run from the G and D weights of another run's checkpoint.pt or "
                  "best.pt (same model section; fresh optimizers and this config's schedule): "
                  "fine-tuning, or training longer");
  cmd->add_option("--benchmark", o->benchmark_steps,
                  "Time N training steps of the config's model on random data (and the Python "
                  "reference) instead of training")
      ->check(cli::positive());
  cmd->add_option("--records", o->records,
                  "Write the finished run's time a sample and, on rank 0 of a data-parallel run, "
                  "its collectives' time as a cganrrt.timing/1 record (JSON Lines) to FILE; with "
                  "--benchmark, the benchmark's figures (C++ and the Python reference)");
  cmd->add_option("--device", o->device, "cpu or cuda (needs a CUDA LibTorch)")
      ->capture_default_str();
  cmd->add_option("--checkpoint-minutes", o->checkpoint_minutes,
                  "Also write the checkpoint every this many minutes within an epoch, so a run "
                  "killed outright loses at most that much (0 = at epoch ends and on "
                  "SIGINT/SIGTERM only)")
      ->capture_default_str()
      ->check(cli::non_negative());
  cmd->callback([o] {
    const int rc = run_train(*o);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace cganrrt::apps
