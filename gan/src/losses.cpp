#include "cganrrt/gan/losses.hpp"

namespace cganrrt::gan {

namespace {
namespace F = torch::nn::functional;

torch::Tensor min_pool(const torch::Tensor& x, std::int64_t kh, std::int64_t kw) {
  return -F::max_pool2d(-x, F::MaxPool2dFuncOptions({kh, kw}).stride(1).padding({kh / 2, kw / 2}));
}
torch::Tensor soft_erode(const torch::Tensor& x) {
  return torch::min(min_pool(x, 3, 1), min_pool(x, 1, 3));
}
torch::Tensor soft_dilate(const torch::Tensor& x) {
  return F::max_pool2d(x, F::MaxPool2dFuncOptions(3).stride(1).padding(1));
}
torch::Tensor soft_open(const torch::Tensor& x) { return soft_dilate(soft_erode(x)); }
}  // namespace

torch::Tensor soft_skeleton(const torch::Tensor& x, int iterations) {
  torch::Tensor img = x;
  torch::Tensor skel = torch::relu(img - soft_open(img));
  for (int i = 0; i < iterations; ++i) {
    img = soft_erode(img);
    const torch::Tensor delta = torch::relu(img - soft_open(img));
    skel = skel + torch::relu(delta - skel * delta);
  }
  return skel;
}

torch::Tensor cldice_loss(const torch::Tensor& p, const torch::Tensor& target, int iterations) {
  const torch::Tensor skel_p = soft_skeleton(p, iterations);
  const torch::Tensor skel_t = soft_skeleton(target, iterations);
  const std::vector<std::int64_t> dims{1, 2, 3};
  const torch::Tensor tprec = ((skel_p * target).sum(dims) + 1) / (skel_p.sum(dims) + 1);
  const torch::Tensor tsens = ((skel_t * p).sum(dims) + 1) / (skel_t.sum(dims) + 1);
  return (1 - 2 * tprec * tsens / (tprec + tsens)).mean();
}

namespace {
// The probability head's loss on the path channel: weighted BCE + Dice (+ clDice).
torch::Tensor path_loss(const torch::Tensor& fake, const torch::Tensor& target,
                        const TrainConfig& train) {
  const torch::Tensor p = fake.clamp(1e-6, 1 - 1e-6);
  const torch::Tensor weight = 1 + (train.bce_pos_weight - 1) * target;
  const torch::Tensor bce = torch::binary_cross_entropy(p, target, weight);
  const torch::Tensor overlap = (p * target).sum({1, 2, 3});
  const torch::Tensor total = p.sum({1, 2, 3}) + target.sum({1, 2, 3});
  const torch::Tensor dice = 1 - ((2 * overlap + 1) / (total + 1)).mean();
  torch::Tensor loss = bce + train.lambda_dice * dice;
  if (train.lambda_cldice > 0) {
    const auto pool = [&](const torch::Tensor& x) {
      return train.cldice_pool > 1 ? F::avg_pool2d(x, F::AvgPool2dFuncOptions(train.cldice_pool))
                                   : x;
    };
    loss = loss + train.lambda_cldice * cldice_loss(pool(p), pool(target), train.cldice_iterations);
  }
  return loss;
}
}  // namespace

torch::Tensor heading_loss(const torch::Tensor& fake, const torch::Tensor& target) {
  const torch::Tensor mask = (target.sum(1, /*keepdim=*/true) > 0).to(fake.dtype());
  const torch::Tensor bce = torch::binary_cross_entropy(fake.clamp(1e-6, 1 - 1e-6), target,
                                                        mask.expand_as(target), at::Reduction::Sum);
  return bce / (mask.sum() * target.size(1)).clamp_min(1);
}

torch::Tensor reconstruction_loss(const torch::Tensor& fake, const torch::Tensor& target,
                                  const ModelConfig& model, const TrainConfig& train) {
  if (model.head == HeadKind::kRgb) return torch::l1_loss(fake, target);
  if (!model.heading_output) return path_loss(fake, target, train);
  return path_loss(fake.slice(1, 0, 1), target.slice(1, 0, 1), train) +
         train.lambda_headings * heading_loss(fake.slice(1, 1), target.slice(1, 1));
}

}  // namespace cganrrt::gan
