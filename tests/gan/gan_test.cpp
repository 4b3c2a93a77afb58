#include <gtest/gtest.h>
#include <torch/script.h>
#include <torch/torch.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cganrrt/core/error.hpp"
#include "cganrrt/core/files.hpp"
#include "cganrrt/core/heading_bins.hpp"
#include "cganrrt/core/image.hpp"
#include "cganrrt/core/render.hpp"
#include "cganrrt/core/rng.hpp"
#include "cganrrt/gan/input_channels.hpp"
#include "cganrrt/gan/losses.hpp"
#include "cganrrt/gan/networks.hpp"
#include "cganrrt/gan/predictor.hpp"
#include "cganrrt/gan/torchscript.hpp"
#include "cganrrt/gan/trainer.hpp"
#include "support/scratch_dir.hpp"

namespace cganrrt::gan {
namespace {
namespace fs = std::filesystem;

ModelConfig tiny_model() {
  ModelConfig c;
  c.image_size = 64;
  c.ngf = 4;
  c.ndf = 4;
  c.levels = 6;
  return c;
}

class Gan : public ::testing::Test {
 protected:
  void SetUp() override { torch::set_num_threads(1); }
  std::string path(const std::string& name) const { return scratch_.path(name); }

  // A synthetic aligned dataset: a black bar, red and blue discs, and a green line between them.
  // Its images are numbered from `first` on.
  std::string make_dataset(int train, int val, const std::string& name = "data",
                           std::uint64_t seed = 3, int first = 0) const {
    const std::string dir = path(name);
    core::Rng rng(seed);
    for (const auto& [split, n] : {std::pair<std::string, int>{"train", train}, {"val", val}}) {
      fs::create_directories(dir + "/" + split);
      for (int i = 0; i < n; ++i) {
        core::OccupancyGrid map(64, 64);
        const int x = 20 + static_cast<int>(rng.below(20));
        map.fill_rect(x, 10, x + 4, 40, true);
        core::RgbImage input = core::render_map(map);
        const core::Point2 s{8.5, 8.0 + static_cast<double>(rng.below(40))};
        const core::Point2 g{56.5, 8.0 + static_cast<double>(rng.below(40))};
        core::RgbImage target = input;
        core::draw_polyline(target, {s, {32, 50}, g}, core::colors::kPath, 2);
        for (core::RgbImage* im : {&input, &target}) {
          core::draw_disc(*im, s, 3, core::colors::kStart);
          core::draw_disc(*im, g, 3, core::colors::kGoal);
        }
        char file[16];
        std::snprintf(file, sizeof file, "%06d.png", first + i);
        core::save_png(dir + "/" + split + "/" + file, core::hconcat(input, target));
      }
    }
    return dir;
  }
  GanConfig tiny_config(const std::string& data) const {
    GanConfig c;
    c.model = tiny_model();
    c.train.data = data;
    c.train.batch_size = 2;
    c.train.epochs = 1;
    c.train.epochs_decay = 1;
    c.train.threads = 1;
    c.train.loader_threads = 1;
    c.train.val_samples = 2;
    c.train.sample_images = 1;
    return c;
  }
  // A run in the scratch directory `dir`, with default options (or resuming the run there).
  TrainReport train_in(const GanConfig& c, const std::string& dir, bool resume = false) const {
    TrainOptions o;
    o.out = path(dir);
    o.resume = resume;
    return train(c, o);
  }
  testing::ScratchDir scratch_{"cganrrt_gan"};
};

TEST_F(Gan, ShapesAndLayerRules) {
  ModelConfig c;
  c.ngf = 4;
  c.ndf = 4;  // paper depth and image size, narrow
  UNetGenerator g(c);
  Discriminator d(c);
  const torch::Tensor x = torch::randn({2, 3, 256, 256});
  EXPECT_EQ(g->forward(x).sizes(), (std::vector<std::int64_t>{2, 3, 256, 256}));
  EXPECT_EQ(d->forward(torch::cat({x, x}, 1)).sizes(), (std::vector<std::int64_t>{2, 1, 30, 30}));
  EXPECT_EQ(g->down.size(), 8u);
  EXPECT_EQ(g->down_norm.size(), 6u);  // none on the outermost and innermost encoder blocks
  EXPECT_EQ(g->up_norm.size(), 7u);    // all but the outermost decoder block
  for (const auto& conv : g->down) EXPECT_FALSE(conv->bias.defined());
  EXPECT_TRUE(g->up[0]->bias.defined());
  for (std::size_t i = 1; i < g->up.size(); ++i) EXPECT_FALSE(g->up[i]->bias.defined());
  EXPECT_EQ(g->down[7]->weight.size(0), 32);  // 8 ngf at the innermost level
  std::vector<int> dropout_levels;
  for (int i = 0; i < 8; ++i) {
    if (g->has_dropout(i)) dropout_levels.push_back(i);
  }
  EXPECT_EQ(dropout_levels, (std::vector<int>{4, 5, 6}));  // the three after the innermost
  c.discriminator = DiscriminatorKind::kImage;
  Discriminator single(c);
  EXPECT_EQ(single->forward(torch::cat({x, x}, 1)).sizes(),
            (std::vector<std::int64_t>{2, 1, 1, 1}));
}

TEST_F(Gan, DropoutStaysOnAtInferenceUnlessSwitchedOff) {
  UNetGenerator g(tiny_model());
  init_weights(*g, 1);
  g->eval();
  const torch::Tensor x = torch::randn({1, 3, 64, 64});
  EXPECT_FALSE(torch::equal(g->forward(x), g->forward(x)));
  g->set_inference_modes(false, false);
  EXPECT_TRUE(torch::equal(g->forward(x), g->forward(x)));
}

// Predictions with batch statistics leave the running statistics as trained, so a deterministic
// prediction is the same whatever came before it: in the frontend, in a fresh export, and through
// the Predictor even for an exported graph that does move them (gen.pt files made before).
TEST_F(Gan, BatchStatisticsAtInferenceLeaveTheRunningOnesAlone) {
  ModelConfig m = tiny_model();
  UNetGenerator g(m);
  init_weights(*g, 1);
  {
    torch::NoGradGuard no_grad;
    for (auto& b : g->named_buffers()) {
      if (b.key().find("running_") != std::string::npos) b.value().uniform_(0.5, 1.5);
    }
  }
  g->eval();
  const torch::Tensor x = torch::randn({1, 3, 64, 64});
  std::vector<torch::Tensor> before;
  for (const auto& b : g->buffers()) before.push_back(b.clone());
  {
    torch::NoGradGuard no_grad;
    g->forward(x);  // batch statistics on (the default)
  }
  const std::vector<torch::Tensor> after = g->buffers();
  for (std::size_t i = 0; i < before.size(); ++i) EXPECT_TRUE(torch::equal(before[i], after[i]));
  export_generator(g, path("gen.pt"));
  core::RgbImage input = core::render_map(core::OccupancyGrid(64, 64));
  core::draw_problem(input, {10, 10}, {50, 50}, 3);
  const auto deterministic = [&](Predictor& p) {
    p.set_inference_modes(false, false);
    return p.predict(input).pixels;
  };
  Predictor first = Predictor::load(path("gen.pt"));
  const std::vector<std::uint8_t> reference = deterministic(first);
  first.set_inference_modes(true, true);
  for (int i = 0; i < 3; ++i) first.predict(input);
  EXPECT_EQ(deterministic(first), reference);
  Predictor second = Predictor::load(path("gen.pt"));
  EXPECT_EQ(deterministic(second), reference);
  // A graph's forward moves its running statistics or not (the bundled files, straight through
  // TorchScript).
  const auto moves_statistics = [](const char* file) {
    torch::jit::Module raw = torch::jit::load(file);
    const torch::Tensor mean = raw.attr("down_norm1_running_mean").toTensor().clone();
    const int size = Predictor::load(file).config().image_size;
    torch::NoGradGuard no_grad;
    raw.forward({torch::randn({1, 3, size, size})});
    return !torch::equal(mean, raw.attr("down_norm1_running_mean").toTensor());
  };
  // The bundled default model was exported after the fix.
  EXPECT_FALSE(moves_statistics(CGANRRT_TEST_MODEL));
  // The same through a graph whose batch_norm does move them: the paper-faithful gen.pt, exported
  // before the fix (checked first, so that this part cannot pass by testing nothing).
  ASSERT_TRUE(moves_statistics(CGANRRT_LEGACY_MODEL))
      << "the legacy model no longer moves its running statistics; test a model that does";
  const int size = Predictor::load(CGANRRT_LEGACY_MODEL).config().image_size;
  core::RgbImage big = core::render_map(core::OccupancyGrid(size, size));
  core::draw_problem(big, {30, 30}, {200, 200}, 4);
  Predictor legacy = Predictor::load(CGANRRT_LEGACY_MODEL);
  legacy.set_inference_modes(false, false);
  const std::vector<std::uint8_t> legacy_reference = legacy.predict(big).pixels;
  legacy.set_inference_modes(true, true);
  for (int i = 0; i < 3; ++i) legacy.predict(big);
  legacy.set_inference_modes(false, false);
  EXPECT_EQ(legacy.predict(big).pixels, legacy_reference);
  Predictor again = Predictor::load(CGANRRT_LEGACY_MODEL);
  again.set_inference_modes(false, false);
  EXPECT_EQ(again.predict(big).pixels, legacy_reference);
}

TEST_F(Gan, InitFollowsPix2pix) {
  UNetGenerator g(ModelConfig{});
  init_weights(*g, 7);
  const torch::Tensor w = g->down[3]->weight;
  EXPECT_NEAR(w.std().item<double>(), 0.02, 0.001);
  EXPECT_NEAR(g->down_norm[2]->weight.mean().item<double>(), 1.0, 0.01);
}

TEST_F(Gan, BadSizesAreConfigErrors) {
  ModelConfig c;
  c.image_size = 200;
  EXPECT_THROW(c.validate("x.yaml"), core::ConfigError);
  c = ModelConfig{};
  c.levels = 4;
  EXPECT_THROW(c.validate("x.yaml"), core::ConfigError);
}

TEST_F(Gan, TorchScriptMatchesTheFrontendExactly) {
  UNetGenerator g(tiny_model());
  init_weights(*g, 2);
  // Give the batch-norm buffers non-trivial values.
  g->train();
  g->forward(torch::randn({4, 3, 64, 64}));
  export_generator(g, path("gen.pt"));
  torch::jit::Module m = torch::jit::load(path("gen.pt"));
  const torch::Tensor x = torch::randn({1, 3, 64, 64});
  torch::NoGradGuard no_grad;
  g->eval();
  for (const bool batch_stats : {false, true}) {
    g->set_inference_modes(false, batch_stats);
    m.setattr("dropout_active", false);
    m.setattr("batch_stats", batch_stats);
    const torch::Tensor a = g->forward(x);
    const torch::Tensor b = m.forward({x}).toTensor();
    EXPECT_EQ((a - b).abs().max().item<float>(), 0.0f) << "batch_stats " << batch_stats;
  }
}

TEST_F(Gan, PhaseWeightsTurnATransposedConvolutionIntoConvolutionAndPixelShuffle) {
  torch::manual_seed(5);
  for (const bool bias : {false, true}) {
    const torch::Tensor w = torch::randn({6, 5, 4, 4});
    const torch::Tensor b = torch::randn({5});
    const torch::Tensor x = torch::randn({2, 6, 7, 9});
    const torch::Tensor expected = torch::conv_transpose2d(x, w, bias ? b : torch::Tensor(), 2, 1);
    const torch::Tensor got = torch::pixel_shuffle(
        torch::conv2d(x, phase_weights(w), bias ? b.repeat_interleave(4) : torch::Tensor(), 1, 1),
        2);
    ASSERT_EQ(got.sizes(), expected.sizes());
    EXPECT_LT((got - expected).abs().max().item<float>(), 1e-5f) << "bias " << bias;
  }
}

TEST_F(Gan, InferenceModuleComputesTheExportedForward) {
  UNetGenerator g(tiny_model());
  init_weights(*g, 2);
  g->train();
  g->forward(torch::randn({4, 3, 64, 64}));
  export_generator(g, path("gen.pt"));
  torch::jit::Module exported = torch::jit::load(path("gen.pt"));
  const ModelConfig c = tiny_model();
  std::vector<bool> blocks(static_cast<std::size_t>(c.levels), true);
  blocks[2] = false;  // a mixed module: some blocks rewritten, some not
  torch::jit::Module fast = inference_module(exported, c, blocks);
  const torch::Tensor x = torch::randn({1, 3, 64, 64});
  torch::NoGradGuard no_grad;
  for (const bool batch_stats : {false, true}) {
    for (torch::jit::Module* m : {&exported, &fast}) {
      m->setattr("dropout_active", false);
      m->setattr("batch_stats", batch_stats);
    }
    const torch::Tensor a = exported.forward({x}).toTensor();
    const torch::Tensor b = fast.forward({x}).toTensor();
    EXPECT_LT((a - b).abs().max().item<float>(), 1e-4f) << "batch_stats " << batch_stats;
  }
  // Dropout follows the attribute: on, two passes differ.
  fast.setattr("dropout_active", true);
  EXPECT_GT((fast.forward({x}).toTensor() - fast.forward({x}).toTensor()).abs().max().item<float>(),
            0.0f);
  EXPECT_THROW(inference_module(exported, c, {true}), core::Error);
}

TEST_F(Gan, PredictorLoadsMetadataAndRuns) {
  UNetGenerator g(tiny_model());
  init_weights(*g, 2);
  export_generator(g, path("gen.pt"));
  Predictor p = Predictor::load(path("gen.pt"));
  EXPECT_EQ(p.config().ngf, 4);
  EXPECT_EQ(p.config().levels, 6);
  EXPECT_TRUE(p.config().dropout_at_inference);
  const core::RgbImage out = p.predict(core::RgbImage(64, 64));
  EXPECT_EQ(out.width, 64);
  EXPECT_THROW(p.predict(core::RgbImage(32, 32)), core::InputError);
  EXPECT_THROW(p.probability(core::RgbImage(64, 64)), core::InputError);  // the rgb head has none
  // With 2 threads the Predictor runs the rewritten decoder, with 1 the module as exported: the
  // same image, up to a rounding step on a channel here and there.
  p.set_inference_modes(false, false);
  core::RgbImage input = core::render_map(core::OccupancyGrid(64, 64));
  core::draw_disc(input, {10, 10}, 3, core::colors::kStart);
  Predictor::set_threads(1);
  const core::RgbImage one = p.predict(input);
  Predictor::set_threads(2);
  const core::RgbImage two = p.predict(input);
  Predictor::set_threads(1);
  int off = 0;
  for (std::size_t i = 0; i < one.pixels.size(); ++i) {
    ASSERT_LE(std::abs(int{one.pixels[i]} - int{two.pixels[i]}), 1) << "byte " << i;
    off += one.pixels[i] != two.pixels[i];
  }
  EXPECT_LT(off, static_cast<int>(one.pixels.size()) / 100);
}

// Predictor::load's message for `file`, or "no error".
std::string error_of(const std::string& file) {
  try {
    Predictor::load(file);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST_F(Gan, DamagedWeightsAreRefusedByTheirChecksum) {
  UNetGenerator g(tiny_model());
  export_generator(g, path("gen.pt"));
  EXPECT_EQ(error_of(path("gen.pt")), "no error");
  // One weight changed inside the file, as bytes overwritten on a disk would change it: LibTorch
  // still reads the zip, the checksum does not match.
  torch::jit::ExtraFilesMap extra{{"cganrrt.json", ""}};
  torch::jit::Module m = torch::jit::load(path("gen.pt"), torch::kCPU, extra);
  const std::string stored = metadata_weights_crc32(extra["cganrrt.json"], "gen.pt");
  EXPECT_EQ(stored, weights_checksum(m));
  EXPECT_EQ(stored.size(), 8u);
  {
    torch::NoGradGuard no_grad;
    (*m.named_parameters().begin()).value.view(-1)[3] += 1.0f;
  }
  std::ostringstream bytes;
  m.save(bytes, extra);
  core::write_file_atomic(path("damaged.pt"), bytes.str());
  EXPECT_NE(error_of(path("damaged.pt")).find("do not match the checksum stored at export"),
            std::string::npos);
  // A file from before checksums (the paper-faithful bundled model) still loads, and rewriting
  // it (calibrate) gives it one.
  EXPECT_EQ(error_of(CGANRRT_LEGACY_MODEL), "no error");
  torch::jit::ExtraFilesMap legacy{{"cganrrt.json", ""}};
  torch::jit::load(CGANRRT_LEGACY_MODEL, torch::kCPU, legacy);
  EXPECT_EQ(metadata_weights_crc32(legacy["cganrrt.json"], "legacy"), "");
  // The bundled default model has one.
  torch::jit::ExtraFilesMap bundled{{"cganrrt.json", ""}};
  const torch::jit::Module b = torch::jit::load(CGANRRT_TEST_MODEL, torch::kCPU, bundled);
  EXPECT_EQ(metadata_weights_crc32(bundled["cganrrt.json"], "bundled"), weights_checksum(b));
}

TEST_F(Gan, BadModelFilesAreClearErrors) {
  EXPECT_NE(error_of(path("missing.pt")).find("no such model file"), std::string::npos);
  UNetGenerator g(tiny_model());
  export_generator(g, path("gen.pt"));
  const std::string bytes = core::read_file(path("gen.pt"));
  core::write_file_atomic(path("truncated.pt"), bytes.substr(0, bytes.size() / 2));
  EXPECT_NE(error_of(path("truncated.pt")).find("not a readable TorchScript model"),
            std::string::npos);
  core::write_file_atomic(path("foreign.pt"), "\x89PNG\r\n\x1a\n not a model");
  EXPECT_NE(error_of(path("foreign.pt")).find("not a readable TorchScript model"),
            std::string::npos);
  torch::jit::Module plain("plain");
  plain.register_parameter("w", torch::ones({2}), false);
  plain.define("def forward(self, x: Tensor) -> Tensor:\n    return x * self.w\n");
  plain.save(path("plain.pt"));
  EXPECT_NE(error_of(path("plain.pt")).find("without cganrrt metadata"), std::string::npos);
  // Metadata that claims another width than the tensors have.
  torch::jit::Module m = torch::jit::load(path("gen.pt"));
  ModelConfig wider = tiny_model();
  wider.ngf = 8;
  m.save(path("lying.pt"), {{"cganrrt.json", generator_metadata(wider)}});
  EXPECT_NE(error_of(path("lying.pt")).find("has shape"), std::string::npos);
  m.save(path("badmeta.pt"),
         {{"cganrrt.json", "{\"format\": \"cganrrt-generator\", \"vers\": 1}"}});
  EXPECT_NE(error_of(path("badmeta.pt")).find("unknown key"), std::string::npos);
  // A generator with a decoder tensor missing (the shapes checked up front are all there).
  torch::jit::Module partial("partial");
  for (const auto& p : m.named_parameters(false)) {
    if (p.name != "up1_weight") partial.register_parameter(p.name, p.value, false);
  }
  for (const auto& b : m.named_buffers(false)) partial.register_buffer(b.name, b.value);
  partial.define("def forward(self, x: Tensor) -> Tensor:\n    return x\n");
  partial.save(path("partial.pt"), {{"cganrrt.json", generator_metadata(tiny_model())}});
  EXPECT_NE(error_of(path("partial.pt")).find("the attribute dropout_active is missing"),
            std::string::npos);
  partial.register_attribute("dropout_active", c10::BoolType::get(), true);
  partial.register_attribute("batch_stats", c10::BoolType::get(), true);
  partial.save(path("partial.pt"), {{"cganrrt.json", generator_metadata(tiny_model())}});
  EXPECT_NE(error_of(path("partial.pt")).find("not a complete cganrrt generator"),
            std::string::npos);
}

TEST_F(Gan, OneEpochChangesParametersWithFiniteLosses) {
  const std::string data = make_dataset(6, 2);
  GanConfig c = tiny_config(data);
  c.train.epochs_decay = 0;
  TrainOptions o;
  o.out = path("run");
  const TrainReport r = train(c, o);
  ASSERT_TRUE(r.complete);
  ASSERT_EQ(r.epochs.size(), 1u);
  EXPECT_TRUE(std::isfinite(r.epochs[0].loss_d));
  EXPECT_TRUE(std::isfinite(r.epochs[0].loss_g_l1));
  EXPECT_GT(r.epochs[0].loss_g_l1, 0.0);
  EXPECT_TRUE(fs::exists(path("run/gen.pt")));
  EXPECT_TRUE(fs::exists(path("run/losses.csv")));
  EXPECT_TRUE(fs::exists(path("run/samples/epoch_001.png")));
  // The exported generator differs from a freshly initialised one.
  UNetGenerator fresh(c.model);
  init_weights(*fresh, c.train.seed);
  torch::jit::Module m = torch::jit::load(path("run/gen.pt"));
  bool changed = false;
  for (const auto& p : m.named_parameters()) {
    if (p.name == "down0_weight") changed = !torch::equal(p.value, fresh->down[0]->weight);
  }
  EXPECT_TRUE(changed);
  // A second run in the same directory must not overwrite it silently.
  EXPECT_THROW(train(c, o), core::InputError);
}

// The experiments (c) and (d) end to end: a generator with every extra input channel,
// trained on focal targets, exports a module of that many input channels that the Predictor runs
// on a plain RGB input.
TEST_F(Gan, ExtraInputChannelsAndFocalTargetsTrainExportAndPredict) {
  const std::string data = make_dataset(4, 2);
  GanConfig c = tiny_config(data);
  c.train.epochs_decay = 0;
  c.train.target = TargetKind::kFocal;
  c.model.input_start_goal = c.model.input_clearance = c.model.input_coords = true;
  ASSERT_EQ(c.model.in_channels(), 8);
  const TrainReport r = train_in(c, "run");
  ASSERT_TRUE(r.complete);
  EXPECT_TRUE(std::isfinite(r.epochs[0].loss_g_l1));
  torch::jit::ExtraFilesMap extra{{"cganrrt.json", ""}};
  torch::jit::Module m = torch::jit::load(path("run/gen.pt"), torch::kCPU, extra);
  for (const auto& p : m.named_parameters()) {
    if (p.name == "down0_weight") {
      EXPECT_EQ(p.value.size(1), 8);
    }
  }
  EXPECT_NE(extra["cganrrt.json"].find("\"target\": \"focal\""), std::string::npos);
  Predictor p = Predictor::load(path("run/gen.pt"));
  EXPECT_EQ(p.config().in_channels(), 8);
  core::RgbImage input = core::render_map(core::OccupancyGrid(64, 64));
  core::draw_problem(input, {10, 10}, {50, 50}, 3);
  EXPECT_EQ(p.predict(input).width, 64);
  // The start and goal channels need the discs.
  EXPECT_THROW(p.predict(core::RgbImage(64, 64)), core::InputError);
}

// The experiment (b): the one-channel probability head trains with and without the GAN
// loss, exports a one-channel module equal to the frontend, and predicts the paper's picture: the
// input with the pixels at or above the model's threshold green.
TEST_F(Gan, ProbabilityHeadTrainsExportsAndPredictsItsThresholdedRegion) {
  const std::string data = make_dataset(4, 2);
  for (const double lambda_gan : {0.0, 1.0}) {
    GanConfig c = tiny_config(data);
    c.train.epochs_decay = 0;
    c.model.head = HeadKind::kProbability;
    c.train.lambda_gan = lambda_gan;
    const std::string run = lambda_gan > 0 ? "gan" : "alone";
    const TrainReport r = train_in(c, run);
    ASSERT_TRUE(r.complete);
    EXPECT_TRUE(std::isfinite(r.epochs[0].loss_g_l1));
    EXPECT_GT(r.epochs[0].loss_g_l1, 0.0);
    if (lambda_gan > 0) {
      EXPECT_GT(r.epochs[0].loss_d, 0.0);
    } else {
      EXPECT_EQ(r.epochs[0].loss_d, 0.0);  // no discriminator steps
    }
    // The threshold chosen on validation is one of the candidates and travels in gen.pt.
    const double t = r.epochs[0].threshold;
    EXPECT_NEAR(t * 10, std::round(t * 10), 1e-9);
    EXPECT_GE(t, 0.1 - 1e-9);
    EXPECT_LE(t, 0.9 + 1e-9);
    const Predictor p = Predictor::load(path(run + "/gen.pt"));
    EXPECT_EQ(p.config().out_channels(), 1);
    EXPECT_DOUBLE_EQ(p.config().threshold, t);
  }
  ModelConfig m = tiny_model();
  m.head = HeadKind::kProbability;
  UNetGenerator g(m);
  init_weights(*g, 2);
  g->eval();
  g->set_inference_modes(false, false);
  const torch::Tensor x = torch::randn({1, 3, 64, 64});
  torch::NoGradGuard no_grad;
  const torch::Tensor y = g->forward(x);
  ASSERT_EQ(y.size(1), 1);
  EXPECT_GE(y.min().item<float>(), 0.0f);
  EXPECT_LE(y.max().item<float>(), 1.0f);
  export_generator(g, path("prob.pt"));
  torch::jit::Module module = torch::jit::load(path("prob.pt"));
  module.setattr("dropout_active", false);
  module.setattr("batch_stats", false);
  EXPECT_EQ((module.forward({x}).toTensor() - y).abs().max().item<float>(), 0.0f);
  core::RgbImage input = core::render_map(core::OccupancyGrid(64, 64));
  core::draw_problem(input, {10, 10}, {50, 50}, 3);
  for (const double threshold : {0.0, 1.0}) {
    m.threshold = threshold;
    UNetGenerator h(m);
    init_weights(*h, 2);
    export_generator(h, path("prob.pt"));
    const core::RgbImage out = Predictor::load(path("prob.pt")).predict(input);
    std::size_t green = 0;
    for (int py = 0; py < 64; ++py) {
      for (int px = 0; px < 64; ++px) green += out.at(px, py) == core::colors::kPath ? 1 : 0;
    }
    // Threshold 0 takes every pixel; a fresh generator's sigmoid stays below 1.
    EXPECT_EQ(green, threshold == 0.0 ? 64u * 64u : 0u) << threshold;
  }
  // predict() is probability() cut at the threshold: at the median, about half the pixels.
  Predictor p = Predictor::load(path("prob.pt"));
  p.set_inference_modes(false, false);
  const core::Grid<float> prob = p.probability(input);
  std::vector<float> sorted = prob.cells();
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const float median = sorted[sorted.size() / 2];
  ASSERT_GT(median, 0.0f);
  ASSERT_LT(median, 1.0f);
  p.set_threshold(median);
  const core::RgbImage cut = p.predict(input);
  std::size_t on = 0;
  for (int py = 0; py < 64; ++py) {
    for (int px = 0; px < 64; ++px) {
      const bool green = cut.at(px, py) == core::colors::kPath;
      ASSERT_EQ(green, prob(px, py) >= median) << px << "," << py;
      on += green ? 1 : 0;
    }
  }
  EXPECT_GT(on, 64u * 64u / 4);
  EXPECT_LT(on, 64u * 64u * 3 / 4);
}

// clDice (gan::cldice_loss): the soft skeleton of a bar is its centre line, and a corridor cut
// off a room costs clDice far more than Dice, which weighs the cut by its area. Gradients reach the
// prediction, and a run trains with it.
// A car dataset's manifest for make_dataset's images: every map a car, the motions alternating.
// With `yaws`, each line also has the poses' yaws (degrees), as a car dataset's do.
void write_car_manifest(const std::string& dir, int train, int val, double radius,
                        bool yaws = false, bool headings = false) {
  std::string text;
  int index = 0;
  for (const auto& [split, n] : {std::pair<std::string, int>{"train", train}, {"val", val}}) {
    for (int i = 0; i < n; ++i, ++index) {
      char file[32];
      std::snprintf(file, sizeof file, "%s/%06d.png", split.c_str(), i);
      text += std::string("{\"index\":") + std::to_string(index) + ",\"file\":\"" + file +
              "\",\"vehicle\":{\"motion\":\"" + (index % 2 ? "dubins" : "reeds-shepp") +
              "\",\"turning_radius\":" + std::to_string(radius) + ",\"robot_radius\":2}" +
              (yaws ? ",\"start_yaw\":" + std::to_string(30 * index) +
                          ",\"goal_yaw\":" + std::to_string(-45 * index)
                    : std::string()) +
              (headings ? std::string(",\"headings\":\"headings/") + file + "\"" : std::string()) +
              "}\n";
    }
  }
  core::write_file_atomic(dir + "/manifest.jsonl", text);
}

TEST_F(Gan, CarModelSeesItsCarAndRefusesOthers) {
  const std::string data = make_dataset(4, 2);
  write_car_manifest(data, 4, 2, 10.0);
  GanConfig c = tiny_config(data);
  c.model.head = HeadKind::kProbability;
  c.model.vehicle.motions = {"dubins", "reeds-shepp"};
  c.model.vehicle.turning_radius_min = 6;
  c.model.vehicle.turning_radius_max = 16;
  c.train.lambda_gan = 0;
  ASSERT_TRUE(train_in(c, "car").complete);
  Predictor p = Predictor::load(path("car/gen.pt"));
  EXPECT_EQ(p.config().in_channels(), 5);
  EXPECT_EQ(p.config().vehicle.motions, c.model.vehicle.motions);
  EXPECT_DOUBLE_EQ(p.config().vehicle.turning_radius_max, 16);
  p.set_inference_modes(false, false);
  core::RgbImage input = core::render_map(core::OccupancyGrid(64, 64));
  core::draw_problem(input, {10, 10}, 0.0, {50, 50}, 1.0, 3, 4);
  const VehicleCondition dubins{"dubins", 8.0, 2.0};
  const VehicleCondition reverse{"reeds-shepp", 8.0, 2.0};
  const VehicleCondition wide{"dubins", 15.0, 2.0};
  const VehicleCondition thin{"dubins", 8.0, 0.5};
  // The car reaches the network: another motion or radius is another prediction.
  const core::Grid<float> a = p.probability(input, &dubins);
  EXPECT_NE(a.cells(), p.probability(input, &reverse).cells());
  EXPECT_NE(a.cells(), p.probability(input, &wide).cells());
  EXPECT_EQ(a.cells(), p.probability(input, &dubins).cells());
  // A thinner footprint than the training paths' is served: its region is the same.
  EXPECT_EQ(a.cells(), p.probability(input, &thin).cells());
  // A wider one is refused, naming both footprints.
  const VehicleCondition fat{"dubins", 8.0, 3.0};
  try {
    p.probability(input, &fat);
    FAIL() << "a 3 px footprint was accepted";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("footprint radius at most 2 px (model pixels), not 3 px"),
              std::string::npos)
        << e.what();
  }
  // Without a car, or with one outside its range, the model refuses, naming both.
  EXPECT_THROW(p.probability(input), core::InputError);
  const VehicleCondition far{"dubins", 40.0, 2.0};
  try {
    p.probability(input, &far);
    FAIL() << "a 40 px car was accepted";
  } catch (const core::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("serves dubins and reeds-shepp cars of turning radius 6-16 px"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("dubins car of turning radius 40 px"), std::string::npos) << what;
  }
  // A point-robot model takes no car planes and ignores a car.
  const Predictor plain = Predictor::load(CGANRRT_TEST_MODEL);
  EXPECT_EQ(plain.config().in_channels(), 3);
  // A training image whose map has no car in the manifest, or a car the model does not serve,
  // stops the run before it starts, naming the image.
  write_car_manifest(data, 3, 2, 10.0);
  try {
    train_in(c, "missing");
    FAIL() << "trained without the fourth map's car";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("000003.png: has no car"), std::string::npos) << e.what();
  }
  write_car_manifest(data, 4, 2, 30.0);
  EXPECT_THROW(train_in(c, "outside"), core::InputError);
}

TEST_F(Gan, AHeadingPlanesModelSeesThePosesYaws) {
  const std::string data = make_dataset(4, 2);
  write_car_manifest(data, 4, 2, 10.0, true);
  GanConfig c = tiny_config(data);
  c.model.head = HeadKind::kProbability;
  c.model.vehicle.motions = {"dubins", "reeds-shepp"};
  c.model.vehicle.turning_radius_min = 6;
  c.model.vehicle.turning_radius_max = 16;
  c.model.vehicle.heading_planes = true;
  c.train.lambda_gan = 0;
  c.train.flip = true;
  ASSERT_TRUE(train_in(c, "planes").complete);
  Predictor p = Predictor::load(path("planes/gen.pt"));
  EXPECT_EQ(p.config().in_channels(), 9);
  EXPECT_TRUE(p.config().vehicle.heading_planes);
  p.set_inference_modes(false, false);
  core::RgbImage input = core::render_map(core::OccupancyGrid(64, 64));
  core::draw_problem(input, {10, 10}, 0.0, {50, 50}, 1.0, 3, 4);
  // The same picture with other yaws in the planes is another prediction.
  const VehicleCondition car{"dubins", 8.0, 2.0, 0.0, 1.0};
  const VehicleCondition turned{"dubins", 8.0, 2.0, 2.0, -1.0};
  const core::Grid<float> a = p.probability(input, &car);
  EXPECT_EQ(a.cells(), p.probability(input, &car).cells());
  EXPECT_NE(a.cells(), p.probability(input, &turned).cells());
  // A dataset whose manifest has no yaws cannot train it, and says why.
  write_car_manifest(data, 4, 2, 10.0);
  try {
    train_in(c, "no_yaws");
    FAIL() << "trained heading planes without the poses' yaws";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("has no start_yaw and goal_yaw"), std::string::npos)
        << e.what();
  }
}

// Heading targets for a synthetic dataset with a car manifest (write_car_manifest with
// `headings`): every green pixel of a target heads along +x (bin 0), as its line from the start
// on the left to the goal on the right roughly does.
void write_heading_targets(const std::string& dir, int train, int val) {
  for (const auto& [split, n] : {std::pair<std::string, int>{"train", train}, {"val", val}}) {
    fs::create_directories(dir + "/headings/" + split);
    for (int i = 0; i < n; ++i) {
      char file[32];
      std::snprintf(file, sizeof file, "%s/%06d.png", split.c_str(), i);
      const core::RgbImage pair = core::load_rgb_image(dir + "/" + file);
      const int size = pair.height;
      std::vector<std::uint8_t> bits(static_cast<std::size_t>(size) * size, 0);
      for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
          if (pair.at(size + x, y) == core::colors::kPath) bits[y * size + x] = 1;
        }
      }
      core::save_gray_png(dir + "/headings/" + file, size, size, bits);
    }
  }
}

