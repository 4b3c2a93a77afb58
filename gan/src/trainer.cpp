#include "cganrrt/gan/trainer.hpp"

#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <future>
#include <thread>

#include "cganrrt/core/config.hpp"
#include "cganrrt/core/error.hpp"
#include "cganrrt/core/files.hpp"
#include "cganrrt/core/image.hpp"
#include "cganrrt/core/render.hpp"
#include "cganrrt/core/stats.hpp"
#include "cganrrt/gan/metrics.hpp"
#include "cganrrt/gan/networks.hpp"
#include "cganrrt/gan/torchscript.hpp"
#include "checkpoint.hpp"
#include "communicator.hpp"
#include "gan_step.hpp"
#include "loss_history.hpp"
#include "pair_loader.hpp"
#include "tensor_image.hpp"
#include "threads.hpp"
#include "training_images.hpp"

namespace cganrrt::gan {
namespace fs = std::filesystem;

double lr_factor(int epoch_index, int epochs, int epochs_decay) {
  return 1.0 - std::max(0, epoch_index + 1 - epochs) / static_cast<double>(epochs_decay + 1);
}

namespace {

using Clock = std::chrono::steady_clock;

std::vector<torch::Tensor> parameters_and_buffers(torch::nn::Module& m) {
  std::vector<torch::Tensor> all = m.parameters();
  for (const auto& b : m.buffers()) all.push_back(b);
  return all;
}

// FNV-1a over the bytes of every tensor, in order.
std::uint64_t fnv1a(const std::vector<torch::Tensor>& tensors) {
  std::uint64_t h = 1469598103934665603ULL;
  for (const torch::Tensor& t : tensors) {
    const torch::Tensor c = t.detach().to(torch::kCPU).contiguous();
    const auto* bytes = static_cast<const unsigned char*>(c.data_ptr());
    for (std::size_t i = 0; i < c.nbytes(); ++i) {
      h ^= bytes[i];
      h *= 1099511628211ULL;
    }
  }
  return h;
}

// A heading model's output (1 + K x S x S) against its heading target (K x S x S): the target's
// pixels with a heading, and those of them where the output's most likely bin is one the target
// holds.
std::pair<double, double> heading_hits_of(const torch::Tensor& output,
                                          const torch::Tensor& target) {
  const torch::Tensor mask = target.sum(0) > 0;
  const torch::Tensor best = output.slice(0, 1).argmax(0, /*keepdim=*/true);
  const torch::Tensor hit = target.gather(0, best).squeeze(0) > 0;
  return {hit.logical_and(mask).sum().item<double>(), mask.sum().item<double>()};
}

class Run {
 public:
  Run(const GanConfig& config, const TrainOptions& options)
      : config_(config),
        options_(options),
        out_(options.out),
        device_(torch::kCPU),
        g_(config.model),
        d_(config.model),
        opt_g_(g_->parameters(), torch::optim::AdamOptions(config.train.lr)
                                     .betas({config.train.beta1, config.train.beta2})),
        opt_d_(d_->parameters(), torch::optim::AdamOptions(config.train.lr)
                                     .betas({config.train.beta1, config.train.beta2})) {
    init_weights(*g_, config.train.seed);
    init_weights(*d_, config.train.seed + 1);
    torch::manual_seed(config.train.seed + 2);
  }

  void set_device(const std::string& name) {
    try {
      device_ = torch::Device(name);
    } catch (const c10::Error&) {
      throw core::InputError("--device: '" + name + "' is not a device (cpu or cuda)");
    }
    if (device_.is_cuda() && !torch::cuda::is_available()) {
      throw core::InputError(
          "--device cuda: this LibTorch has no usable CUDA; build against a "
          "CUDA LibTorch release with -DTorch_DIR=... on a machine with a GPU");
    }
    g_->to(device_);
    d_->to(device_);
  }

