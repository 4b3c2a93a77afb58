#include "cganrrt/gan/predictor.hpp"

#include <torch/csrc/jit/runtime/graph_executor.h>
#include <torch/script.h>

#include <algorithm>
#include <filesystem>
#include <optional>
#include <vector>

#include "cganrrt/core/error.hpp"
#include "cganrrt/core/files.hpp"
#include "cganrrt/gan/torchscript.hpp"
#include "tensor_image.hpp"
#include "threads.hpp"

namespace cganrrt::gan {

struct Predictor::Impl {
  torch::jit::Module module;  // as exported
  // On the CPU, the same generator with the decoder blocks of multi_threaded_blocks rewritten as
  // 3x3 convolution + pixel shuffle (gan::inference_module): LibTorch runs a transposed
  // convolution on one thread, the rewrite on all of them, so it is faster from 2 threads on and
  // slower on one (cganrrt-bench-inference, docs/benchmarks.md). Empty on other devices.
  std::optional<torch::jit::Module> multi_threaded;
  ModelConfig config;
  torch::Device device{torch::kCPU};

  // The running BatchNorm statistics as loaded, beside the live ones of both modules. A pass with
  // batch statistics on moves the live ones in gen.pt files exported before commit 96881fa
  // (torch.batch_norm in training mode updates them), and a later pass without them would read
  // the moved ones; every pass puts them back, so no prediction depends on those before it.
  std::vector<std::pair<torch::Tensor, torch::Tensor>> buffers;  // (live, as loaded)

  void keep_buffers() {
    for (torch::jit::Module* m : {&module, multi_threaded ? &*multi_threaded : nullptr}) {
      if (m == nullptr) continue;
      for (const auto& b : m->named_buffers()) buffers.emplace_back(b.value, b.value.clone());
    }
  }

  torch::jit::Module& for_this_thread() {
    return multi_threaded && torch::get_num_threads() >= 2 ? *multi_threaded : module;
  }