TEST_F(Gan, HeadingLossCountsOnlyThePixelsWithAHeading) {
  const torch::Tensor fake = torch::full({1, 8, 2, 2}, 0.25);
  torch::Tensor target = torch::zeros({1, 8, 2, 2});
  EXPECT_EQ(heading_loss(fake, target).item<double>(), 0.0);
  target[0][3][1][0] = 1;  // one pixel holds bin 3: its 8 bins count, the other pixels none
  const double want = -(std::log(0.25) + 7 * std::log(0.75)) / 8;
  EXPECT_NEAR(heading_loss(fake, target).item<double>(), want, 1e-6);
}

TEST_F(Gan, AHeadingModelLearnsItsTargetsHeadings) {
  const std::string data = make_dataset(4, 2);
  write_car_manifest(data, 4, 2, 10.0, false, true);
  write_heading_targets(data, 4, 2);
  GanConfig c = tiny_config(data);
  c.model.head = HeadKind::kProbability;
  c.model.vehicle.motions = {"dubins", "reeds-shepp"};
  c.model.vehicle.turning_radius_min = 6;
  c.model.vehicle.turning_radius_max = 16;
  c.model.heading_output = true;
  c.train.lambda_gan = 0;
  c.train.flip = false;  // a flipped target heads along -x
  c.train.epochs = 25;
  c.train.epochs_decay = 0;
  c.train.lr = 2e-3;
  const TrainReport r = train_in(c, "headings");
  ASSERT_TRUE(r.complete);
  EXPECT_TRUE(std::isfinite(r.epochs.back().loss_g_l1));
  // Validation scores the headings: the most likely bin is the targets' more often at the end.
  EXPECT_GE(r.epochs.front().val_heading_hit, 0.0);
  EXPECT_GT(r.epochs.back().val_heading_hit, r.epochs.front().val_heading_hit);
  EXPECT_LE(r.epochs.back().val_heading_hit, 1.0);
  EXPECT_NE(core::read_file(path("headings/losses.csv")).find("val_heading_hit"),
            std::string::npos);
  Predictor p = Predictor::load(path("headings/gen.pt"));
  EXPECT_TRUE(p.config().heading_output);
  EXPECT_EQ(p.config().out_channels(), 1 + core::kHeadingBins);
  p.set_inference_modes(false, false);
  const core::RgbImage pair = core::load_rgb_image(data + "/train/000000.png");
  core::RgbImage input(64, 64);
  core::RgbImage target(64, 64);
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      input.set(x, y, pair.at(x, y));
      target.set(x, y, pair.at(64 + x, y));
    }
  }
  const VehicleCondition car{"reeds-shepp", 10.0, 2.0};
  const Probabilities out = p.probabilities(input, &car);
  EXPECT_EQ(out.path.cells(), p.probability(input, &car).cells());
  ASSERT_EQ(out.headings.size(), static_cast<std::size_t>(core::kHeadingBins));
  // On the target's pixels, the bin every target holds is more likely than its opposite.
  double along = 0;
  double against = 0;
  for (int y = 0; y < 64; ++y) {
    for (int x = 0; x < 64; ++x) {
      if (!(target.at(x, y) == core::colors::kPath)) continue;
      along += out.headings[0](x, y);
      against += out.headings[4](x, y);
    }
  }
  EXPECT_GT(along, 2 * against) << along << " against " << against;
  // A dataset without heading targets cannot train it, and says which image lacks one.
  write_car_manifest(data, 4, 2, 10.0);
  try {
    train_in(c, "no_headings");
    FAIL() << "trained a heading output without heading targets";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("000000.png: has no heading target"), std::string::npos)
        << e.what();
  }
  // The heading output is a car model's, on the probability head.
  GanConfig rgb = c;
  rgb.model.head = HeadKind::kRgb;
  try {
    rgb.model.validate("car.yaml");
    FAIL() << "a heading output on the rgb head was accepted";
  } catch (const core::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("model.heading_output"), std::string::npos) << e.what();
  }
}

