#pragma once

// A training run's checkpoint: G, D and both optimizers, the position within the epoch, the best
// validation score, the RNG, the config and the loss history, so that a resumed run continues
// bit for bit; and --init's start from another run's weights.
#include <torch/torch.h>

#include <filesystem>
#include <string>

#include "cganrrt/gan/gan_config.hpp"
#include "cganrrt/gan/networks.hpp"

namespace cganrrt::gan {

// Progress within an epoch, so that a stopped run resumes at the same step.
struct Position {
  int epoch = 0;  // 0-based epoch in progress
  int step = 0;   // steps of it already done
  double sum_d = 0.0;
  double sum_gan = 0.0;
  double sum_l1 = 0.0;
  double seconds = 0.0;  // training time spent in this epoch so far
};

// The networks and optimizers a checkpoint holds.
struct Networks {
  UNetGenerator& g;
  Discriminator& d;
  torch::optim::Adam& opt_g;
  torch::optim::Adam& opt_d;
};

// What a checkpoint holds beside the networks (and the RNG).
struct CheckpointState {
  Position position;
  double best_score = -1.0;
  int world_size = 1;       // the ranks whose steps the position counts
  std::string config_yaml;  // the run's resolved config
  std::string history_csv;  // losses.csv so far
};

// Writes `file` atomically.
void save_checkpoint(const std::filesystem::path& file, Networks nets,
                     const CheckpointState& state);
// Loads a checkpoint of this run into `nets` and the default RNG. Throws core::InputError naming
// the file when it is unreadable, was written with another config than `config_yaml` (compared
// as read back, so a key added since is no difference) or by another number of ranks.
CheckpointState load_checkpoint(const std::filesystem::path& file, Networks nets,
                                const torch::Device& device, const std::string& config_yaml,
                                int world_size);
// --init: G's and D's weights from another run's checkpoint.pt or best.pt. Throws
// core::InputError naming the file and the differing keys when its model section is not `model`
// (`source` names the config in the message).
void load_weights(const std::filesystem::path& file, UNetGenerator& g, Discriminator& d,
                  const torch::Device& device, const ModelConfig& model, const std::string& source);

}  // namespace cganrrt::gan
