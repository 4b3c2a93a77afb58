#pragma once

#include <torch/torch.h>

#include <string>

#include "cganrrt/core/grid.hpp"
#include "cganrrt/core/image.hpp"
#include "cganrrt/gan/gan_config.hpp"

namespace cganrrt::gan {

// RGB 8-bit <-> 1 x 3 x H x W float in [-1, 1]. to_image reads the first three channels.
torch::Tensor to_tensor(const core::RgbImage& image);
core::RgbImage to_image(const torch::Tensor& chw_or_nchw);

// The generator's input for an RGB input image: 1 x config.in_channels() x H x W, the RGB
// channels, then gan::extra_input_channels, then for a car model gan::vehicle_planes of `car`
// (required there, ignored by a point-robot model). `source` names the image in errors.
torch::Tensor model_input(const core::RgbImage& image, const ModelConfig& config,
                          const std::string& source, const VehicleCondition* car = nullptr);

// Channel `channel` of a probability-head output (1 x C x H x W or C x H x W) as an H x W grid:
// 0 the path probability, 1 + k heading bin k's.
core::Grid<float> to_probability(const torch::Tensor& output, int channel = 0);

// A generator output in the paper's convention, an RGB image with the region green: the output
// itself for the RGB head; for the probability head, `input` with path green wherever the
// probability is at least `threshold`.
core::RgbImage output_image(const core::RgbImage& input, const torch::Tensor& output,
                            const ModelConfig& config, double threshold);
inline core::RgbImage output_image(const core::RgbImage& input, const torch::Tensor& output,
                                   const ModelConfig& config) {
  return output_image(input, output, config, config.threshold);
}

}  // namespace cganrrt::gan