TEST_F(Gan, ClDiceSkeletonIsTheCentreLineAndPunishesABreak) {
  torch::Tensor bar = torch::zeros({1, 1, 64, 64});
  bar.index_put_({0, 0, torch::indexing::Slice(10, 15), torch::indexing::Slice(5, 59)}, 1.0);
  const torch::Tensor skel = soft_skeleton(bar, 10);
  const auto on = [&](int y, int x) { return skel[0][0][y][x].item<float>(); };
  for (int x = 10; x < 54; ++x) EXPECT_GT(on(12, x), 0.5f) << x;  // the centre row
  for (int x = 10; x < 54; ++x) {
    for (const int y : {10, 14}) EXPECT_EQ(on(y, x), 0.0f) << y << "," << x;  // not the rims
  }
  EXPECT_EQ((skel * (1 - bar)).sum().item<float>(), 0.0f);  // nothing outside the bar
  EXPECT_LT(cldice_loss(bar, bar, 10).item<float>(), 0.02f);

  // A room (rows 10-39) with a 3 px corridor leaving it (rows 24-26): cutting the corridor
  // costs Dice its 9 pixels' share of the whole area, clDice a stretch of a centre line on which
  // the corridor and the room weigh alike.
  torch::Tensor room = torch::zeros({1, 1, 64, 64});
  room.index_put_({0, 0, torch::indexing::Slice(10, 40), torch::indexing::Slice(5, 31)}, 1.0);
  room.index_put_({0, 0, torch::indexing::Slice(24, 27), torch::indexing::Slice(31, 60)}, 1.0);
  torch::Tensor broken = room.clone();
  broken.index_put_({0, 0, torch::indexing::Slice(), torch::indexing::Slice(44, 47)}, 0.0);
  const auto dice = [](const torch::Tensor& p, const torch::Tensor& t) {
    return 1 - ((2 * (p * t).sum() + 1) / (p.sum() + t.sum() + 1)).item<float>();
  };
  const float dice_cost = dice(broken, room) - dice(room, room);
  const float cl_cost =
      cldice_loss(broken, room, 10).item<float>() - cldice_loss(room, room, 10).item<float>();
  EXPECT_GT(dice_cost, 0.0f);
  EXPECT_GT(cl_cost, 3.0f * dice_cost) << cl_cost << " vs " << dice_cost;

  torch::Tensor p = torch::full({1, 1, 64, 64}, 0.5, torch::requires_grad());
  cldice_loss(p, bar, 10).backward();
  EXPECT_GT(p.grad().abs().sum().item<float>(), 0.0f);

  const std::string data = make_dataset(4, 2);
  GanConfig c = tiny_config(data);
  c.train.epochs_decay = 0;
  c.model.head = HeadKind::kProbability;
  c.train.lambda_gan = 0;
  c.train.lambda_cldice = 1;
  const TrainReport r = train_in(c, "cldice");
  ASSERT_TRUE(r.complete);
  EXPECT_TRUE(std::isfinite(r.epochs[0].loss_g_l1));
  EXPECT_GT(r.epochs[0].loss_g_l1, 0.0);
}

