#include "guidance.hpp"

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <thread>

#include <spdlog/spdlog.h>

#include "cganrrt/core/enum.hpp"
#include "cganrrt/core/error.hpp"
#include "cganrrt/core/render.hpp"
#ifdef CGANRRT_WITH_TORCH
#include "cganrrt/gan/metrics.hpp"
#include "cganrrt/gan/predictor.hpp"
#endif

namespace cganrrt::apps {

bool is_guided(PlannerKind k) {
  return k == PlannerKind::kCganRrt || k == PlannerKind::kCganRrtStar ||
         k == PlannerKind::kCganInformedRrtStar;
}
bool is_informed(PlannerKind k) {
  return k == PlannerKind::kInformedRrtStar || k == PlannerKind::kCganInformedRrtStar;
}
planner::Connection connection_of(PlannerKind k) {
  return k == PlannerKind::kRrt || k == PlannerKind::kCganRrt ? planner::Connection::kRrt
                                                              : planner::Connection::kRrtStar;
}
PlannerKind parse_planner_kind(const std::string& text) {
  if (const auto k = core::parse_enum<PlannerKind>(text)) return *k;
  throw core::InputError("--planner: expected one of " + core::enum_choices<PlannerKind>() +
                         ", got '" + text + "'");
}

core::OccupancyGrid region_map(const core::OccupancyGrid& map, const core::Grid<float>& weight,
                               const planner::Problem& problem, double disc_radius) {
  core::OccupancyGrid region(map.width(), map.height());
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      const core::Point2 c{x + 0.5, y + 0.5};
      const bool disc = core::distance(c, problem.start) <= disc_radius ||
                        core::distance(c, problem.goal) <= disc_radius;
      const bool free = !map.occupied(x, y) && (weight(x, y) > 0 || disc);
      region.set_occupied(x, y, !free);
    }
  }
  region.update_clearance();
  return region;
}

bool connects_in_region(const core::OccupancyGrid& region, const planner::Problem& problem,
                        std::size_t iterations, std::uint64_t seed) {
  planner::PlannerConfig config;
  config.connection = planner::Connection::kRrt;
  planner::TreePlanner rrt(region, config);
  planner::UniformSampler uniform(region);
  core::Rng rng(seed);
  return rrt.solve(problem, uniform, rng,
                   planner::first_solution() | planner::iterations(iterations))
             .status == planner::PlanStatus::kSolved;
}

std::optional<planner::Problem> problem_from_image(const core::RgbImage& input) {
  double sx = 0, sy = 0, gx = 0, gy = 0;
  int ns = 0, ng = 0;
  for (int y = 0; y < input.height; ++y) {
    for (int x = 0; x < input.width; ++x) {
      const core::Rgb c = input.at(x, y);
      if (c == core::colors::kStart) {
        sx += x + 0.5;
        sy += y + 0.5;
        ++ns;
      } else if (c == core::colors::kGoal) {
        gx += x + 0.5;
        gy += y + 0.5;
        ++ng;
      }
    }
  }
  if (ns == 0 || ng == 0) return std::nullopt;
  return planner::Problem{{sx / ns, sy / ns}, {gx / ng, gy / ng}};
}

void add_inference_time(planner::PlanResult& result, double inference_s) {
  result.time_s += inference_s;
  if (result.first_solution) result.first_solution->time_s += inference_s;
  for (auto& m : result.improvements) m.time_s += inference_s;
}

namespace {
void set_inference_threads(int n);
bool usable(const Prediction& p) {
  if (planner::HeatmapSampler::has_mass(p.weight)) return true;
  spdlog::warn("the predicted region is empty; sampling uniformly");
  return false;
}
}  // namespace

InferenceThread::InferenceThread(RegionPredictor& predictor) : thread_([this] { loop(); }) {
  submit([&predictor] {
    set_inference_threads(1);
    predictor.warm_up();
  }).get();
}

InferenceThread::~InferenceThread() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_one();
  thread_.join();
}

std::future<void> InferenceThread::submit(std::function<void()> job) {
  std::packaged_task<void()> task(std::move(job));
  std::future<void> done = task.get_future();
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    jobs_.push_back(std::move(task));
  }
  wake_.notify_one();
  return done;
}

void InferenceThread::loop() {
  for (;;) {
    std::packaged_task<void()> task;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return stop_ || !jobs_.empty(); });
      if (jobs_.empty()) return;
      task = std::move(jobs_.front());
      jobs_.pop_front();
    }
    task();
  }
}

GuidedRun plan_guided(planner::TreePlanner& tree_planner, const planner::Problem& problem,
                      const core::OccupancyGrid& map, planner::Guidance guidance,
                      const std::function<Prediction()>& predict, InferenceMode mode,
                      InferenceThread* background, const planner::Termination& stop,
                      double time_limit, core::Rng& rng) {
  GuidedRun run;
  guidance.heatmap = nullptr;
  if (!predict || mode == InferenceMode::kBefore) {
    if (predict) {
      run.prediction = predict();
      if (usable(*run.prediction)) guidance.heatmap = &run.prediction->weight;
      run.guided_from_iteration = guidance.heatmap ? 1 : 0;
    }
    const double inference_s = run.prediction ? run.prediction->inference_s : 0.0;
    const auto sampler = planner::make_sampler(map, guidance);
    run.result = tree_planner.solve(
        problem, *sampler, rng, stop | planner::seconds(std::max(1e-3, time_limit - inference_s)));
    add_inference_time(run.result, inference_s);
    return run;
  }
  CGANRRT_CHECK(background != nullptr, "overlapped inference needs an inference thread");
  // The planner starts on the unguided sampler while the inference thread predicts and hands the
  // guided one over. The time from queuing the job to the planner's start is added to the run.
  const auto t0 = std::chrono::steady_clock::now();
  planner::HandoverSampler sampler(planner::make_sampler(map, guidance));
  std::future<void> done = background->submit([&] {
    run.prediction = predict();
    if (usable(*run.prediction)) {
      planner::Guidance g = guidance;
      g.heatmap = &run.prediction->weight;
      sampler.hand_over(planner::make_sampler(map, g));
    }
  });
  const double head_start =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  try {
    run.result = tree_planner.solve(
        problem, sampler, rng, stop | planner::seconds(std::max(1e-3, time_limit - head_start)));
  } catch (...) {
    done.wait();
    throw;
  }
  done.get();  // the prediction (or what it threw)
  add_inference_time(run.result, head_start);
  run.guided_from_iteration = sampler.handover_iteration();
  return run;
}

