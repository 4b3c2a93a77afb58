#include "pair_loader.hpp"

#include <algorithm>
#include <future>
#include <optional>

#include "cganrrt/core/error.hpp"
#include "cganrrt/core/heading_bins.hpp"
#include "cganrrt/core/image.hpp"
#include "cganrrt/core/rng.hpp"
#include "cganrrt/gan/input_channels.hpp"
#include "cganrrt/gan/metrics.hpp"
#include "cganrrt/gan/targets.hpp"
#include "tensor_image.hpp"

namespace cganrrt::gan {

namespace {

// The probability head's target: 1 x H x W, 1 on the target's green pixels (gan::is_green), else 0.
torch::Tensor green_probability(const torch::Tensor& target) {
  const core::Grid<std::uint8_t> green = green_mask(to_image(target));
  return torch::from_blob(const_cast<std::uint8_t*>(green.cells().data()),
                          {1, green.height(), green.width()}, torch::kUInt8)
      .to(torch::kFloat32);
}

// The heading target's planes: K x H x W, plane k 1 where the heading image's pixel has bit k,
// under the symmetry `sym` (core::mirrored_heading_bits: the pixels move as the target's do, and
// each bin turns with them).
torch::Tensor heading_planes(const std::string& file, int size, Symmetry sym) {
  core::Grid<std::uint8_t> bits = core::load_gray8_image(file);
  if (bits.width() != size || bits.height() != size) {
    throw core::InputError(file + ": expected a " + std::to_string(size) + "x" +
                           std::to_string(size) + " heading target, got " +
                           std::to_string(bits.width()) + "x" + std::to_string(bits.height()));
  }
  bits = core::mirrored_heading_bits(bits, sym.flip_h, sym.flip_v, sym.transpose);
  const torch::Tensor image =
      torch::from_blob(bits.cells().data(), {1, size, size}, torch::kUInt8).to(torch::kInt32);
  std::vector<torch::Tensor> planes;
  for (int k = 0; k < core::kHeadingBins; ++k) {
    planes.push_back(image.bitwise_and(1 << k).ne(0).to(torch::kFloat32));
  }
  return torch::cat(planes, 0);
}

}  // namespace

Pair load_pair(const TrainingImage& from, const ModelConfig& model, const TrainConfig& train,
               Symmetry sym) {
  const std::string& file = from.file;
  const int size = model.image_size;
  const core::RgbImage image = core::load_rgb_image(file);
  if (image.width != 2 * size || image.height != size) {
    throw core::InputError(file + ": expected a " + std::to_string(2 * size) + "x" +
                           std::to_string(size) + " image (input | target) for image_size " +
                           std::to_string(size) + ", got " + std::to_string(image.width) + "x" +
                           std::to_string(image.height));
  }
  torch::Tensor t = to_tensor(image)[0];
  Pair p{t.slice(2, 0, size), t.slice(2, size, 2 * size)};
  if (train.target == TargetKind::kFocal) {
    p.target = to_tensor(focal_target(to_image(p.input), train.focal_slack, file))[0];
  }
  // Flips move input and target together and keep the discs where they belong.
  if (sym.flip_h) p = {p.input.flip({2}), p.target.flip({2})};
  if (sym.flip_v) p = {p.input.flip({1}), p.target.flip({1})};
  if (sym.transpose) p = {p.input.transpose(1, 2), p.target.transpose(1, 2)};
  if (model.in_channels() > 3) {
    std::optional<VehicleCondition> car = from.car;
    if (car) car = mirrored(*car, sym.flip_h, sym.flip_v, sym.transpose);
    p.input = model_input(to_image(p.input), model, file, car ? &*car : nullptr)[0];
  }
  if (model.head == HeadKind::kProbability) p.target = green_probability(p.target);
  if (model.heading_output) {
    if (from.headings.empty()) {
      throw core::InputError(file +
                             ": has no heading target; a model with a heading output "
                             "trains on a dataset made with ground_truth.headings: true");
    }
    p.target = torch::cat({p.target, heading_planes(from.headings, size, sym)}, 0);
  }
  return {p.input.contiguous(), p.target.contiguous()};
}

Batch Loader::batch(const std::vector<std::size_t>& order, int epoch, int step) const {
  const std::size_t begin = static_cast<std::size_t>(step) * per_step();
  const std::size_t end = std::min(order.size(), begin + per_step());
  std::vector<Pair> pairs(end - begin);
  std::vector<std::future<void>> jobs;
  const auto load = [&](std::size_t k) {
    const std::size_t i = order[begin + k];
    core::Rng flips = core::Rng::for_stream(train_.seed ^ 0xf11bULL,
                                            static_cast<std::uint64_t>(epoch) * 1000003u + i);
    Symmetry sym;
    sym.flip_h = train_.flip && flips.below(2) == 1;
    sym.flip_v = train_.flip && flips.below(2) == 1;
    // Drawn after the flips, so that configs without it keep their exact draws.
    sym.transpose = train_.transpose && flips.below(2) == 1;
    pairs[k] = load_pair(files_[i], model_, train_, sym);
  };
  const std::size_t workers = std::min<std::size_t>(train_.loader_threads, pairs.size());
  for (std::size_t w = 1; w < workers; ++w) {
    jobs.push_back(std::async(std::launch::async, [&, w] {
      for (std::size_t k = w; k < pairs.size(); k += workers) load(k);
    }));
  }
  for (std::size_t k = 0; k < pairs.size(); k += std::max<std::size_t>(workers, 1)) load(k);
  for (auto& j : jobs) j.get();
  std::vector<torch::Tensor> in;
  std::vector<torch::Tensor> tg;
  for (auto& p : pairs) {
    in.push_back(p.input);
    tg.push_back(p.target);
  }
  return {torch::stack(in), torch::stack(tg)};
}

}  // namespace cganrrt::gan