// cganrrt calibrate's writer: the copy carries the new threshold and its record, keeps the other
// metadata and the weights, and predicts what the original predicts with that threshold set.
TEST_F(Gan, CalibratedCopyCarriesItsThresholdAndPredictsLikeTheOverride) {
  ModelConfig m = tiny_model();
  m.head = HeadKind::kProbability;
  UNetGenerator g(m);
  init_weights(*g, 2);
  export_generator(g, path("cal_in.pt"), TrainingRecord{2, 4, 1, TargetKind::kPaths, 0.1});
  core::RgbImage input = core::render_map(core::OccupancyGrid(64, 64));
  core::draw_problem(input, {10, 10}, {50, 50}, 3);
  // The median probability as the threshold, so that the region is neither empty nor everything.
  Predictor in = Predictor::load(path("cal_in.pt"));
  in.set_inference_modes(false, false);
  std::vector<float> p;
  {
    g->eval();
    g->set_inference_modes(false, false);
    torch::NoGradGuard no_grad;
    torch::Tensor x = torch::zeros({1, 3, 64, 64});
    for (int y = 0; y < 64; ++y) {
      for (int px = 0; px < 64; ++px) {
        const core::Rgb c = input.at(px, y);
        x[0][0][y][px] = c.r / 127.5 - 1;
        x[0][1][y][px] = c.g / 127.5 - 1;
        x[0][2][y][px] = c.b / 127.5 - 1;
      }
    }
    const torch::Tensor y = g->forward(x).flatten().contiguous();
    p.assign(y.data_ptr<float>(), y.data_ptr<float>() + y.numel());
  }
  std::nth_element(p.begin(), p.begin() + p.size() / 2, p.end());
  const double t = p[p.size() / 2];
  CalibrationRecord record;
  record.rule = "test rule";
  record.split = "val";
  record.maps = 7;
  record.connectivity = 0.75;
  record.region_ratio = 1.25;
  write_calibrated(path("cal_in.pt"), path("cal_out.pt"), t, record);
  torch::jit::ExtraFilesMap extra{{"cganrrt.json", ""}};
  torch::jit::load(path("cal_out.pt"), torch::kCPU, extra);
  const std::string& meta = extra["cganrrt.json"];
  for (const char* kept :
       {"\"world_size\": 2", "\"rule\": \"test rule\"", "\"maps\": 7", "\"split\": \"val\""}) {
    EXPECT_NE(meta.find(kept), std::string::npos) << kept << "\n" << meta;
  }
  Predictor out = Predictor::load(path("cal_out.pt"));
  EXPECT_DOUBLE_EQ(out.config().threshold, t);
  out.set_inference_modes(false, false);
  in.set_threshold(t);
  const core::RgbImage a = in.predict(input);
  const core::RgbImage b = out.predict(input);
  EXPECT_EQ(a.pixels, b.pixels);
  std::size_t green = 0;
  for (int y = 0; y < 64; ++y) {
    for (int px = 0; px < 64; ++px) green += b.at(px, y) == core::colors::kPath ? 1 : 0;
  }
  EXPECT_GT(green, 0u);
  EXPECT_LT(green, 64u * 64u);
  // In place, a second time: the file stays a loadable generator with the newer threshold.
  write_calibrated(path("cal_out.pt"), path("cal_out.pt"), 0.25, record);
  EXPECT_DOUBLE_EQ(Predictor::load(path("cal_out.pt")).config().threshold, 0.25);
  // Refused: thresholds outside (0, 1), and the rgb head, whose region has no threshold.
  EXPECT_THROW(in.set_threshold(1.0), core::InputError);
  EXPECT_THROW(write_calibrated(path("cal_in.pt"), path("bad.pt"), 0.0, record), core::InputError);
  UNetGenerator rgb(tiny_model());
  init_weights(*rgb, 2);
  export_generator(rgb, path("rgb.pt"));
  EXPECT_THROW(write_calibrated(path("rgb.pt"), path("bad.pt"), 0.5, record), core::InputError);
  EXPECT_THROW(Predictor::load(path("rgb.pt")).set_threshold(0.5), core::InputError);
  EXPECT_FALSE(std::filesystem::exists(path("bad.pt")));
}