  // Joins the other ranks (rendezvous); a no-op for one process.
  void set_distributed(const DistributedEnv& env) {
    if (env.active()) comm_ = std::make_unique<Communicator>(env);
  }
  int world_size() const { return comm_ ? comm_->world_size() : 1; }
  int rank() const { return comm_ ? comm_->rank() : 0; }
  bool lead() const { return rank() == 0; }  // the one rank that writes the run directory

  void save_checkpoint(const fs::path& file, const Position& pos) {
    gan::save_checkpoint(file, nets(),
                         {pos, best_score_, world_size(), config_yaml(), history_csv()});
  }
  // Starts this run from the weights of another run's checkpoint with the same model.
  void load_weights(const fs::path& file) {
    gan::load_weights(file, g_, d_, device_, config_.model, options_.source);
  }
  Position load_checkpoint(const fs::path& file) {
    const CheckpointState state =
        gan::load_checkpoint(file, nets(), device_, config_yaml(), world_size());
    best_score_ = state.best_score;
    parse_history(state.history_csv);
    return state.position;
  }
  Networks nets() { return {g_, d_, opt_g_, opt_d_}; }

  TrainReport run() {
    const TrainConfig& t = config_.train;
    const fs::path checkpoint = out_ / "checkpoint.pt";
    const bool exists = fs::exists(checkpoint);
    if (options_.resume && !exists) {
      throw core::InputError(checkpoint.string() + ": nothing to resume (no checkpoint yet)");
    }
    if (!options_.resume && exists) {
      throw core::InputError(out_.string() +
                             ": already holds a training run; pass --resume to continue it or "
                             "choose a new --out");
    }
    if (!options_.init_from.empty()) {
      if (options_.resume) {
        throw core::InputError(
            "--init starts a new run from another run's weights and --resume continues this "
            "run; pass one of them");
      }
      load_weights(options_.init_from);
    }
    const fs::path data(t.data);
    std::vector<TrainingImage> train_files = training_images(data, "train", config_.model);
    if (train_files.empty()) {
      throw core::InputError((data / "train").string() +
                             ": no training images; make a dataset with cganrrt datagen --out " +
                             t.data);
    }
    for (const std::string& extra : t.extra_train) {
      const std::vector<TrainingImage> more = training_images(extra, "train", config_.model);
      if (more.empty()) {
        throw core::InputError(options_.source + ": train.extra_train: " + extra +
                               "/train holds no training images");
      }
      load_pair(more.front(), config_.model, config_.train);  // sized like data's
      train_files.insert(train_files.end(), more.begin(), more.end());
    }
    if (t.max_train_samples > 0 &&
        train_files.size() > static_cast<std::size_t>(t.max_train_samples)) {
      train_files.resize(static_cast<std::size_t>(t.max_train_samples));
    }
    std::vector<TrainingImage> val_files = training_images(data, "val", config_.model);
    if (val_files.size() > static_cast<std::size_t>(t.val_samples)) {
      val_files.resize(static_cast<std::size_t>(t.val_samples));
    }
    if (t.select_by == SelectBy::kConnectivity &&
        (!options_.validation_check || t.val_samples == 0)) {
      throw core::InputError(options_.source +
                             ": train.select_by connectivity needs validation samples and the "
                             "connectivity check (cganrrt train provides it)");
    }
    // Fail on a mis-sized dataset before any training.
    load_pair(train_files.front(), config_.model, config_.train);

    Position pos;
    if (options_.resume) pos = load_checkpoint(checkpoint);
    if (comm_) {
      // Every rank starts from rank 0's weights (fresh, --init or resumed alike).
      comm_->broadcast(parameters_and_buffers(*g_));
      comm_->broadcast(parameters_and_buffers(*d_));
    }
    if (lead()) {
      std::error_code ec;
      fs::create_directories(out_ / "samples", ec);
      if (ec) {
        throw core::InputError(out_.string() +
                               ": cannot create the run directory: " + ec.message());
      }
      // Temporary files of a killed run are never read; remove them.
      core::remove_stale_temporaries(out_.string());
      core::remove_stale_temporaries((out_ / "samples").string());
      core::write_file_atomic((out_ / "config.yaml").string(), config_yaml());
    }

    Loader loader(train_files, config_.model, t);
    const int steps = loader.steps(Loader::shard_size(loader.size(), world_size()));
    TrainReport report;
    if (comm_) {
      report.gradient_bytes_per_step =
          comm_->gradient_bytes(g_->parameters()) + comm_->gradient_bytes(d_->parameters());
    }
    const int total_epochs = t.epochs + t.epochs_decay;
    auto last_save = Clock::now();
    for (; pos.epoch < total_epochs; ++pos.epoch, pos.step = 0) {
      const double lr = t.lr * lr_factor(pos.epoch, t.epochs, t.epochs_decay);
      for (auto* opt : {&opt_g_, &opt_d_}) {
        for (auto& group : opt->param_groups()) {
          static_cast<torch::optim::AdamOptions&>(group.options()).lr(lr);
        }
      }
      const std::vector<std::size_t> order =
          Loader::shard(loader.order(pos.epoch), rank(), world_size());
      g_->train();
      d_->train();
      auto next = std::async(std::launch::async, [&, s = pos.step] {
        return s < steps ? loader.batch(order, pos.epoch, s) : Batch{};
      });
      for (; pos.step < steps; ++pos.step) {
        bool stop = options_.should_stop && options_.should_stop();
        bool save = options_.checkpoint_every_s > 0 && pos.step > 0 &&
                    std::chrono::duration<double>(Clock::now() - last_save).count() >=
                        options_.checkpoint_every_s;
        if (comm_) {
          // Every rank stops (a signal may reach one only) and saves when rank 0's clock says so.
          torch::Tensor flags =
              torch::tensor({stop ? 1.0 : 0.0, save && lead() ? 1.0 : 0.0}, torch::kFloat64);
          comm_->sum(flags);
          stop = flags[0].item<double>() > 0;
          save = flags[1].item<double>() > 0;
        }
        if (stop) {
          next.wait();
          save_position(checkpoint, pos);
          report.epochs = history_;
          report.best_score = best_score_;
          report.weights_hash = weights_hash();
          return report;
        }
        if (save) {
          next.wait();  // the batch being loaded must not race the saved RNG state
          save_position(checkpoint, pos);
          last_save = Clock::now();
        }
        const auto t0 = Clock::now();
        Batch batch = next.get();
        if (pos.step + 1 < steps) {
          next = std::async(std::launch::async,
                            [&, s = pos.step + 1] { return loader.batch(order, pos.epoch, s); });
        }
        const double comm_before = comm_ ? comm_->seconds() : 0.0;
        const double wait_before = comm_ ? comm_->wait_seconds() : 0.0;
        step(batch, pos);
        if (comm_) {
          report.communication_s += comm_->seconds() - comm_before;
          report.waiting_s += comm_->wait_seconds() - wait_before;
        }
        const double step_s = std::chrono::duration<double>(Clock::now() - t0).count();
        pos.seconds += step_s;
        report.training_s += step_s;
        if (options_.on_step) {
          options_.on_step(pos.epoch + 1, pos.step + 1, steps,
                           (pos.step + 1) * static_cast<double>(t.batch_size) / pos.seconds);
        }
      }
      if (comm_) {
        mean_loss_sums(pos);  // the epoch's losses over all ranks' steps
        sync_buffers();
        check_replicas();
      }
      EpochStats e;
      e.epoch = pos.epoch + 1;
      e.loss_d = pos.sum_d / steps;
      e.loss_g_gan = pos.sum_gan / steps;
      e.loss_g_l1 = pos.sum_l1 / steps;
      e.lr = lr;
      e.seconds = pos.seconds;
      e.samples_per_s = static_cast<double>(loader.size()) / pos.seconds;
      validate(val_files, e);  // leaves the running statistics alone: still every rank's alike
      history_.push_back(e);
      if (lead()) core::write_file_atomic((out_ / "losses.csv").string(), history_csv());
      const double score = selection_score(e);
      const bool best = score > best_score_;
      if (best) best_score_ = score;
      // The checkpoint goes last: a run killed before it repeats this epoch (with the same
      // result) and rewrites best.pt and gen.pt, so they never lag behind the checkpoint.
      Position next_pos{pos.epoch + 1, 0, 0, 0, 0, 0};
      if (best && lead()) {
        save_checkpoint(out_ / "best.pt", next_pos);
        export_generator(
            g_, (out_ / "gen.pt").string(),
            TrainingRecord{world_size(), t.batch_size, t.accumulate, t.target, t.focal_slack});
      }
      save_position(checkpoint, next_pos);
      last_save = Clock::now();
      pos.sum_d = pos.sum_gan = pos.sum_l1 = pos.seconds = 0;
    }
    report.epochs = history_;
    report.complete = true;
    report.best_score = best_score_;
    report.weights_hash = weights_hash();
    return report;
  }

