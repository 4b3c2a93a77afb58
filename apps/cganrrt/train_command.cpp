#include "train_command.hpp"

#include <spdlog/spdlog.h>

#include <atomic>
#include <csignal>
#include <memory>

#include "cganrrt/core/config.hpp"
#include "cganrrt/core/error.hpp"
#include "cganrrt/gan/trainer.hpp"
#include "progress.hpp"

namespace cganrrt::apps {
namespace {

std::atomic<bool> g_stop{false};
extern "C" void on_train_signal(int) { g_stop = true; }

struct TrainCommandOptions {
  std::string config;
  std::string data;
  std::string out = "runs/train";
  bool resume = false;
  std::string device = "cpu";
};

int run_train(const TrainCommandOptions& o) {
  gan::GanConfig config = core::ConfigReader::read_file<gan::GanConfig>(o.config);
  if (!o.data.empty()) config.train.data = o.data;
  gan::TrainOptions options;
  options.out = o.out;
  options.resume = o.resume;
  options.device = o.device;
  options.source = o.config;
  std::signal(SIGINT, on_train_signal);
  std::signal(SIGTERM, on_train_signal);
  options.should_stop = [] { return g_stop.load(); };
  auto bar = std::make_shared<Progress>("train", "steps");
  int current_epoch = 0;
  options.on_step = [&, bar](int epoch, int step, int steps, double rate) {
    if (epoch != current_epoch) {
      bar->finish();
      current_epoch = epoch;
    }
    (void)rate;
    bar->update(static_cast<std::size_t>(step), static_cast<std::size_t>(steps),
                static_cast<std::size_t>(step));
  };
  const gan::TrainReport r = gan::train(config, options);
  bar->finish();
  for (const auto& e : r.epochs) {
    spdlog::info(
        "epoch {}: loss D {:.4f}, G gan {:.4f}, G L1 {:.4f}, val IoU {:.4f}, Dice "
        "{:.4f}, lr {:.2e}, {:.1f} samples/s",
        e.epoch, e.loss_d, e.loss_g_gan, e.loss_g_l1, e.val_iou, e.val_dice, e.lr, e.samples_per_s);
  }
  if (!r.complete) {
    spdlog::warn("stopped; checkpoint written to {}/checkpoint.pt; continue with --resume", o.out);
    return 130;
  }
  spdlog::info("done: best validation IoU {:.4f}; generator exported to {}/gen.pt", r.best_iou,
               o.out);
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
  cmd->add_option("--device", o->device, "cpu or cuda (needs a CUDA LibTorch)")
      ->capture_default_str();
  cmd->callback([o] {
    const int rc = run_train(*o);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace cganrrt::apps
