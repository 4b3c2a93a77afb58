#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "cganrrt/core/image.hpp"
#include "cganrrt/gan/distributed.hpp"
#include "cganrrt/gan/gan_config.hpp"

namespace cganrrt::gan {

struct TrainOptions {
  std::string out;  // run directory: config.yaml, losses.csv, checkpoint.pt, best.pt, gen.pt
  bool resume = false;
  // checkpoint.pt or best.pt of an earlier run with the same model section: a new run starts from
  // its generator and discriminator weights (fresh optimizers, this config's schedule), e.g. to
  // fine-tune the bundled model on other maps or to train it longer. Not with resume.
  std::string init_from;
  std::string device = "cpu";
  std::string source = "config";  // names the config in messages
  // Polled between steps; true stops after writing a checkpoint (SIGINT/SIGTERM).
  std::function<bool()> should_stop;
  // Also writes the checkpoint between steps every this many seconds of training (0: only at
  // epoch ends and when stopped), so a run killed outright (SIGKILL, power loss) loses at most
  // that much. Not part of the config: it does not change what is trained.
  double checkpoint_every_s = 0.0;
  // After every step: (epoch, step in epoch, steps per epoch, samples/s of this epoch).
  std::function<void(int, int, int, double)> on_step;
  // Optional check of each validation prediction (input, target, output), e.g. the connectivity
  // test, which needs the planner and so lives outside this module; the share of true answers is
  // logged as val_connectivity.
  std::function<bool(const core::RgbImage&, const core::RgbImage&, const core::RgbImage&)>
      validation_check;
  // Data-parallel training (distributed_env_from_environment). Every rank trains on a disjoint
  // share of each epoch's shuffled order (the same seeded order on all ranks, padded to a multiple
  // of the world size, as PyTorch's DistributedSampler does); rank 0's weights are broadcast at the
  // start; gradients of D and of G are averaged by all-reduce before each optimizer step;
  // BatchNorm normalises with each rank's own batch statistics and its running statistics are
  // rank 0's (broadcast after every step, as DDP's broadcast_buffers). Validation is shared out
  // and summed. Rank 0 alone writes the run directory. --resume needs the same world size and
  // the run directory readable by every rank.
  DistributedEnv distributed;
};

struct EpochStats {
  int epoch = 0;  // 1-based
  double loss_d = 0.0;
  double loss_g_gan = 0.0;
  double loss_g_l1 = 0.0;
  double val_iou = 0.0;
  double val_dice = 0.0;
  double val_connectivity = -1.0;  // -1 when not measured
  // A heading model's: the share of the validation targets' heading pixels where the model's most
  // likely bin is one the target holds; -1 for a model without a heading output.
  double val_heading_hit = -1.0;
  double threshold = -1.0;  // the probability head's, chosen on validation; -1 otherwise
  double lr = 0.0;
  double seconds = 0.0;
  double samples_per_s = 0.0;
};

struct TrainReport {
  std::vector<EpochStats> epochs;  // every finished epoch, resumed runs included
  bool complete = false;           // all epochs done (false when stopped)
  double best_score = -1.0;        // of the exported epoch, by train.select_by
  // FNV-1a of every parameter and buffer of G and D at the end: equal on every rank of a
  // data-parallel run (checked at each epoch end).
  std::uint64_t weights_hash = 0;
  std::int64_t gradient_bytes_per_step = 0;  // all-reduced per rank and step (0: one process)
  double communication_s = 0.0;  // in the steps' collectives (waiting for others included)
  double waiting_s = 0.0;        // the part of it spent waiting for the slowest rank to arrive
  double training_s = 0.0;       // in training steps, this process (communication included)
};

// Trains the conditional GAN on a datagen directory (train split; val split for metrics).
// Checkpoints (G, D, both optimizers, epoch and step, RNG state, resolved config, loss history)
// are written atomically at every epoch end, when stopped and every checkpoint_every_s; resume
// continues exactly where the checkpoint was written. gen.pt is exported from the epoch with the
// best validation score (select_by).
TrainReport train(const GanConfig& config, const TrainOptions& options);

// Throughput of the training step (forward G, D update, G update) on random data of the config's
// size and batch, and the latency of one generator forward pass on a single image in inference
// mode; warm-up steps are excluded. Uses config.train.threads.
struct SpeedReport {
  double seconds_per_sample = 0.0;
  double inference_ms_median = 0.0;
  double inference_ms_first = 0.0;  // the first call, warm-up included
  int threads = 0;
  std::int64_t generator_parameters = 0;
};
SpeedReport measure_speed(const ModelConfig& model, const TrainConfig& train, int steps);

// One learning rate factor of the schedule: 1 for `epochs` epochs, then linear decay to 0.
double lr_factor(int epoch_index, int epochs, int epochs_decay);

}  // namespace cganrrt::gan