 private:
  // The checkpoint of a position within an epoch: written by rank 0, with the loss sums of the
  // epoch so far as every rank's mean, so that each resumed rank carries its share.
  void save_position(const fs::path& file, Position pos) {
    sync_buffers();
    if (comm_) mean_loss_sums(pos);
    if (lead()) save_checkpoint(file, pos);
  }

  // Every rank's loss sums become their mean over the ranks (a collective).
  void mean_loss_sums(Position& pos) {
    torch::Tensor sums = torch::tensor({pos.sum_d, pos.sum_gan, pos.sum_l1}, torch::kFloat64);
    comm_->sum(sums);
    const double w = world_size();
    pos.sum_d = sums[0].item<double>() / w;
    pos.sum_gan = sums[1].item<double>() / w;
    pos.sum_l1 = sums[2].item<double>() / w;
  }

  // BatchNorm's running statistics are no part of any gradient: each rank keeps its own while
  // training and they become rank 0's wherever they count (validation, checkpoints, the replica
  // check). Rank 0's are never overwritten, so the result is that of broadcasting them after
  // every step (DDP's broadcast_buffers), without a message per step.
  void sync_buffers() {
    if (!comm_) return;
    std::vector<torch::Tensor> all = g_->buffers();
    for (const auto& b : d_->buffers()) all.push_back(b);
    comm_->broadcast(all);
  }

