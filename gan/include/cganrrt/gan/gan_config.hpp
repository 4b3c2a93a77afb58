#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>

#include "cganrrt/core/config.hpp"

namespace cganrrt::gan {

// PatchGAN (pix2pix: one logit per 70x70 patch) or one logit per image (the paper's variant: the
// same convolutions, averaged over the image).
enum class DiscriminatorKind { kPatch, kImage };
constexpr std::array<std::pair<DiscriminatorKind, std::string_view>, 2> enum_names(
    DiscriminatorKind) {
  return {{{DiscriminatorKind::kPatch, "patch"}, {DiscriminatorKind::kImage, "image"}}};
}

struct ModelConfig {
  int image_size = 256;  // H = W; must be divisible by 2^levels
  int ngf = 64;          // generator width
  int ndf = 64;          // discriminator width
  int levels = 8;        // U-Net depth (8 for 256 px)
  int d_layers = 3;      // PatchGAN strided layers (3: 70x70 receptive field)
  DiscriminatorKind discriminator = DiscriminatorKind::kPatch;
  double dropout = 0.5;  // in the three decoder blocks after the innermost one (pix2pix's rule)
  // The paper keeps dropout and batch statistics active when predicting; switch off for a
  // deterministic prediction.
  bool dropout_at_inference = true;
  bool batch_stats_at_inference = true;
  // The input convention the model is trained with: start (red) and goal (blue) discs of this
  // radius in model pixels (datagen's render.disc_radius). It travels in gen.pt's metadata, so a
  // planner draws the discs as the model saw them.
  double disc_radius = 5.0;
  template <class A>
  void serialize(A& a) {
    a.visit("image_size", image_size, core::between(16, 4096));
    a.visit("ngf", ngf, core::between(1, 1024));
    a.visit("ndf", ndf, core::between(1, 1024));
    a.visit("levels", levels, core::between(2, 12));
    a.visit("d_layers", d_layers, core::between(1, 6));
    a.visit("discriminator", discriminator);
    a.visit("dropout", dropout, core::between(0, 0.95));
    a.visit("dropout_at_inference", dropout_at_inference);
    a.visit("batch_stats_at_inference", batch_stats_at_inference);
    a.visit("disc_radius", disc_radius, core::positive());
  }
  // Throws core::ConfigError naming `source` for sizes the networks cannot take.
  void validate(const std::string& source) const;
};

// The validation score that picks the exported epoch: IoU of the green region, or the connectivity
// test (needs TrainOptions::validation_check; ties broken by IoU).
enum class SelectBy { kIou, kConnectivity };
constexpr std::array<std::pair<SelectBy, std::string_view>, 2> enum_names(SelectBy) {
  return {{{SelectBy::kIou, "iou"}, {SelectBy::kConnectivity, "connectivity"}}};
}

struct TrainConfig {
  std::string data = "data/paper";  // a datagen directory
  int batch_size = 1;
  int epochs = 100;        // at the initial learning rate
  int epochs_decay = 100;  // then linearly down to 0
  double lr = 2e-4;
  double beta1 = 0.5;
  double beta2 = 0.999;
  double lambda_l1 = 100.0;
  bool flip = true;  // random horizontal/vertical flips of input and target together
  // Also a random transpose: with flip, all 8 symmetries of the square (issue #16's pilot f).
  bool transpose = false;
  int threads = 0;  // intra-op threads; 0 = all cores
  int loader_threads = 2;
  std::uint64_t seed = 1;
  int max_train_samples = 0;  // 0 = the whole train split
  int val_samples = 64;       // validation images per epoch (IoU, Dice)
  SelectBy select_by = SelectBy::kIou;
  int sample_images = 4;  // input | target | output rows written per epoch
  // Micro-batches of batch_size whose gradients are summed before each optimizer step (their
  // losses divided by it): an effective batch of batch_size x accumulate with per-micro-batch
  // BatchNorm statistics, as one rank of data-parallel training sees it.
  int accumulate = 1;
  template <class A>
  void serialize(A& a) {
    a.visit("data", data);
    a.visit("batch_size", batch_size, core::between(1, 4096));
    a.visit("epochs", epochs, core::non_negative());
    a.visit("epochs_decay", epochs_decay, core::non_negative());
    a.visit("lr", lr, core::positive());
    a.visit("beta1", beta1, core::between(0, 0.999999));
    a.visit("beta2", beta2, core::between(0, 0.999999));
    a.visit("lambda_l1", lambda_l1, core::non_negative());
    a.visit("flip", flip);
    a.visit("transpose", transpose);
    a.visit("threads", threads, core::between(0, 1024));
    a.visit("loader_threads", loader_threads, core::between(1, 64));
    a.visit("seed", seed);
    a.visit("max_train_samples", max_train_samples, core::non_negative());
    a.visit("val_samples", val_samples, core::non_negative());
    a.visit("select_by", select_by);
    a.visit("sample_images", sample_images, core::between(0, 64));
    a.visit("accumulate", accumulate, core::between(1, 1024));
  }
};

// How a generator was trained, kept in gen.pt's metadata ("training").
struct TrainingRecord {
  int world_size = 1;  // data-parallel ranks
  int batch_size = 1;  // per rank and micro-batch
  int accumulate = 1;
  template <class A>
  void serialize(A& a) {
    a.visit("world_size", world_size, core::between(1, 1 << 20));
    a.visit("batch_size", batch_size, core::between(1, 1 << 20));
    a.visit("accumulate", accumulate, core::between(1, 1 << 20));
  }
};

struct GanConfig {
  ModelConfig model;
  TrainConfig train;
  template <class A>
  void serialize(A& a) {
    a.visit("model", model);
    a.visit("train", train);
  }
};

// Parses and checks gen.pt metadata (JSON); `source` names the file in errors. Throws
// core::InputError for anything that is not the metadata of a cganrrt generator.
ModelConfig parse_generator_metadata(const std::string& json, const std::string& source);

}  // namespace cganrrt::gan
