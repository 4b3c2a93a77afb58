#pragma once

#include <torch/torch.h>

#include "cganrrt/core/image.hpp"

namespace cganrrt::gan {

// RGB 8-bit <-> 1 x 3 x H x W float in [-1, 1].
torch::Tensor to_tensor(const core::RgbImage& image);
core::RgbImage to_image(const torch::Tensor& chw_or_nchw);

}  // namespace cganrrt::gan
