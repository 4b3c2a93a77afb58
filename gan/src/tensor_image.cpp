#include "tensor_image.hpp"

#include <cstring>

namespace cganrrt::gan {

torch::Tensor to_tensor(const core::RgbImage& image) {
  auto hwc = torch::from_blob(const_cast<std::uint8_t*>(image.pixels.data()),
                              {image.height, image.width, 3}, torch::kUInt8);
  return hwc.permute({2, 0, 1}).to(torch::kFloat32).div(127.5).sub(1.0).unsqueeze(0).contiguous();
}

core::RgbImage to_image(const torch::Tensor& t) {
  torch::Tensor chw = t.dim() == 4 ? t[0] : t;
  chw = chw.detach().to(torch::kCPU).add(1.0).mul(127.5).round().clamp(0, 255).to(torch::kUInt8);
  const torch::Tensor hwc = chw.permute({1, 2, 0}).contiguous();
  core::RgbImage image(static_cast<int>(hwc.size(1)), static_cast<int>(hwc.size(0)));
  std::memcpy(image.pixels.data(), hwc.data_ptr<std::uint8_t>(), image.pixels.size());
  return image;
}

}  // namespace cganrrt::gan