// Two runs logged the same losses and exported the same generator.
void expect_same_runs(const TrainReport& a, const TrainReport& b, const std::string& gen_a,
                      const std::string& gen_b) {
  ASSERT_TRUE(a.complete);
  ASSERT_TRUE(b.complete);
  ASSERT_EQ(b.epochs.size(), a.epochs.size());
  for (std::size_t i = 0; i < a.epochs.size(); ++i) {
    EXPECT_DOUBLE_EQ(a.epochs[i].loss_d, b.epochs[i].loss_d) << i;
    EXPECT_DOUBLE_EQ(a.epochs[i].loss_g_l1, b.epochs[i].loss_g_l1) << i;
  }
  torch::jit::Module ma = torch::jit::load(gen_a);
  torch::jit::Module mb = torch::jit::load(gen_b);
  auto pa = ma.named_parameters();
  auto pb = mb.named_parameters();
  auto ib = pb.begin();
  for (const auto& p : pa) {
    EXPECT_TRUE(torch::equal(p.value, (*ib).value)) << p.name;
    ++ib;
  }
}

TEST_F(Gan, ResumeEqualsAnUninterruptedRun) {
  const GanConfig c = tiny_config(make_dataset(6, 2));
  const TrainReport a = train_in(c, "straight");

  TrainOptions stopped;
  stopped.out = path("resumed");
  std::atomic<int> polls{0};
  stopped.should_stop = [&] { return ++polls == 5; };  // mid-way through the second epoch
  const TrainReport partial = train(c, stopped);
  ASSERT_FALSE(partial.complete);
  const TrainReport b = train_in(c, "resumed", true);
  expect_same_runs(a, b, path("straight/gen.pt"), path("resumed/gen.pt"));
}