  std::uint64_t weights_hash() {
    std::vector<torch::Tensor> all = parameters_and_buffers(*g_);
    for (const auto& t : parameters_and_buffers(*d_)) all.push_back(t);
    return fnv1a(all);
  }

  // Replicas must be bit-identical; a difference is a bug (or a rank on other hardware).
  void check_replicas() {
    const std::uint64_t mine = weights_hash();
    torch::Tensor theirs = torch::tensor({static_cast<std::int64_t>(mine)}, torch::kInt64);
    comm_->broadcast({theirs});
    if (static_cast<std::uint64_t>(theirs.item<std::int64_t>()) != mine) {
      throw core::Error("rank " + std::to_string(rank()) +
                        ": the replicas diverged (weights differ from rank 0's)");
    }
  }

  void step(Batch& batch, Position& pos) {
    const StepLosses l = gan_step(g_, d_, opt_g_, opt_d_, batch.input.to(device_),
                                  batch.target.to(device_), config_.train, comm_.get());

    pos.sum_d += l.d;
    pos.sum_gan += l.g_gan;
    pos.sum_l1 += l.g_l1;
  }

  void validate(const std::vector<TrainingImage>& files, EpochStats& e) {
    if (files.empty()) return;
    torch::NoGradGuard no_grad;
    g_->eval();  // dropout and batch statistics as configured for inference
    // Each rank scores every world-th file; the sums are added up over the ranks.
    std::vector<core::RgbImage> inputs;
    std::vector<core::RgbImage> targets;
    std::vector<torch::Tensor> outputs;
    double heading_hits = 0;
    double heading_pixels = 0;
    for (std::size_t i = static_cast<std::size_t>(rank()); i < files.size();
         i += static_cast<std::size_t>(world_size())) {
      const Pair p = load_pair(files[i], config_.model, config_.train);
      inputs.push_back(to_image(p.input));
      targets.push_back(output_image(inputs.back(), p.target, config_.model, 0.5));
      outputs.push_back(g_->forward(p.input.unsqueeze(0).to(device_)).to(torch::kCPU));
      if (config_.model.heading_output) {
        const auto [hits, pixels] = heading_hits_of(outputs.back()[0], p.target.slice(0, 1));
        heading_hits += hits;
        heading_pixels += pixels;
      }
    }
    if (config_.model.head == HeadKind::kProbability) choose_threshold(inputs, targets, outputs);
    e.threshold = config_.model.head == HeadKind::kProbability ? g_->config().threshold : -1.0;
    double iou = 0.0;
    double dice = 0.0;
    double connected = 0;
    std::vector<core::RgbImage> rows;
    for (std::size_t k = 0; k < inputs.size(); ++k) {
      const core::RgbImage output = output_image(inputs[k], outputs[k], g_->config());
      const RegionScores s = region_scores(green_mask(output), green_mask(targets[k]));
      iou += s.iou;
      dice += s.dice;
      if (options_.validation_check) {
        connected += options_.validation_check(inputs[k], targets[k], output) ? 1 : 0;
      }
      if (static_cast<int>(rows.size()) < config_.train.sample_images) {
        rows.push_back(core::hconcat(core::hconcat(inputs[k], targets[k]), output));
      }
    }
    if (comm_) {
      torch::Tensor sums =
          torch::tensor({iou, dice, connected, heading_hits, heading_pixels}, torch::kFloat64);
      comm_->sum(sums);
      iou = sums[0].item<double>();
      dice = sums[1].item<double>();
      connected = sums[2].item<double>();
      heading_hits = sums[3].item<double>();
      heading_pixels = sums[4].item<double>();
    }
    e.val_iou = iou / static_cast<double>(files.size());
    e.val_dice = dice / static_cast<double>(files.size());
    if (options_.validation_check) {
      e.val_connectivity = connected / static_cast<double>(files.size());
    }
    if (config_.model.heading_output && heading_pixels > 0) {
      e.val_heading_hit = heading_hits / heading_pixels;
    }
    if (!rows.empty() && lead()) {
      const core::RgbImage sheet = core::vstack(rows);
      char name[32];
      std::snprintf(name, sizeof name, "epoch_%03d.png", e.epoch);
      core::save_png((out_ / "samples" / name).string(), sheet);
    }
    g_->train();
  }

