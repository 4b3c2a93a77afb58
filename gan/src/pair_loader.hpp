#pragma once

// Training pairs: an aligned dataset image (input | target) as tensors under a symmetry of the
// square, and the batches of an epoch, shuffled and sharded over ranks.
#include <torch/torch.h>

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "cganrrt/core/rng.hpp"
#include "cganrrt/gan/gan_config.hpp"
#include "training_images.hpp"

namespace cganrrt::gan {

struct Pair {
  torch::Tensor input;  // ModelConfig::in_channels() x S x S
  // 3 x S x S, or for the probability head 1 x S x S (0 or 1), then with a heading output its
  // core::kHeadingBins planes (0 or 1)
  torch::Tensor target;
};

// The symmetry of the square a pair is seen under.
struct Symmetry {
  bool flip_h = false;
  bool flip_v = false;
  bool transpose = false;
};

// One pix2pix "aligned" image: input and target side by side; with train.target focal, the
// target is the input's focal corridor instead (gan::focal_target). The input's extra channels
// (model.input_*) are computed after the symmetry, so that the coordinates stay coordinates.
Pair load_pair(const TrainingImage& from, const ModelConfig& model, const TrainConfig& train,
               Symmetry sym = {});

struct Batch {
  torch::Tensor input;
  torch::Tensor target;
};

class Loader {
 public:
  Loader(std::vector<TrainingImage> files, const ModelConfig& model, const TrainConfig& train)
      : files_(std::move(files)), model_(model), train_(train) {}
  std::size_t size() const { return files_.size(); }
  // Samples per step and rank: accumulate micro-batches of batch_size.
  std::size_t per_step() const {
    return static_cast<std::size_t>(train_.batch_size) *
           static_cast<std::size_t>(train_.accumulate);
  }
  int steps(std::size_t shard_size) const {
    return static_cast<int>((shard_size + per_step() - 1) / per_step());
  }
  // Rank `rank`'s share of an epoch's order: every world-th index from `rank`, the order padded
  // by wrapping to a multiple of `world` first (PyTorch's DistributedSampler), so that every rank
  // takes as many steps.
  static std::size_t shard_size(std::size_t n, int world) {
    const std::size_t w = static_cast<std::size_t>(world);
    return (n + w - 1) / w;
  }
  static std::vector<std::size_t> shard(const std::vector<std::size_t>& order, int rank,
                                        int world) {
    if (world == 1) return order;
    const std::size_t w = static_cast<std::size_t>(world);
    const std::size_t total = shard_size(order.size(), world) * w;
    std::vector<std::size_t> out;
    for (std::size_t i = static_cast<std::size_t>(rank); i < total; i += w) {
      out.push_back(order[i % order.size()]);
    }
    return out;
  }
  // The shuffled order of an epoch; a function of the seed and the epoch only.
  std::vector<std::size_t> order(int epoch) const {
    std::vector<std::size_t> idx(files_.size());
    for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
    core::Rng rng = core::Rng::for_stream(train_.seed, static_cast<std::uint64_t>(epoch));
    for (std::size_t i = idx.size(); i > 1; --i) std::swap(idx[i - 1], idx[rng.below(i)]);
    return idx;
  }
  // The batch of `step` in an epoch's `order`: its pairs loaded on loader_threads threads, each
  // under the symmetry drawn for (epoch, index).
  Batch batch(const std::vector<std::size_t>& order, int epoch, int step) const;

 private:
  std::vector<TrainingImage> files_;
  ModelConfig model_;
  TrainConfig train_;
};

}  // namespace cganrrt::gan