// A run killed outright, with no chance to save, resumes from its last periodic checkpoint and
// still ends as an uninterrupted run does.
TEST_F(Gan, PeriodicCheckpointSurvivesAKill) {
  const GanConfig c = tiny_config(make_dataset(6, 2));
  const TrainReport a = train_in(c, "straight");

  TrainOptions killed;
  killed.out = path("killed");
  killed.checkpoint_every_s = 1e-9;  // before every step but an epoch's first
  int steps = 0;
  killed.on_step = [&](int, int, int, double) {
    if (++steps == 5) throw std::runtime_error("killed");  // in the second epoch
  };
  EXPECT_THROW(train(c, killed), std::runtime_error);
  {  // the checkpoint on disk is from before the fatal step, not from the last epoch end
    torch::serialize::InputArchive archive;
    archive.load_from(path("killed/checkpoint.pt"));
    torch::Tensor position;
    archive.read("position", position);
    EXPECT_EQ(position[0].item<double>(), 1.0);  // 0-based epoch
    EXPECT_EQ(position[1].item<double>(), 1.0);  // steps done in it
  }
  const TrainReport b = train_in(c, "killed", true);
  expect_same_runs(a, b, path("straight/gen.pt"), path("killed/gen.pt"));
}

// The generator weights stored in a run's checkpoint.
std::vector<torch::Tensor> checkpoint_generator(const ModelConfig& model, const std::string& file) {
  torch::serialize::InputArchive archive;
  archive.load_from(file);
  torch::serialize::InputArchive g;
  archive.read("generator", g);
  UNetGenerator gen(model);
  gen->load(g);
  std::vector<torch::Tensor> out;
  for (const auto& p : gen->parameters()) out.push_back(p.detach().clone());
  return out;
}

