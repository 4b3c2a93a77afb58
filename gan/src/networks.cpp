#include "cganrrt/gan/networks.hpp"

#include <algorithm>

#include "cganrrt/core/error.hpp"

namespace cganrrt::gan {

namespace {
namespace nn = torch::nn;

nn::Conv2d conv(int in, int out, int stride, bool bias) {
  return nn::Conv2d(nn::Conv2dOptions(in, out, 4).stride(stride).padding(1).bias(bias));
}
nn::ConvTranspose2d deconv(int in, int out, bool bias) {
  return nn::ConvTranspose2d(
      nn::ConvTranspose2dOptions(in, out, 4).stride(2).padding(1).bias(bias));
}
}  // namespace

UNetGeneratorImpl::UNetGeneratorImpl(const ModelConfig& config)
    : config_(config),
      dropout_at_inference_(config.dropout_at_inference),
      batch_stats_at_inference_(config.batch_stats_at_inference) {
  TORCH_CHECK(config.levels >= 5, "U-Net needs at least 5 levels, got ", config.levels);
  const int n = config.levels;
  for (int i = 0; i < n; ++i) {
    const int in = i == 0 ? config.in_channels() : width(i - 1);
    down.push_back(register_module("down" + std::to_string(i), conv(in, width(i), 2, false)));
    if (i > 0 && i < n - 1) {
      down_norm.push_back(
          register_module("down_norm" + std::to_string(i), nn::BatchNorm2d(width(i))));
    }
  }
  // up[i] maps level i back to the resolution of level i - 1 (up[0]: to the image).
  for (int i = 0; i < n; ++i) {
    const int in = i == n - 1 ? width(i) : 2 * width(i);
    const int out = i == 0 ? config.out_channels() : width(i - 1);
    up.push_back(register_module("up" + std::to_string(i), deconv(in, out, i == 0)));
    if (i > 0) {
      up_norm.push_back(register_module("up_norm" + std::to_string(i), nn::BatchNorm2d(out)));
    }
  }
}

int UNetGeneratorImpl::width(int level) const { return config_.ngf * (1 << std::min(level, 3)); }

bool UNetGeneratorImpl::has_dropout(int up_level) const {
  return decoder_has_dropout(config_, up_level);
}

void UNetGeneratorImpl::set_inference_modes(bool dropout, bool batch_stats) {
  dropout_at_inference_ = dropout;
  batch_stats_at_inference_ = batch_stats;
}

torch::Tensor UNetGeneratorImpl::norm(nn::BatchNorm2d& bn, const torch::Tensor& x) {
  const bool batch_stats = is_training() || batch_stats_at_inference_;
  // Batch statistics outside training leave the running ones as trained.
  const bool frozen = batch_stats && !is_training();
  const auto& o = bn->options;
  return torch::batch_norm(x, bn->weight, bn->bias, frozen ? torch::Tensor() : bn->running_mean,
                           frozen ? torch::Tensor() : bn->running_var, batch_stats,
                           o.momentum().value(), o.eps(), false);
}

torch::Tensor UNetGeneratorImpl::forward(torch::Tensor x) {
  const int n = config_.levels;
  TORCH_CHECK(x.dim() == 4 && x.size(1) == config_.in_channels(), "generator input must be N x ",
              config_.in_channels(), " x H x W, got ", x.sizes());
  TORCH_CHECK(x.size(2) % (1 << n) == 0 && x.size(3) % (1 << n) == 0,
              "generator input height and width must be divisible by ", 1 << n, ", got ",
              x.sizes());
  std::vector<torch::Tensor> skip(static_cast<std::size_t>(n));
  skip[0] = down[0]->forward(x);
  for (int i = 1; i < n; ++i) {
    torch::Tensor h = down[i]->forward(torch::leaky_relu(skip[i - 1], 0.2));
    if (i < n - 1) h = norm(down_norm[i - 1], h);
    skip[i] = h;
  }
  const bool dropout_on = is_training() || dropout_at_inference_;
  torch::Tensor y = skip[n - 1];
  for (int i = n - 1; i >= 0; --i) {
    if (i < n - 1) y = torch::cat({skip[i], y}, 1);
    y = up[i]->forward(torch::relu(y));
    if (i == 0) return config_.head == HeadKind::kRgb ? torch::tanh(y) : torch::sigmoid(y);
    y = norm(up_norm[i - 1], y);
    if (has_dropout(i)) y = torch::dropout(y, config_.dropout, dropout_on);
  }
  return y;
}

DiscriminatorImpl::DiscriminatorImpl(const ModelConfig& config)
    : kind_(config.discriminator), channels_(config.in_channels() + config.out_channels()) {
  int width = config.ndf;
  body_->push_back(conv(channels_, width, 2, true));
  body_->push_back(nn::LeakyReLU(nn::LeakyReLUOptions().negative_slope(0.2)));
  for (int i = 1; i <= config.d_layers; ++i) {
    const int next = config.ndf * (1 << std::min(i, 3));
    body_->push_back(conv(width, next, i < config.d_layers ? 2 : 1, false));
    body_->push_back(nn::BatchNorm2d(next));
    body_->push_back(nn::LeakyReLU(nn::LeakyReLUOptions().negative_slope(0.2)));
    width = next;
  }
  body_->push_back(conv(width, 1, 1, true));
  register_module("body", body_);
}

torch::Tensor DiscriminatorImpl::forward(torch::Tensor input_and_output) {
  TORCH_CHECK(input_and_output.dim() == 4 && input_and_output.size(1) == channels_,
              "discriminator input must be N x ", channels_, " x H x W (input and output), got ",
              input_and_output.sizes());
  torch::Tensor logits = body_->forward(input_and_output);
  if (kind_ == DiscriminatorKind::kImage) logits = logits.mean({2, 3}, true);
  return logits;
}

void init_weights(torch::nn::Module& module, std::uint64_t seed) {
  torch::manual_seed(seed);
  torch::NoGradGuard no_grad;
  for (auto& m : module.modules(/*include_self=*/false)) {
    if (auto* c = m->as<nn::Conv2d>()) {
      c->weight.normal_(0.0, 0.02);
      if (c->bias.defined()) c->bias.zero_();
    } else if (auto* t = m->as<nn::ConvTranspose2d>()) {
      t->weight.normal_(0.0, 0.02);
      if (t->bias.defined()) t->bias.zero_();
    } else if (auto* b = m->as<nn::BatchNorm2d>()) {
      b->weight.normal_(1.0, 0.02);
      b->bias.zero_();
    }
  }
}

}  // namespace cganrrt::gan
