#include "gan_step.hpp"

#include <vector>

#include "cganrrt/gan/losses.hpp"

namespace cganrrt::gan {

namespace {

double reconstruction_weight(const ModelConfig& model, const TrainConfig& train) {
  return model.head == HeadKind::kRgb ? train.lambda_l1 : 1.0;
}

// What D sees of an output or target: the image itself, or a probability p as 2 p - 1 (the
// images' range).
torch::Tensor for_discriminator(const torch::Tensor& y, const ModelConfig& model) {
  return model.head == HeadKind::kRgb ? y : y * 2 - 1;
}

}  // namespace

StepLosses gan_step(UNetGenerator& g, Discriminator& d, torch::optim::Adam& opt_g,
                    torch::optim::Adam& opt_d, const torch::Tensor& input,
                    const torch::Tensor& target, const TrainConfig& train, Communicator* comm) {
  const ModelConfig& model = g->config();
  const std::vector<torch::Tensor> inputs = input.split(train.batch_size);
  const std::vector<torch::Tensor> targets = target.split(train.batch_size);
  const std::size_t k = inputs.size();
  const double share = 1.0 / static_cast<double>(k);
  const auto scaled = [&](const torch::Tensor& loss) { return k == 1 ? loss : loss * share; };
  const bool adversarial = train.lambda_gan > 0;
  std::vector<torch::Tensor> fakes;
  for (const auto& x : inputs) fakes.push_back(g->forward(x));
  StepLosses out;

  if (adversarial) {
    opt_d.zero_grad();
    for (std::size_t i = 0; i < k; ++i) {
      const torch::Tensor pred_fake =
          d->forward(torch::cat({inputs[i], for_discriminator(fakes[i].detach(), model)}, 1));
      const torch::Tensor pred_real =
          d->forward(torch::cat({inputs[i], for_discriminator(targets[i], model)}, 1));
      const torch::Tensor loss_d =
          0.5 * (torch::binary_cross_entropy_with_logits(pred_fake, torch::zeros_like(pred_fake)) +
                 torch::binary_cross_entropy_with_logits(pred_real, torch::ones_like(pred_real)));
      scaled(loss_d).backward();
      out.d += share * loss_d.item<double>();
    }
    if (comm != nullptr) comm->average_gradients(d->parameters());
    opt_d.step();
  }

  for (auto& p : d->parameters()) p.set_requires_grad(false);
  opt_g.zero_grad();
  for (std::size_t i = 0; i < k; ++i) {
    const torch::Tensor recon = reconstruction_loss(fakes[i], targets[i], model, train);
    out.g_l1 += share * recon.item<double>();
    torch::Tensor loss = reconstruction_weight(model, train) * recon;
    if (adversarial) {
      const torch::Tensor pred =
          d->forward(torch::cat({inputs[i], for_discriminator(fakes[i], model)}, 1));
      const torch::Tensor loss_gan =
          torch::binary_cross_entropy_with_logits(pred, torch::ones_like(pred));
      out.g_gan += share * loss_gan.item<double>();
      loss = loss + train.lambda_gan * loss_gan;
    }
    scaled(loss).backward();
  }
  if (comm != nullptr) comm->average_gradients(g->parameters());
  opt_g.step();
  for (auto& p : d->parameters()) p.set_requires_grad(true);
  return out;
}

}  // namespace cganrrt::gan