  // The generator's raw output for a model input.
  torch::Tensor forward(const torch::Tensor& x) {
    torch::NoGradGuard no_grad;
    try {
      torch::Tensor out = for_this_thread().forward({x.to(device)}).toTensor();
      for (auto& [live, loaded] : buffers) live.copy_(loaded);
      return out;
    } catch (const c10::Error& e) {
      const std::string what = e.what_without_backtrace();
      throw core::InputError("the generator failed to run: " + what.substr(0, what.find('\n')));
    }
  }
};

Predictor::Predictor(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Predictor::Predictor(Predictor&&) noexcept = default;
Predictor& Predictor::operator=(Predictor&&) noexcept = default;
Predictor::~Predictor() = default;

namespace {
void check_shape(const torch::jit::Module& m, const std::string& name,
                 const std::vector<std::int64_t>& expected, const std::string& source) {
  for (const auto& p : m.named_parameters()) {
    if (p.name != name) continue;
    if (p.value.sizes().vec() != expected) {
      std::ostringstream out;
      out << source << ": tensor " << name << " has shape " << p.value.sizes()
          << " but the metadata implies " << c10::IntArrayRef(expected);
      throw core::InputError(out.str());
    }
    return;
  }
  throw core::InputError(source + ": tensor " + name + " is missing; not a cganrrt generator");
}

// The TorchScript module in `path` and its cganrrt metadata text.
torch::jit::Module load_module(const std::string& path, torch::Device device,
                               std::string& metadata) {
  torch::jit::ExtraFilesMap extra{{"cganrrt.json", ""}};
  torch::jit::Module module;
  try {
    module = torch::jit::load(path, device, extra);
  } catch (const c10::Error& e) {
    const std::string what = e.what_without_backtrace();
    throw core::InputError(path + ": not a readable TorchScript model (truncated or foreign?): " +
                           what.substr(0, what.find('\n')));
  } catch (const std::exception& e) {
    throw core::InputError(path + ": not a readable TorchScript model: " + e.what());
  }
  metadata = extra["cganrrt.json"];
  if (metadata.empty()) {
    throw core::InputError(path +
                           ": TorchScript without cganrrt metadata; not a cganrrt generator");
  }
  const std::string stored = metadata_weights_crc32(metadata, path);
  if (!stored.empty()) {
    const std::string actual = weights_checksum(module);
    if (actual != stored) {
      throw core::InputError(path + ": its weights do not match the checksum stored at export (" +
                             actual + ", expected " + stored +
                             "): the file is damaged; copy or export it again");
    }
  }
  return module;
}
}  // namespace

void write_calibrated(const std::string& in, const std::string& out, double threshold,
                      const CalibrationRecord& record) {
  Predictor::load(in);  // refuses what a planner would refuse, shapes included
  core::check_writable(out);
  std::string metadata;
  torch::jit::Module module = load_module(in, torch::kCPU, metadata);
  // A file from before checksums gets one here.
  torch::jit::ExtraFilesMap extra{
      {"cganrrt.json", stamped_metadata(calibrated_metadata(metadata, in, threshold, record), in,
                                        weights_checksum(module))}};
  std::ostringstream bytes;
  module.save(bytes, extra);
  core::write_file_atomic(out, bytes.str());
}

Predictor Predictor::load(const std::string& path, const std::string& device) {
  if (!std::filesystem::is_regular_file(path)) {
    throw core::InputError(path + ": no such model file (train one with cganrrt train)");
  }
  use_all_cores();
  // A fixed graph: after the load's warm-up pass, the first prediction costs about a warm one.
  // The profiling executor and a frozen module were measured against it (docs/benchmarks.md).
  torch::jit::setGraphExecutorOptimize(false);
  auto impl = std::make_unique<Impl>();
  try {
    impl->device = torch::Device(device);
  } catch (const c10::Error&) {
    throw core::InputError("--device: '" + device + "' is not a device (cpu or cuda)");
  }
  std::string metadata;
  impl->module = load_module(path, impl->device, metadata);
  impl->config = parse_generator_metadata(metadata, path);
  const ModelConfig& c = impl->config;
  check_shape(impl->module, "down0_weight", {c.ngf, c.in_channels(), 4, 4}, path);
  check_shape(impl->module, "up0_weight", {2 * c.ngf, c.out_channels(), 4, 4}, path);
  const std::int64_t inner = c.ngf * (1 << std::min(c.levels - 1, 3));
  check_shape(impl->module, "down" + std::to_string(c.levels - 1) + "_weight",
              {inner, c.ngf * (1 << std::min(c.levels - 2, 3)), 4, 4}, path);
  for (const char* attribute : {"dropout_active", "batch_stats"}) {
    if (!impl->module.hasattr(attribute)) {
      throw core::InputError(path + ": the attribute " + attribute +
                             " is missing; not a cganrrt generator");
    }
  }
  if (impl->device.is_cpu()) {
    try {
      impl->multi_threaded = inference_module(impl->module, c, multi_threaded_blocks(c));
    } catch (const std::exception& e) {  // c10::Error, torch::jit::ObjectAttributeError
      const std::string what = e.what();
      throw core::InputError(
          path + ": not a complete cganrrt generator: " + what.substr(0, what.find('\n')));
    }
  }
  impl->keep_buffers();
  Predictor predictor(std::move(impl));
  try {
    predictor.warm_up();
  } catch (const core::InputError& e) {
    throw core::InputError(path + ": " + e.what());
  }
  return predictor;
}

const ModelConfig& Predictor::config() const { return impl_->config; }

void Predictor::set_inference_modes(bool dropout, bool batch_stats) {
  const auto set = [&](torch::jit::Module& m) {
    m.setattr("dropout_active", dropout);
    m.setattr("batch_stats", batch_stats);
  };
  set(impl_->module);
  if (impl_->multi_threaded) set(*impl_->multi_threaded);
}

void Predictor::set_threshold(double threshold) {
  check_region_threshold(impl_->config, threshold);
  impl_->config.threshold = threshold;
}

void Predictor::seed(std::uint64_t seed) { torch::manual_seed(seed); }

void Predictor::warm_up() {
  const int s = impl_->config.image_size;
  impl_->forward(torch::zeros({1, impl_->config.in_channels(), s, s}));
}

void Predictor::set_threads(int n) {
  CGANRRT_CHECK(n >= 1, "threads must be at least 1, got " << n);
  torch::set_num_threads(n);
}

namespace {
// The generator's input for `input`, checked against the model's size.
torch::Tensor checked_input(const core::RgbImage& input, const ModelConfig& config,
                            const VehicleCondition* car) {
  const int size = config.image_size;
  if (input.width < size || input.height < size || input.width % size != 0 ||
      input.height % size != 0) {
    throw core::InputError("the model takes " + std::to_string(size) + "x" + std::to_string(size) +
                           " images (or sides that are multiples of " + std::to_string(size) +
                           ", for a fully convolutional pass), got " + std::to_string(input.width) +
                           "x" + std::to_string(input.height));
  }
  return model_input(input, config, "the model input", car);
}
}  // namespace

core::RgbImage Predictor::predict(const core::RgbImage& input, const VehicleCondition* car) {
  return output_image(input, impl_->forward(checked_input(input, impl_->config, car)),
                      impl_->config);
}

core::Grid<float> Predictor::probability(const core::RgbImage& input, const VehicleCondition* car) {
  return probabilities(input, car).path;
}

Probabilities Predictor::probabilities(const core::RgbImage& input, const VehicleCondition* car) {
  if (impl_->config.head != HeadKind::kProbability) {
    throw core::InputError("an rgb-head generator draws its region green; it has no probability");
  }
  const torch::Tensor out = impl_->forward(checked_input(input, impl_->config, car));
  Probabilities p{to_probability(out), {}};
  for (int k = 0; k < impl_->config.heading_channels(); ++k) {
    p.headings.push_back(to_probability(out, 1 + k));
  }
  return p;
}

}  // namespace cganrrt::gan
