#pragma once

// One optimisation step of the conditional GAN (pix2pix's alternation of D and G).
#include <torch/torch.h>

#include "cganrrt/gan/gan_config.hpp"
#include "cganrrt/gan/networks.hpp"
#include "communicator.hpp"

namespace cganrrt::gan {

struct StepLosses {
  double d = 0.0;
  double g_gan = 0.0;
  double g_l1 = 0.0;  // reconstruction_loss: L1, or BCE + Dice (+ clDice) for the probability head
};

// One pix2pix step: forward G; update D on the detached fake and the real pair
// (D = 0.5 [BCE(D(x, G(x)), 0) + BCE(D(x, y), 1)]); update G with D frozen
// (G = lambda_gan BCE(D(x, G(x)), 1) + reconstruction_loss). With lambda_gan 0 there is no D
// step. The batch is cut into micro-batches of train.batch_size whose losses are averaged into
// one gradient (train.accumulate); with `comm`, each gradient is then averaged over the ranks
// before the optimizer step.
StepLosses gan_step(UNetGenerator& g, Discriminator& d, torch::optim::Adam& opt_g,
                    torch::optim::Adam& opt_d, const torch::Tensor& input,
                    const torch::Tensor& target, const TrainConfig& train, Communicator* comm);

}  // namespace cganrrt::gan
