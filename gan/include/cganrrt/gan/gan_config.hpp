#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "cganrrt/core/config.hpp"
#include "cganrrt/core/heading_bins.hpp"
#include "cganrrt/core/vehicle_range.hpp"

namespace cganrrt::gan {

// PatchGAN (pix2pix: one logit per 70x70 patch) or one logit per image (the paper's variant: the
// same convolutions, averaged over the image).
enum class DiscriminatorKind { kPatch, kImage };
constexpr std::array<std::pair<DiscriminatorKind, std::string_view>, 2> enum_names(
    DiscriminatorKind) {
  return {{{DiscriminatorKind::kPatch, "patch"}, {DiscriminatorKind::kImage, "image"}}};
}

// The generator's output: an RGB image with the region drawn green (pix2pix, the paper's), or one
// channel of per-pixel path probability (the experiment b), the region being where it is
// at least ModelConfig::threshold.
enum class HeadKind { kRgb, kProbability };
constexpr std::array<std::pair<HeadKind, std::string_view>, 2> enum_names(HeadKind) {
  return {{{HeadKind::kRgb, "rgb"}, {HeadKind::kProbability, "probability"}}};
}

// Cars: what a car model was trained for. The generator then sees the car as two constant
// planes after its other inputs (gan::vehicle_planes), and its input's discs carry heading
// strokes (core::draw_problem with yaws). A point-robot model has no motions and no planes.
// The range is in model pixels: "dubins" and "reeds-shepp" motions (none: the point robot), the
// radii a planner may ask for, and the footprint of the training paths.
struct VehicleInputs : core::VehicleRange {
  double heading_length = 8.0;  // the strokes' length beyond the disc rim (model px)
  // The poses' headings also as four constant planes after the car's two: cos and sin of the
  // start's yaw, then of the goal's (gan::vehicle_planes).
  bool heading_planes = false;
  bool car() const { return !motions.empty(); }
  // The planes a car model sees after its other inputs: 0, 2, or 6 with heading_planes.
  int planes() const { return car() ? (heading_planes ? 6 : 2) : 0; }
  template <class A>
  void serialize(A& a) {
    VehicleRange::serialize(a);
    a.visit("heading_length", heading_length, core::positive());
    a.visit("heading_planes", heading_planes);
  }
};

// The car a car model is asked about: its motion's name, turning radius and footprint radius in
// model pixels, and the start's and goal's yaws in the model input's frame (radians from +x
// toward +y, as core::draw_problem draws them), which only heading planes read.
struct VehicleCondition {
  std::string motion;
  double turning_radius = 0.0;
  double robot_radius = 0.0;
  double start_yaw = 0.0;
  double goal_yaw = 0.0;
};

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
  // Channels the generator sees beside its RGB input (the experiment d), each computed
  // from the RGB input alone (gan::extra_input_channels), so the planner's input is unchanged:
  // the distances to the start and to the goal (2 channels), the obstacle clearance (1), the
  // x and y coordinates (2), and the route fields (2): the grid distances through free space from
  // the start and from the goal over the shortest start-goal distance, a car's through the map
  // inflated by its footprint, which say how far off the shortest route a pixel is.
  bool input_start_goal = false;
  bool input_clearance = false;
  bool input_coords = false;
  bool input_route_fields = false;
  VehicleInputs vehicle;
  HeadKind head = HeadKind::kRgb;
  double threshold = 0.5;  // probability head: the region is p >= threshold
  // A car model's heading output: after the path probability, core::kHeadingBins channels, the
  // probability that the car holds each heading bin at the pixel, trained on the dataset's
  // heading target (datagen's ground_truth.headings). Needs the probability head and a car.
  bool heading_output = false;
  int heading_channels() const { return heading_output ? core::kHeadingBins : 0; }
  int out_channels() const { return head == HeadKind::kRgb ? 3 : 1 + heading_channels(); }
  // 3 (RGB) plus the channels above.
  int in_channels() const {
    return 3 + (input_start_goal ? 2 : 0) + (input_clearance ? 1 : 0) + (input_coords ? 2 : 0) +
           (input_route_fields ? 2 : 0) + vehicle.planes();
  }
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
    a.visit("input_start_goal", input_start_goal);
    a.visit("input_clearance", input_clearance);
    a.visit("input_coords", input_coords);
    a.visit("input_route_fields", input_route_fields);
    a.visit("vehicle", vehicle);
    a.visit("head", head);
    a.visit("threshold", threshold, core::between(0, 1));
    a.visit("heading_output", heading_output);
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

// What the generator learns to draw: the dataset's target (the union of its RRT paths, the paper's)
// or the focal corridor of the input (gan::focal_target, the experiment c).
enum class TargetKind { kPaths, kFocal };
constexpr std::array<std::pair<TargetKind, std::string_view>, 2> enum_names(TargetKind) {
  return {{{TargetKind::kPaths, "paths"}, {TargetKind::kFocal, "focal"}}};
}

struct TrainConfig {
  std::string data = "data/paper";  // a datagen directory
  // More datagen directories whose training maps join data's (their other splits are not read):
  // a family weighted up with extra maps of it, for one.
  std::vector<std::string> extra_train;
  int batch_size = 1;
  int epochs = 100;        // at the initial learning rate
  int epochs_decay = 100;  // then linearly down to 0
  double lr = 2e-4;
  double beta1 = 0.5;
  double beta2 = 0.999;
  double lambda_l1 = 100.0;  // RGB head: G = lambda_gan GAN + lambda_l1 L1
  // The conditional GAN loss's weight in G's loss; 0 trains G alone (no discriminator steps).
  double lambda_gan = 1.0;
  // Probability head: G = lambda_gan GAN + BCE with positives weighted bce_pos_weight
  // + lambda_dice (1 - soft Dice), against the target's green pixels (gan::reconstruction_loss)
  double bce_pos_weight = 4.0;
  double lambda_dice = 1.0;
  // + lambda_cldice (1 - clDice, gan::cldice_loss) on the masks average-pooled cldice_pool x
  // cldice_pool, its soft skeleton peeled cldice_iterations times: a topology term against
  // regions broken across a corridor (0 = off). The paper preset's targets are up to ~32 px wide
  // at 256 px, so 10 peels at half resolution reach their centre lines, at a quarter of the cost.
  double lambda_cldice = 0.0;
  // + lambda_headings times the heading output's BCE on the pixels the heading target covers
  // (model.heading_output).
  double lambda_headings = 1.0;
  int cldice_iterations = 10;
  int cldice_pool = 2;
  bool flip = true;  // random horizontal/vertical flips of input and target together
  // Also a random transpose: with flip, all 8 symmetries of the square (the pilot f).
  bool transpose = false;
  int threads = 0;  // intra-op threads; 0 = all cores
  int loader_threads = 2;
  std::uint64_t seed = 1;
  int max_train_samples = 0;  // 0 = every training map (data's first, then extra_train's)
  int val_samples = 64;       // validation images per epoch (IoU, Dice)
  SelectBy select_by = SelectBy::kIou;
  int sample_images = 4;  // input | target | output rows written per epoch
  // Micro-batches of batch_size whose gradients are summed before each optimizer step (their
  // losses divided by it): an effective batch of batch_size x accumulate with per-micro-batch
  // BatchNorm statistics, as one rank of data-parallel training sees it.
  int accumulate = 1;
  TargetKind target = TargetKind::kPaths;
  // The focal target's corridor: cells with d_s + d_g <= (1 + focal_slack) d*.
  double focal_slack = 0.1;
  template <class A>
  void serialize(A& a) {
    a.visit("data", data);
    a.visit("extra_train", extra_train);
    a.visit("batch_size", batch_size, core::between(1, 4096));
    a.visit("epochs", epochs, core::non_negative());
    a.visit("epochs_decay", epochs_decay, core::non_negative());
    a.visit("lr", lr, core::positive());
    a.visit("beta1", beta1, core::between(0, 0.999999));
    a.visit("beta2", beta2, core::between(0, 0.999999));
    a.visit("lambda_l1", lambda_l1, core::non_negative());
    a.visit("lambda_gan", lambda_gan, core::non_negative());
    a.visit("bce_pos_weight", bce_pos_weight, core::between(0.01, 1000));
    a.visit("lambda_dice", lambda_dice, core::non_negative());
    a.visit("lambda_cldice", lambda_cldice, core::non_negative());
    a.visit("lambda_headings", lambda_headings, core::non_negative());
    a.visit("cldice_iterations", cldice_iterations, core::between(1, 100));
    a.visit("cldice_pool", cldice_pool, core::between(1, 16));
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
    a.visit("target", target);
    a.visit("focal_slack", focal_slack, core::between(0, 10));
  }
};

// How a generator was trained, kept in gen.pt's metadata ("training").
struct TrainingRecord {
  int world_size = 1;  // data-parallel ranks
  int batch_size = 1;  // per rank and micro-batch
  int accumulate = 1;
  TargetKind target = TargetKind::kPaths;
  double focal_slack = TrainConfig{}.focal_slack;  // the focal target's slack; used by kFocal
  template <class A>
  void serialize(A& a) {
    a.visit("world_size", world_size, core::between(1, 1 << 20));
    a.visit("batch_size", batch_size, core::between(1, 1 << 20));
    a.visit("accumulate", accumulate, core::between(1, 1 << 20));
    a.visit("target", target);
    a.visit("focal_slack", focal_slack, core::between(0, 10));
  }
};

// How a probability-head generator's region threshold was chosen, kept in gen.pt's metadata
// ("calibration"). The trainer's own choice is the default; `cganrrt calibrate` rewrites it after
// a sweep on a dataset split (gan::write_calibrated).
struct CalibrationRecord {
  std::string rule = "trainer: the best mean IoU of 0.1 ... 0.9 on its validation samples";
  std::string data;   // the dataset directory of the sweep; empty for the trainer's choice
  std::string split;  // its split
  int maps = 0;
  double connectivity = 0;  // the chosen threshold's scores there
  double region_ratio = 0;  // mean region area / mean ground-truth area
  // The prediction swept: generator samples averaged per map, and whether they ran on mirrored
  // inputs (guided::CganOptions).
  int samples = 1;
  bool mirrored = false;
  template <class A>
  void serialize(A& a) {
    a.visit("rule", rule);
    a.visit("data", data);
    a.visit("split", split);
    a.visit("maps", maps, core::non_negative());
    a.visit("connectivity", connectivity, core::between(0, 1));
    a.visit("region_ratio", region_ratio, core::non_negative());
    a.visit("samples", samples, core::between(1, 64));
    a.visit("mirrored", mirrored);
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

// The metadata text gen.pt stores as "cganrrt.json": format, version, the model config, the
// colour convention, how it was trained and the checksum of its weights (gan::weights_checksum),
// every field written from the structs' serialize().
std::string generator_metadata(const ModelConfig& config, const TrainingRecord& training = {},
                               const std::string& weights_crc32 = "");

// Parses and checks gen.pt metadata (JSON); `source` names the file in errors. Throws
// core::InputError for anything that is not the metadata of a cganrrt generator.
ModelConfig parse_generator_metadata(const std::string& json, const std::string& source);

// The weights' checksum the metadata holds (empty for a file exported before checksums), and the
// same metadata with `weights_crc32` as its checksum. Throw as parse_generator_metadata does.
std::string metadata_weights_crc32(const std::string& json, const std::string& source);
std::string stamped_metadata(const std::string& json, const std::string& source,
                             const std::string& weights_crc32);

// Throws core::InputError unless `config` has the probability head and 0 < threshold < 1: the
// rgb head's region is its green pixels, with no threshold to set.
void check_region_threshold(const ModelConfig& config, double threshold);

// The same metadata with model.threshold = `threshold` and `record` as its calibration; every
// other field as it was. Throws core::InputError as parse_generator_metadata and
// check_region_threshold do, naming `source`.
std::string calibrated_metadata(const std::string& json, const std::string& source,
                                double threshold, const CalibrationRecord& record);

}  // namespace cganrrt::gan
