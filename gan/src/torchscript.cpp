#include "cganrrt/gan/torchscript.hpp"

#include <torch/script.h>
#include <zlib.h>

#include <algorithm>

#include <cstdio>
#include <sstream>

#include "cganrrt/core/error.hpp"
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

// TorchScript source of the U-Net forward pass, the same operations as UNetGeneratorImpl. Decoder
// blocks with phase_blocks[i] set use the rewritten convolution (see inference_module).
std::string forward_source(const ModelConfig& c, const std::vector<bool>& phase_blocks) {
  const int n = c.levels;
  std::ostringstream s;
  // Batch statistics (the exported module never trains) leave the running ones as trained.
  s << "def norm(self, x: Tensor, w: Tensor, b: Tensor, m: Tensor, v: Tensor) -> Tensor:\n"
    << "    if self.batch_stats or self.training:\n"
    << "        return torch.batch_norm(x, w, b, None, None, True, 0.1, 1e-05, False)\n"
    << "    return torch.batch_norm(x, w, b, m, v, False, 0.1, 1e-05, False)\n\n"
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
    const std::string up = "self.up" + std::to_string(i);
    if (phase_blocks[static_cast<std::size_t>(i)]) {
      s << "    y = torch.pixel_shuffle(torch.conv2d(torch.relu(y), " << up << "_phase, "
        << (i == 0 ? up + "_phase_bias" : "None") << ", [1, 1], [1, 1]), 2)\n";
    } else {
      s << "    y = torch.conv_transpose2d(torch.relu(y), " << up << "_weight, "
        << (i == 0 ? up + "_bias" : "None") << ", [2, 2], [1, 1])\n";
    }
    if (i == 0) {
      s << "    return torch." << (c.head == HeadKind::kRgb ? "tanh" : "sigmoid") << "(y)\n";
      break;
    }
    s << "    y = self.norm(y, " << norm_args("up_norm" + std::to_string(i)) << ")\n";
    if (decoder_has_dropout(c, i)) {
      // A float literal even for a whole number (TorchScript takes "0" as an int).
      char p[32];
      std::snprintf(p, sizeof p, "%.17g", c.dropout);
      const std::string literal = std::string(p).find_first_of(".e") == std::string::npos
                                      ? std::string(p) + ".0"
                                      : std::string(p);
      s << "    y = torch.dropout(y, " << literal << ", self.dropout_active or self.training)\n";
    }
  }
  return s.str();
}

void register_inference_attributes(torch::jit::Module& module, bool dropout, bool batch_stats) {
  module.register_attribute("training", c10::BoolType::get(), false);
  module.register_attribute("dropout_active", c10::BoolType::get(), dropout);
  module.register_attribute("batch_stats", c10::BoolType::get(), batch_stats);
}

}  // namespace

void export_generator(UNetGenerator& generator, const std::string& path,
                      const TrainingRecord& training) {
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
  register_inference_attributes(module, c.dropout_at_inference, c.batch_stats_at_inference);
  module.define(forward_source(c, std::vector<bool>(static_cast<std::size_t>(c.levels), false)));
  std::ostringstream bytes;
  torch::jit::ExtraFilesMap extra{
      {"cganrrt.json", generator_metadata(c, training, weights_checksum(module))}};
  module.save(bytes, extra);
  core::write_file_atomic(path, bytes.str());
}

std::string weights_checksum(const torch::jit::Module& module) {
  uLong crc = crc32(0L, Z_NULL, 0);
  const auto add = [&crc](const torch::Tensor& t) {
    const torch::Tensor c = t.detach().to(torch::kCPU, torch::kFloat32).contiguous();
    const auto* data = static_cast<const Bytef*>(c.data_ptr());
    std::size_t left = static_cast<std::size_t>(c.numel()) * sizeof(float);
    while (left > 0) {  // crc32 takes at most 4 GiB - 1 at a time
      const auto n = static_cast<uInt>(std::min<std::size_t>(left, 1u << 30));
      crc = crc32(crc, data, n);
      data += n;
      left -= n;
    }
  };
  for (const auto& p : module.named_parameters()) add(p.value);
  for (const auto& b : module.named_buffers()) add(b.value);
  char hex[9];
  std::snprintf(hex, sizeof hex, "%08lx", static_cast<unsigned long>(crc & 0xffffffffUL));
  return hex;
}

std::vector<bool> multi_threaded_blocks(const ModelConfig& config) {
  std::vector<bool> blocks;
  for (int i = 0; i < config.levels; ++i) blocks.push_back((config.image_size >> (i + 1)) >= 16);
  return blocks;
}

torch::Tensor phase_weights(const torch::Tensor& transposed) {
  const std::int64_t in = transposed.size(0);
  const std::int64_t out = transposed.size(1);
  // Output pixel 2 y + a takes input rows y - 1 and y (a = 0: kernel rows 3 and 1) or y and y + 1
  // (a = 1: kernel rows 2 and 0): the kernel row of each 3x3 tap per phase, -1 for none. The
  // same holds for columns.
  constexpr int kTap[2][3] = {{3, 1, -1}, {-1, 2, 0}};
  torch::Tensor w = torch::zeros({out, 2, 2, in, 3, 3}, transposed.options());
  for (int a = 0; a < 2; ++a) {
    for (int b = 0; b < 2; ++b) {
      for (int dy = 0; dy < 3; ++dy) {
        for (int dx = 0; dx < 3; ++dx) {
          if (kTap[a][dy] < 0 || kTap[b][dx] < 0) continue;
          w.select(1, a).select(1, b).select(2, dy).select(2, dx).copy_(
              transposed.select(2, kTap[a][dy]).select(2, kTap[b][dx]).t());
        }
      }
    }
  }
  return w.reshape({4 * out, in, 3, 3}).contiguous();
}

torch::jit::Module inference_module(const torch::jit::Module& exported, const ModelConfig& config,
                                    const std::vector<bool>& phase_blocks) {
  CGANRRT_CHECK(phase_blocks.size() == static_cast<std::size_t>(config.levels),
                "phase_blocks needs one entry per level (" << config.levels << "), got "
                                                           << phase_blocks.size());
  torch::NoGradGuard no_grad;
  torch::jit::Module module("cganrrt_generator_inference");
  for (const auto& p : exported.named_parameters(/*recurse=*/false)) {
    module.register_parameter(p.name, p.value, false);
  }
  for (const auto& b : exported.named_buffers(/*recurse=*/false)) {
    module.register_buffer(b.name, b.value);
  }
  register_inference_attributes(module, exported.attr("dropout_active").toBool(),
                                exported.attr("batch_stats").toBool());
  for (int i = 0; i < config.levels; ++i) {
    if (!phase_blocks[static_cast<std::size_t>(i)]) continue;
    const std::string up = "up" + std::to_string(i);
    module.register_buffer(up + "_phase", phase_weights(exported.attr(up + "_weight").toTensor()));
    if (i == 0) {
      module.register_buffer(up + "_phase_bias",
                             exported.attr(up + "_bias").toTensor().repeat_interleave(4));
    }
  }
  module.define(forward_source(config, phase_blocks));
  return module;
}

}  // namespace cganrrt::gan