  // The probability head's threshold, chosen on the validation samples of every epoch: the one
  // of 0.1, 0.2, ..., 0.9 with the best mean IoU over all ranks' samples. The generator carries
  // it, so the gen.pt exported after this validation has it in its metadata.
  void choose_threshold(const std::vector<core::RgbImage>& inputs,
                        const std::vector<core::RgbImage>& targets,
                        const std::vector<torch::Tensor>& outputs) {
    constexpr int kCandidates = 9;
    torch::Tensor sums = torch::zeros({kCandidates}, torch::kFloat64);
    for (std::size_t k = 0; k < inputs.size(); ++k) {
      const core::Grid<std::uint8_t> truth = green_mask(targets[k]);
      for (int c = 0; c < kCandidates; ++c) {
        const core::RgbImage out =
            output_image(inputs[k], outputs[k], config_.model, 0.1 * (c + 1));
        sums[c] += region_scores(green_mask(out), truth).iou;
      }
    }
    if (comm_) comm_->sum(sums);
    g_->set_threshold(0.1 * static_cast<double>(sums.argmax().item<std::int64_t>() + 1));
  }

  double selection_score(const EpochStats& e) const {
    if (config_.train.select_by == SelectBy::kIou) return e.val_iou;
    return e.val_connectivity + 1e-6 * e.val_iou;  // IoU only breaks ties
  }

