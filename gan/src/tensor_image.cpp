#include "tensor_image.hpp"

#include <cstring>
#include <vector>

#include "cganrrt/core/error.hpp"
#include "cganrrt/core/render.hpp"
#include "cganrrt/gan/input_channels.hpp"
#include "cganrrt/gan/metrics.hpp"

namespace cganrrt::gan {

torch::Tensor to_tensor(const core::RgbImage& image) {
  auto hwc = torch::from_blob(const_cast<std::uint8_t*>(image.pixels.data()),
                              {image.height, image.width, 3}, torch::kUInt8);
  return hwc.permute({2, 0, 1}).to(torch::kFloat32).div(127.5).sub(1.0).unsqueeze(0).contiguous();
}

core::RgbImage to_image(const torch::Tensor& t) {
  torch::Tensor chw = (t.dim() == 4 ? t[0] : t).slice(0, 0, 3);
  chw = chw.detach().to(torch::kCPU).add(1.0).mul(127.5).round().clamp(0, 255).to(torch::kUInt8);
  const torch::Tensor hwc = chw.permute({1, 2, 0}).contiguous();
  core::RgbImage image(static_cast<int>(hwc.size(1)), static_cast<int>(hwc.size(0)));
  std::memcpy(image.pixels.data(), hwc.data_ptr<std::uint8_t>(), image.pixels.size());
  return image;
}

torch::Tensor model_input(const core::RgbImage& image, const ModelConfig& config,
                          const std::string& source, const VehicleCondition* car) {
  torch::Tensor rgb = to_tensor(image);
  if (config.in_channels() == 3) return rgb;
  std::vector<torch::Tensor> channels{rgb};
  std::vector<core::Grid<float>> extra =
      extra_input_channels(image, config, source, car != nullptr ? car->robot_radius : 0.0);
  if (config.vehicle.car()) {
    if (car == nullptr) {
      throw core::InputError(source + ": a car model needs the car it is asked about");
    }
    for (core::Grid<float>& c :
         vehicle_planes(config.vehicle, *car, image.width, image.height, source)) {
      extra.push_back(std::move(c));
    }
  }
  for (core::Grid<float>& c : extra) {
    channels.push_back(
        torch::from_blob(c.cells().data(), {1, 1, image.height, image.width}, torch::kFloat32)
            .clone());
  }
  return torch::cat(channels, 1);
}

core::Grid<float> to_probability(const torch::Tensor& output, int channel) {
  const torch::Tensor p = (output.dim() == 4 ? output[0][channel] : output[channel])
                              .detach()
                              .to(torch::kCPU, torch::kFloat)
                              .contiguous();
  core::Grid<float> probability(static_cast<int>(p.size(1)), static_cast<int>(p.size(0)));
  std::memcpy(probability.data(), p.data_ptr<float>(), probability.size() * sizeof(float));
  return probability;
}

core::RgbImage output_image(const core::RgbImage& input, const torch::Tensor& output,
                            const ModelConfig& config, double threshold) {
  if (config.head == HeadKind::kRgb) return to_image(output);
  core::RgbImage image = input;
  core::overlay_mask(image, probability_region(to_probability(output), threshold),
                     core::colors::kPath);
  return image;
}

}  // namespace cganrrt::gan
