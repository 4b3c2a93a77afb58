#include "communicator.hpp"

#include <torch/csrc/distributed/c10d/PrefixStore.hpp>
#include <torch/csrc/distributed/c10d/ProcessGroupGloo.hpp>
#include <torch/csrc/distributed/c10d/TCPStore.hpp>

#include <chrono>
#include <cstdlib>
#include <string>

#include "cganrrt/core/error.hpp"

namespace cganrrt::gan {

struct Communicator::Impl {
  c10::intrusive_ptr<c10d::Store> store;
  c10::intrusive_ptr<c10d::ProcessGroupGloo> group;
};

namespace {

bool loopback(const std::string& host) {
  return host == "localhost" || host.rfind("127.", 0) == 0 || host == "::1";
}

}  // namespace

Communicator::Communicator(const DistributedEnv& env) : env_(env), impl_(std::make_unique<Impl>()) {
  const auto timeout = std::chrono::milliseconds(static_cast<std::int64_t>(env.timeout_s * 1000));
  const std::string where = "rank " + std::to_string(env.rank) + " of " +
                            std::to_string(env.world_size) + ": rendezvous at " + env.master_addr +
                            ":" + std::to_string(env.master_port);
  try {
    c10d::TCPStoreOptions options;
    options.port = static_cast<std::uint16_t>(env.master_port);
    // Newer torchrun agents host the store themselves on MASTER_PORT and say so; then every rank
    // is a client, as in PyTorch's env:// rendezvous.
    const char* agent_store = std::getenv("TORCHELASTIC_USE_AGENT_STORE");
    options.isServer =
        env.rank == 0 && !(agent_store != nullptr && std::string(agent_store) == "True");
    options.numWorkers = static_cast<std::size_t>(env.world_size);
    options.waitWorkers = true;
    options.timeout = timeout;
    // Our keys under a prefix of their own, apart from whatever else uses the store.
    impl_->store = c10::make_intrusive<c10d::PrefixStore>(
        "cganrrt", c10::make_intrusive<c10d::TCPStore>(env.master_addr, options));
    auto gloo = c10d::ProcessGroupGloo::Options::create(timeout);
    // On one machine, loopback; across machines, $GLOO_SOCKET_IFNAME or the host's own address.
    const char* interface = std::getenv("GLOO_SOCKET_IFNAME");
    if (loopback(env.master_addr)) {
      gloo->devices.push_back(c10d::ProcessGroupGloo::createDeviceForHostname("127.0.0.1"));
    } else if (interface != nullptr && *interface != 0) {
      gloo->devices.push_back(c10d::ProcessGroupGloo::createDeviceForInterface(interface));
    } else {
      gloo->devices.push_back(c10d::ProcessGroupGloo::createDefaultDevice());
    }
    impl_->group =
        c10::make_intrusive<c10d::ProcessGroupGloo>(impl_->store, env.rank, env.world_size, gloo);
  } catch (const std::exception& e) {
    const std::string what = e.what();
    throw core::Error(where + " failed within " + std::to_string(env.timeout_s) +
                      " s (are all WORLD_SIZE ranks started, is MASTER_PORT free?): " +
                      what.substr(0, what.find('\n')));
  }
}

Communicator::~Communicator() = default;

namespace {

template <class F>
void collective(const DistributedEnv& env, double& seconds, const char* what, F&& call) {
  const auto t0 = std::chrono::steady_clock::now();
  try {
    call()->wait();
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  } catch (const std::exception& e) {
    const std::string message = e.what();
    throw core::Error("rank " + std::to_string(env.rank) + " of " + std::to_string(env.world_size) +
                      ": " + what + " failed (another rank stopped, or no answer within " +
                      std::to_string(static_cast<int>(env.timeout_s)) +
                      " s): " + message.substr(0, message.find('\n')));
  }
}

}  // namespace

void Communicator::broadcast(const std::vector<torch::Tensor>& tensors) {
  torch::NoGradGuard no_grad;
  // One flat message per dtype (running statistics are float, their counters int64).
  std::vector<bool> done(tensors.size(), false);
  for (std::size_t first = 0; first < tensors.size(); ++first) {
    if (done[first]) continue;
    std::vector<std::size_t> group;
    for (std::size_t i = first; i < tensors.size(); ++i) {
      if (!done[i] && tensors[i].scalar_type() == tensors[first].scalar_type()) {
        group.push_back(i);
        done[i] = true;
      }
    }
    std::vector<torch::Tensor> flat;
    for (std::size_t i : group) flat.push_back(tensors[i].reshape({-1}));
    std::vector<at::Tensor> message{torch::cat(flat)};
    collective(env_, seconds_, "broadcast", [&] { return impl_->group->broadcast(message); });
    std::int64_t offset = 0;
    for (std::size_t i : group) {
      const std::int64_t n = tensors[i].numel();
      tensors[i].copy_(message[0].narrow(0, offset, n).view_as(tensors[i]));
      offset += n;
    }
  }
}

void Communicator::average_gradients(const std::vector<torch::Tensor>& parameters) {
  torch::NoGradGuard no_grad;
  std::vector<torch::Tensor> grads;
  for (const torch::Tensor& p : parameters) {
    if (p.grad().defined()) grads.push_back(p.grad());
  }
  if (grads.empty()) return;
  {
    std::vector<at::Tensor> arrival{torch::zeros({1}, grads[0].options())};
    const double before = seconds_;
    collective(env_, seconds_, "gradient all-reduce",
               [&] { return impl_->group->allreduce(arrival); });
    wait_seconds_ += seconds_ - before;
  }
  const double scale = 1.0 / env_.world_size;
  std::size_t begin = 0;
  while (begin < grads.size()) {
    // One bucket: consecutive gradients up to kBucketBytes (at least one).
    std::size_t end = begin;
    std::int64_t bytes = 0;
    while (end < grads.size() && (end == begin || bytes + grads[end].nbytes() <=
                                                      static_cast<std::size_t>(kBucketBytes))) {
      bytes += static_cast<std::int64_t>(grads[end].nbytes());
      ++end;
    }
    std::vector<torch::Tensor> flat;
    for (std::size_t i = begin; i < end; ++i) flat.push_back(grads[i].reshape({-1}));
    std::vector<at::Tensor> bucket{torch::cat(flat)};
    collective(env_, seconds_, "gradient all-reduce",
               [&] { return impl_->group->allreduce(bucket); });
    bucket[0].mul_(scale);
    std::int64_t offset = 0;
    for (std::size_t i = begin; i < end; ++i) {
      const std::int64_t n = grads[i].numel();
      grads[i].copy_(bucket[0].narrow(0, offset, n).view_as(grads[i]));
      offset += n;
    }
    begin = end;
  }
}

void Communicator::sum(torch::Tensor& tensor) {
  std::vector<at::Tensor> one{tensor};
  collective(env_, seconds_, "all-reduce", [&] { return impl_->group->allreduce(one); });
}

std::int64_t Communicator::gradient_bytes(const std::vector<torch::Tensor>& parameters) const {
  std::int64_t bytes = 0;
  for (const torch::Tensor& p : parameters) bytes += static_cast<std::int64_t>(p.nbytes());
  return bytes;
}

}  // namespace cganrrt::gan
