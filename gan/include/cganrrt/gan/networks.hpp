#pragma once

// LibTorch modules of the conditional GAN. Only gan/ sources and the tests include this header.
#include <torch/torch.h>

#include <vector>

#include "cganrrt/gan/gan_config.hpp"

namespace cganrrt::gan {

// Whether decoder block `up_level` has dropout: the three blocks after the innermost one.
inline bool decoder_has_dropout(const ModelConfig& config, int up_level) {
  return up_level >= config.levels - 4 && up_level <= config.levels - 2;
}

// The pix2pix U-Net. Encoder: C(ngf) without norm, then LeakyReLU(0.2) -> Conv -> BatchNorm with
// widths doubling up to 8 ngf; the innermost block has no norm. Decoder: ReLU -> ConvTranspose ->
// BatchNorm (+ Dropout in the three blocks after the innermost), skip connections by
// concatenation; the outermost ConvTranspose has a bias and ends in Tanh (RGB head) or a
// sigmoid (probability head, one channel). Convs followed by
// BatchNorm have no bias. Images are RGB in [-1, 1], NCHW; the input has
// ModelConfig::in_channels() channels (RGB first, then gan::extra_input_channels).
class UNetGeneratorImpl : public torch::nn::Module {
 public:
  explicit UNetGeneratorImpl(const ModelConfig& config);
  torch::Tensor forward(torch::Tensor x);

  // Dropout and batch statistics outside training follow the config; these override it.
  void set_inference_modes(bool dropout, bool batch_stats);
  const ModelConfig& config() const { return config_; }
  // The probability head's region threshold, as the trainer chooses it on validation.
  void set_threshold(double threshold) { config_.threshold = threshold; }
  int width(int level) const;  // channels of encoder level i
  bool has_dropout(int up_level) const;

  std::vector<torch::nn::Conv2d> down;
  std::vector<torch::nn::BatchNorm2d> down_norm;  // for levels 1 .. levels-2
  std::vector<torch::nn::ConvTranspose2d> up;
  std::vector<torch::nn::BatchNorm2d> up_norm;  // for levels 1 .. levels-1

 private:
  torch::Tensor norm(torch::nn::BatchNorm2d& bn, const torch::Tensor& x);
  ModelConfig config_;
  bool dropout_at_inference_;
  bool batch_stats_at_inference_;
};
TORCH_MODULE(UNetGenerator);

// PatchGAN on concat(input, output): C(ndf) s2 without norm, then d_layers - 1 strided and one
// stride-1 Conv -> BatchNorm -> LeakyReLU(0.2), then Conv -> 1 logit per patch (or averaged to one
// per image).
class DiscriminatorImpl : public torch::nn::Module {
 public:
  explicit DiscriminatorImpl(const ModelConfig& config);
  torch::Tensor forward(torch::Tensor input_and_output);

 private:
  torch::nn::Sequential body_;
  DiscriminatorKind kind_;
  int channels_;  // the generator's input and output channels
};
TORCH_MODULE(Discriminator);

// N(0, 0.02) for conv weights, N(1, 0.02) for BatchNorm weights, zero biases.
void init_weights(torch::nn::Module& module, std::uint64_t seed);

}  // namespace cganrrt::gan
