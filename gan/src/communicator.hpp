#pragma once

#include <torch/torch.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "cganrrt/gan/distributed.hpp"

namespace cganrrt::gan {

// The collectives of data-parallel training over c10d: a TCPStore rendezvous hosted by rank 0
// and a ProcessGroupGloo. Every call is collective (all ranks make it, in the same order). A
// failure, such as a rank that died or a timeout (DistributedEnv::timeout_s), throws core::Error
// naming this rank.
class Communicator {
 public:
  explicit Communicator(const DistributedEnv& env);
  ~Communicator();
  Communicator(const Communicator&) = delete;
  Communicator& operator=(const Communicator&) = delete;

  int rank() const { return env_.rank; }
  int world_size() const { return env_.world_size; }

  // Rank 0's values into every rank's tensors, in place.
  void broadcast(const std::vector<torch::Tensor>& tensors);
  // Each parameter's gradient becomes its mean over the ranks, in place, through flattened
  // buckets of at most kBucketBytes (fewer, larger messages than one per tensor). A one-element
  // all-reduce goes first, so that the time waiting for the slowest rank to arrive is measured
  // apart from the buckets' transfer (wait_seconds).
  void average_gradients(const std::vector<torch::Tensor>& parameters);
  // Sums a (small) tensor over the ranks, in place.
  void sum(torch::Tensor& tensor);
  // Bytes of gradient each average_gradients call reduces (per rank).
  std::int64_t gradient_bytes(const std::vector<torch::Tensor>& parameters) const;

  static constexpr std::int64_t kBucketBytes = 25 << 20;  // as DDP's default bucket_cap_mb

  // Wall time spent in collectives so far (waiting for slower ranks included).
  double seconds() const { return seconds_; }
  // The part of it spent in average_gradients' first, one-element all-reduce: waiting for the
  // slowest rank to finish its backward pass (and one round trip).
  double wait_seconds() const { return wait_seconds_; }

 private:
  struct Impl;
  DistributedEnv env_;
  std::unique_ptr<Impl> impl_;
  double seconds_ = 0.0;
  double wait_seconds_ = 0.0;
};

}  // namespace cganrrt::gan