TEST_F(Gan, InitStartsANewRunFromAnotherRunsWeights) {
  const std::string data = make_dataset(6, 2);
  GanConfig c = tiny_config(data);
  c.train.epochs_decay = 0;
  TrainOptions first;
  first.out = path("first");
  ASSERT_TRUE(train(c, first).complete);

  // A new run (another schedule and seed) stopped before its first step holds the first run's
  // generator, not a fresh one.
  GanConfig next = c;
  next.train.lr = 1e-4;
  next.train.seed = 7;
  TrainOptions init;
  init.out = path("second");
  init.init_from = path("first/checkpoint.pt");
  init.should_stop = [] { return true; };
  EXPECT_FALSE(train(next, init).complete);
  const auto a = checkpoint_generator(c.model, path("first/checkpoint.pt"));
  const auto b = checkpoint_generator(c.model, path("second/checkpoint.pt"));
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_TRUE(torch::equal(a[i], b[i])) << i;
  // and it trains on from there like any run.
  init.out = path("third");
  init.should_stop = nullptr;
  const TrainReport r = train(next, init);
  ASSERT_TRUE(r.complete);
  EXPECT_EQ(r.epochs.size(), 1u);
  EXPECT_DOUBLE_EQ(r.epochs[0].lr, 1e-4);

  const auto error_of = [&](const GanConfig& config, TrainOptions o) -> std::string {
    try {
      train(config, o);
    } catch (const core::InputError& e) {
      return e.what();
    }
    return "no error";
  };
  GanConfig wider = c;
  wider.model.ngf = 8;
  TrainOptions bad;
  bad.out = path("bad");
  bad.init_from = path("first/checkpoint.pt");
  EXPECT_NE(error_of(wider, bad).find("ngf (checkpoint 4, config 8)"), std::string::npos)
      << error_of(wider, bad);
  bad.init_from = path("first/gen.pt");
  EXPECT_NE(error_of(c, bad).find("not a cganrrt training checkpoint"), std::string::npos)
      << error_of(c, bad);
  bad.init_from = path("first/none.pt");
  EXPECT_NE(error_of(c, bad).find("no such checkpoint"), std::string::npos);
  bad.init_from = path("first/checkpoint.pt");
  bad.out = path("first");
  bad.resume = true;
  EXPECT_NE(error_of(c, bad).find("pass one of them"), std::string::npos);
  // None of the refused runs wrote anything.
  EXPECT_FALSE(fs::exists(path("bad")));
}

