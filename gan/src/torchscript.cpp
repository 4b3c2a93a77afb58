#include "cganrrt/gan/torchscript.hpp"

#include <torch/script.h>

#include <nlohmann/json.hpp>

#include <sstream>

#include "cganrrt/core/files.hpp"

namespace cganrrt::gan {
namespace {

std::string flat(const std::string& name) {
  std::string out = name;
  for (char& c : out) {
    if (c == '.') c = '_';
  }
  return out;
}

std::string norm_args(const std::string& prefix) {
  return "self." + prefix + "_weight, self." + prefix + "_bias, self." + prefix +
         "_running_mean, self." + prefix + "_running_var";
}

// TorchScript source of the U-Net forward pass, the same operations as UNetGeneratorImpl.
std::string forward_source(UNetGeneratorImpl& g) {
  const ModelConfig& c = g.config();
  const int n = c.levels;
  std::ostringstream s;
  s << "def norm(self, x: Tensor, w: Tensor, b: Tensor, m: Tensor, v: Tensor) -> Tensor:\n"
    << "    return torch.batch_norm(x, w, b, m, v, self.batch_stats or self.training, 0.1, "
       "1e-05, False)\n\n"
    << "def forward(self, x: Tensor) -> Tensor:\n"
    << "    s0 = torch.conv2d(x, self.down0_weight, None, [2, 2], [1, 1])\n";
  for (int i = 1; i < n; ++i) {
    s << "    s" << i << " = torch.conv2d(torch.leaky_relu(s" << i - 1 << ", 0.2), self.down" << i
      << "_weight, None, [2, 2], [1, 1])\n";
    if (i < n - 1) {
      s << "    s" << i << " = self.norm(s" << i << ", "
        << norm_args("down_norm" + std::to_string(i)) << ")\n";
    }
  }
  s << "    y = s" << n - 1 << "\n";
  for (int i = n - 1; i >= 0; --i) {
    if (i < n - 1) s << "    y = torch.cat([s" << i << ", y], 1)\n";
    s << "    y = torch.conv_transpose2d(torch.relu(y), self.up" << i << "_weight, "
      << (i == 0 ? "self.up0_bias" : "None") << ", [2, 2], [1, 1])\n";
    if (i == 0) {
      s << "    return torch.tanh(y)\n";
      break;
    }
    s << "    y = self.norm(y, " << norm_args("up_norm" + std::to_string(i)) << ")\n";
    if (g.has_dropout(i)) {
      s << "    y = torch.dropout(y, " << c.dropout << ", self.dropout_active or self.training)\n";
    }
  }
  return s.str();
}

}  // namespace

std::string generator_metadata(const ModelConfig& config) {
  const nlohmann::json model = {
      {"image_size", config.image_size},
      {"ngf", config.ngf},
      {"ndf", config.ndf},
      {"levels", config.levels},
      {"d_layers", config.d_layers},
      {"discriminator", std::string(core::enum_name(config.discriminator))},
      {"dropout", config.dropout},
      {"dropout_at_inference", config.dropout_at_inference},
      {"batch_stats_at_inference", config.batch_stats_at_inference}};
  nlohmann::json meta = {
      {"format", "cganrrt-generator"},
      {"version", 1},
      {"model", model},
      {"dropout_rule", "dropout in the three decoder blocks after the innermost one"},
      {"colors",
       "RGB, N x 3 x H x W in [-1, 1]; input: free white, obstacles black, start red disc, goal "
       "blue disc; output: the same with the predicted path region green"}};
  return meta.dump(2);
}

void export_generator(UNetGenerator& generator, const std::string& path) {
  core::check_writable(path);
  torch::jit::Module module("cganrrt_generator");
  torch::NoGradGuard no_grad;
  for (const auto& p : generator->named_parameters()) {
    module.register_parameter(flat(p.key()), p.value().detach().clone(), false);
  }
  for (const auto& b : generator->named_buffers()) {
    module.register_buffer(flat(b.key()), b.value().detach().clone());
  }
  const ModelConfig& c = generator->config();
  module.register_attribute("training", c10::BoolType::get(), false);
  module.register_attribute("dropout_active", c10::BoolType::get(), c.dropout_at_inference);
  module.register_attribute("batch_stats", c10::BoolType::get(), c.batch_stats_at_inference);
  module.define(forward_source(*generator));
  std::ostringstream bytes;
  torch::jit::ExtraFilesMap extra{{"cganrrt.json", generator_metadata(c)}};
  module.save(bytes, extra);
  core::write_file_atomic(path, bytes.str());
}

}  // namespace cganrrt::gan