  std::string config_yaml() const {
    GanConfig copy = config_;
    return core::ConfigWriter::to_yaml(copy);
  }
  std::string history_csv() const { return loss_history_csv(history_); }
  void parse_history(const std::string& csv) { history_ = parse_loss_history(csv); }

  GanConfig config_;
  TrainOptions options_;
  fs::path out_;
  torch::Device device_;
  UNetGenerator g_;
  Discriminator d_;
  torch::optim::Adam opt_g_;
  torch::optim::Adam opt_d_;
  std::vector<EpochStats> history_;
  double best_score_ = -1.0;
  std::unique_ptr<Communicator> comm_;
};

}  // namespace

namespace {
int resolve_threads(const TrainConfig& t) {
  return t.threads > 0 ? t.threads
                       : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}
}  // namespace

SpeedReport measure_speed(const ModelConfig& model, const TrainConfig& train, int steps) {
  model.validate("benchmark");
  single_threaded_blas();
  SpeedReport report;
  report.threads = resolve_threads(train);
  torch::set_num_threads(report.threads);
  torch::manual_seed(1);
  UNetGenerator g(model);
  Discriminator d(model);
  init_weights(*g, 1);
  init_weights(*d, 2);
  for (const auto& p : g->parameters()) report.generator_parameters += p.numel();
  torch::optim::Adam opt_g(g->parameters(),
                           torch::optim::AdamOptions(train.lr).betas({train.beta1, train.beta2}));
  torch::optim::Adam opt_d(d->parameters(),
                           torch::optim::AdamOptions(train.lr).betas({train.beta1, train.beta2}));
  const int s = model.image_size;
  const torch::Tensor input = torch::rand({train.batch_size, model.in_channels(), s, s}) * 2 - 1;
  const torch::Tensor target =
      model.head == HeadKind::kRgb
          ? torch::rand({train.batch_size, 3, s, s}) * 2 - 1
          : (torch::rand({train.batch_size, model.out_channels(), s, s}) < 0.2).to(torch::kFloat32);
  const auto one_step = [&] { gan_step(g, d, opt_g, opt_d, input, target, train, nullptr); };
  one_step();  // warm-up
  const auto t0 = Clock::now();
  for (int i = 0; i < steps; ++i) one_step();
  report.seconds_per_sample = std::chrono::duration<double>(Clock::now() - t0).count() /
                              (static_cast<double>(steps) * train.batch_size);

  torch::NoGradGuard no_grad;
  g->eval();
  const torch::Tensor one = input.slice(0, 0, 1);
  std::vector<double> ms;
  for (int i = 0; i < 21; ++i) {
    const auto t = Clock::now();
    g->forward(one);
    ms.push_back(1e3 * std::chrono::duration<double>(Clock::now() - t).count());
  }
  report.inference_ms_first = ms.front();
  report.inference_ms_median = core::median({ms.begin() + 1, ms.end()});  // the warm passes
  return report;
}

TrainReport train(const GanConfig& config, const TrainOptions& options) {
  config.model.validate(options.source);
  single_threaded_blas();
  torch::set_num_threads(resolve_threads(config.train));
  Run run(config, options);
  run.set_device(options.device);
  run.set_distributed(options.distributed);
  try {
    return run.run();
  } catch (const c10::Error& e) {
    const std::string what = e.what_without_backtrace();
    throw core::Error("training failed inside LibTorch: " + what.substr(0, what.find('\n')));
  }
}

}  // namespace cganrrt::gan
