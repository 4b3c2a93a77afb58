#pragma once

// The probability head's training losses (LibTorch). Only gan/ sources and the tests include this
// header.
#include <torch/torch.h>

#include "cganrrt/gan/gan_config.hpp"

namespace cganrrt::gan {

// The soft skeleton of soft masks `x` (N x 1 x H x W in [0, 1]) after Shit et al., "clDice - a
// Novel Topology-Preserving Loss Function for Tubular Structure Segmentation" (CVPR 2021): soft
// erosion is a 3-pixel min pool across and along (their cross), soft dilation a 3 x 3 max pool,
// and `iterations` erosions peel the mask, each adding what an opening removes. On a binary mask
// it is the morphological skeleton of a mask up to 2 x iterations + 1 pixels wide; differentiable
// in x.
torch::Tensor soft_skeleton(const torch::Tensor& x, int iterations);

// 1 - clDice: 1 - 2 Tprec Tsens / (Tprec + Tsens), with Tprec the share of the prediction's soft
// skeleton inside the target and Tsens the share of the target's skeleton the prediction covers
// (each (a + 1) / (b + 1)), per image, averaged over the batch. A prediction broken across a
// corridor of the target loses Tsens along the whole missing stretch of its centre line, however
// thin the break: the penalty Dice lacks.
torch::Tensor cldice_loss(const torch::Tensor& p, const torch::Tensor& target, int iterations);

// The heading output's loss: the BCE of the predicted heading bins `fake` against the target's
// (N x K x H x W, 0 or 1), averaged over the bins of the pixels whose target has a bin, the only
// pixels where a heading is known; 0 when none has.
torch::Tensor heading_loss(const torch::Tensor& fake, const torch::Tensor& target);

// G's loss against the target besides the GAN term, before its weight: L1 for the RGB head; for
// the probability head (the target being the green mask, 0 or 1), BCE with positives weighted
// bce_pos_weight, plus lambda_dice (1 - soft Dice), plus lambda_cldice (1 - clDice on both masks
// average-pooled cldice_pool x cldice_pool), both per image; with a heading output, that on the
// path channel plus lambda_headings heading_loss on the others.
torch::Tensor reconstruction_loss(const torch::Tensor& fake, const torch::Tensor& target,
                                  const ModelConfig& model, const TrainConfig& train);

}  // namespace cganrrt::gan