std::string default_model_path() {
  if (const char* env = std::getenv("CGANRRT_MODEL"); env != nullptr && *env != 0) return env;
  return CGANRRT_DEFAULT_MODEL;
}

#ifdef CGANRRT_WITH_TORCH
namespace {
void set_inference_threads(int n) { gan::Predictor::set_threads(n); }
}  // namespace

struct RegionPredictor::Impl {
  gan::Predictor predictor;
};

RegionPredictor::RegionPredictor(const std::string& model, const std::string& device, bool dropout,
                                 bool batch_stats)
    : path_(model.empty() ? default_model_path() : model) {
  impl_ = new Impl{gan::Predictor::load(path_, device)};
  impl_->predictor.set_inference_modes(dropout, batch_stats);
}
RegionPredictor::~RegionPredictor() { delete impl_; }
void RegionPredictor::seed(std::uint64_t seed) { gan::Predictor::seed(seed); }
void RegionPredictor::warm_up() { impl_->predictor.warm_up(); }
void RegionPredictor::set_samples(int k) {
  CGANRRT_CHECK(k >= 1, "samples must be at least 1, got " << k);
  samples_ = k;
}
void RegionPredictor::set_mirrored_samples(bool on) { mirrored_ = on; }
void RegionPredictor::set_region_grow(int px) {
  CGANRRT_CHECK(px >= 0, "region growth must be non-negative, got " << px);
  grow_px_ = px;
}

Prediction RegionPredictor::predict(const core::OccupancyGrid& map,
                                    const planner::Problem& problem) {
  const auto t0 = std::chrono::steady_clock::now();
  const int size = impl_->predictor.config().image_size;
  if (map.width() != size || map.height() != size) {
    throw core::InputError(path_ + ": the model takes " + std::to_string(size) + "x" +
                           std::to_string(size) + " maps, this map is " +
                           std::to_string(map.width()) + "x" + std::to_string(map.height()));
  }
  // The same input the datasets carry: the map with 5 px start and goal discs.
  core::RgbImage input = core::render_map(map);
  core::draw_problem(input, problem.start, problem.goal, 5.0);
  Prediction p = predict_image(input, map);
  p.inference_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return p;
}

core::RgbImage RegionPredictor::predict_mirrored(const core::RgbImage& input, int symmetry) {
  // Bit 0: left-right, bit 1: upside down, bit 2: about the diagonal. The input goes through the
  // mirrors, then the transpose; the output back through them in the reverse order.
  const bool x = (symmetry & 1) != 0;
  const bool y = (symmetry & 2) != 0;
  const bool t = (symmetry & 4) != 0;
  core::RgbImage in = core::mirrored(input, x, y);
  if (t) in = core::transposed(in);
  core::RgbImage out = impl_->predictor.predict(in);
  if (t) out = core::transposed(out);
  return core::mirrored(out, x, y);
}

Prediction RegionPredictor::predict_image(const core::RgbImage& input,
                                          const core::OccupancyGrid& map) {
  const auto t0 = std::chrono::steady_clock::now();
  Prediction p;
  p.output = impl_->predictor.predict(input);
  p.weight = gan::region_weights(p.output, map, grow_px_);
  for (int k = 1; k < samples_; ++k) {
    const core::RgbImage more =
        mirrored_ ? predict_mirrored(input, k % 8) : impl_->predictor.predict(input);
    const core::Grid<float> w = gan::region_weights(more, map, grow_px_);
    for (int y = 0; y < map.height(); ++y) {
      for (int x = 0; x < map.width(); ++x) {
        p.weight(x, y) += w(x, y);
        if (gan::is_green(more.at(x, y)) && !gan::is_green(p.output.at(x, y))) {
          p.output.set(x, y, core::colors::kPath);
        }
      }
    }
  }
  if (samples_ > 1) {
    for (float& v : p.weight.cells()) v /= static_cast<float>(samples_);
  }
  p.inference_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return p;
}
#else
namespace {
void set_inference_threads(int) {}
}  // namespace
struct RegionPredictor::Impl {};
RegionPredictor::RegionPredictor(const std::string&, const std::string&, bool, bool) {
  throw core::InputError(
      "this cganrrt was built without LibTorch (-DCGANRRT_WITH_TORCH=OFF); the cgan planners need "
      "it");
}
RegionPredictor::~RegionPredictor() = default;
void RegionPredictor::seed(std::uint64_t) {}
void RegionPredictor::set_samples(int) {}
void RegionPredictor::set_mirrored_samples(bool) {}
void RegionPredictor::set_region_grow(int) {}
void RegionPredictor::warm_up() {}
Prediction RegionPredictor::predict(const core::OccupancyGrid&, const planner::Problem&) {
  return {};
}
Prediction RegionPredictor::predict_image(const core::RgbImage&, const core::OccupancyGrid&) {
  return {};
}
#endif

}  // namespace cganrrt::apps