TEST_F(Gan, SelectByConnectivityExportsTheEpochThatConnects) {
  const std::string data = make_dataset(6, 2);
  GanConfig c = tiny_config(data);
  c.train.select_by = SelectBy::kConnectivity;
  TrainOptions o;
  o.out = path("run");
  EXPECT_THROW(train(c, o), core::InputError);  // no connectivity check to select by
  // Only the first epoch's predictions "connect": its weights are exported even when the second
  // epoch's IoU is higher.
  int calls = 0;
  o.validation_check = [&](const core::RgbImage&, const core::RgbImage&, const core::RgbImage&) {
    return ++calls <= c.train.val_samples;
  };
  const TrainReport r = train(c, o);
  ASSERT_TRUE(r.complete);
  ASSERT_EQ(r.epochs.size(), 2u);
  EXPECT_DOUBLE_EQ(r.epochs[0].val_connectivity, 1.0);
  EXPECT_DOUBLE_EQ(r.epochs[1].val_connectivity, 0.0);
  EXPECT_NEAR(r.best_score, 1.0, 1e-5);
  torch::serialize::InputArchive best;
  best.load_from(path("run/best.pt"));
  torch::Tensor position;
  best.read("position", position);
  EXPECT_EQ(position[0].item<double>(), 1.0);  // written after epoch 1
}

// train.extra_train's maps join data's: training on both is training on one dataset that holds
// them all, to the last bit of the weights; an extra directory without maps is refused.
TEST_F(Gan, ExtraTrainingMapsTrainAsOneDatasetHoldingThemAll) {
  const std::string data = make_dataset(2, 1, "data");
  const std::string extra = make_dataset(4, 0, "extra", 5);
  make_dataset(2, 1, "both");
  make_dataset(4, 0, "both", 5, /*first=*/2);
  GanConfig c = tiny_config(data);
  c.train.extra_train = {extra};
  c.train.epochs_decay = 0;
  const TrainReport joined = train_in(c, "joined");
  GanConfig one = tiny_config(path("both"));
  one.train.epochs_decay = 0;
  const TrainReport single = train_in(one, "single");
  ASSERT_TRUE(joined.complete);
  EXPECT_EQ(joined.weights_hash, single.weights_hash);
  // The same run without the extra maps ends elsewhere: they were trained on.
  c.train.extra_train.clear();
  EXPECT_NE(train_in(c, "alone").weights_hash, joined.weights_hash);

  fs::create_directories(path("empty/train"));
  c.train.extra_train = {path("empty")};
  try {
    train_in(c, "refused");
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("empty/train holds no training images"), std::string::npos)
        << e.what();
  }
}

TEST_F(Gan, MisSizedDatasetIsRefusedBeforeTraining) {
  const std::string data = make_dataset(2, 1);
  GanConfig c = tiny_config(data);
  c.model.image_size = 128;
  c.model.levels = 7;
  TrainOptions o;
  o.out = path("run");
  try {
    train(c, o);
    FAIL();
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("expected a 256x128 image"), std::string::npos)
        << e.what();
  }
}

// Python's torch.jit.load runs the same file to the same output (Debian's python3-torch), up to
// float summation order: the two processes may run OpenBLAS on different thread counts.
TEST_F(Gan, PythonLoadsTheExportWhenAvailable) {
  if (std::system("/usr/bin/python3 -c 'import torch' >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "python3-torch is not installed";
  }
  UNetGenerator g(tiny_model());
  init_weights(*g, 4);
  export_generator(g, path("gen.pt"));
  g->eval();
  g->set_inference_modes(false, false);
  torch::NoGradGuard no_grad;
  const torch::Tensor x = torch::randn({1, 3, 64, 64});
  const torch::Tensor y = g->forward(x).contiguous();
  core::write_file_atomic(path("x.bin"), std::string(static_cast<const char*>(x.data_ptr()),
                                                     x.numel() * sizeof(float)));
  core::write_file_atomic(path("y.bin"), std::string(static_cast<const char*>(y.data_ptr()),
                                                     y.numel() * sizeof(float)));
  const std::string script =
      "import sys, torch\n"
      "m = torch.jit.load(sys.argv[1])\n"
      "m.dropout_active = False\n"
      "m.batch_stats = False\n"
      "x = torch.from_file(sys.argv[2], size=3*64*64, dtype=torch.float32).view(1, 3, 64, 64)\n"
      "y = torch.from_file(sys.argv[3], size=3*64*64, dtype=torch.float32).view(1, 3, 64, 64)\n"
      "d = (m(x) - y).abs().max().item()\n"
      "print('maxdiff', d)\n"
      "sys.exit(0 if d <= 1e-6 else 1)\n";
  core::write_file_atomic(path("check.py"), script);
  const std::string cmd = "/usr/bin/python3 " + path("check.py") + " " + path("gen.pt") + " " +
                          path("x.bin") + " " + path("y.bin");
  EXPECT_EQ(std::system(cmd.c_str()), 0);
}

}  // namespace
}  // namespace cganrrt::gan
