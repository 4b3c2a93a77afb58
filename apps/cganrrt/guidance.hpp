#pragma once

#include <array>
#include <condition_variable>
#include <deque>
#include <functional>
#include <future>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <utility>

#include "cganrrt/core/grid.hpp"
#include "cganrrt/core/image.hpp"
#include "cganrrt/core/occupancy.hpp"
#include "cganrrt/planner/sampler.hpp"
#include "cganrrt/planner/termination.hpp"
#include "cganrrt/planner/tree_planner.hpp"

namespace cganrrt::apps {

// The planners the command line offers: a connection strategy and a sampler stack.
enum class PlannerKind {
  kRrt,
  kRrtStar,
  kInformedRrtStar,
  kCganRrt,
  kCganRrtStar,
  kCganInformedRrtStar
};
constexpr std::array<std::pair<PlannerKind, std::string_view>, 6> enum_names(PlannerKind) {
  return {{{PlannerKind::kRrt, "rrt"},
           {PlannerKind::kRrtStar, "rrtstar"},
           {PlannerKind::kInformedRrtStar, "informed-rrtstar"},
           {PlannerKind::kCganRrt, "cgan-rrt"},
           {PlannerKind::kCganRrtStar, "cgan-rrtstar"},
           {PlannerKind::kCganInformedRrtStar, "cgan-informed-rrtstar"}}};
}
bool is_guided(PlannerKind kind);
bool is_informed(PlannerKind kind);
planner::Connection connection_of(PlannerKind kind);
PlannerKind parse_planner_kind(const std::string& text);

// A generator's prediction for one problem.
struct Prediction {
  core::RgbImage output;     // the generator's image
  core::Grid<float> weight;  // sampling weight: green pixels on free space
  double inference_s = 0.0;  // rendering the input, the forward pass and the colour filter
};

// Loads a gen.pt once and predicts regions. Torch stays behind it; without LibTorch the
// constructor throws a clear error.
class RegionPredictor {
 public:
  // `model` empty: the bundled default model (or $CGANRRT_MODEL).
  RegionPredictor(const std::string& model, const std::string& device, bool dropout,
                  bool batch_stats);
  ~RegionPredictor();
  RegionPredictor(const RegionPredictor&) = delete;
  RegionPredictor& operator=(const RegionPredictor&) = delete;
  Prediction predict(const core::OccupancyGrid& map, const planner::Problem& problem);
  // From a ready input image (e.g. a dataset's input half).
  Prediction predict_image(const core::RgbImage& input, const core::OccupancyGrid& map);
  const std::string& path() const { return path_; }
  // Seeds the generator's dropout noise.
  void seed(std::uint64_t seed);
  // Runs the generator `k` times per prediction (independent dropout noise) and merges them: the
  // weight is the share of samples that drew a pixel green, and the output image shows the union
  // of their green regions. k = 1 is the paper's single prediction.
  void set_samples(int k);
  // With k > 1: sample i runs on the input taken through the (i mod 8)-th symmetry of the square
  // (none, left-right, upside down, both, then the same four followed by a transpose), and its
  // output is taken back before merging (test-time augmentation: the maps have no preferred
  // orientation, so the mirrored predictions err in different places).
  void set_mirrored_samples(bool on);
  // Grows each predicted region by `px` pixels through free space (gan::grow_region) before it
  // becomes the sampling weight; 0 (the default) is the paper's region. The output image is not
  // changed, so IoU and Dice still score the generator itself.
  void set_region_grow(int px);
  // A prediction on a blank input (see gan::Predictor::warm_up), on the calling thread.
  void warm_up();

 private:
  struct Impl;
  // The generator's output for `input` under symmetry `symmetry` (0-7), taken back.
  core::RgbImage predict_mirrored(const core::RgbImage& input, int symmetry);
  int samples_ = 1;
  int grow_px_ = 0;
  bool mirrored_ = false;
  std::string path_;
  Impl* impl_ = nullptr;
};

// The predicted region as a map: free where the generator drew green on real free space, plus the
// start and goal discs (always inside); everything else is an obstacle.
core::OccupancyGrid region_map(const core::OccupancyGrid& map, const core::Grid<float>& weight,
                               const planner::Problem& problem, double disc_radius);
// The paper's connectivity test: our RRT (step 6) restricted to `region` connects start and goal
// within `iterations`.
bool connects_in_region(const core::OccupancyGrid& region, const planner::Problem& problem,
                        std::size_t iterations, std::uint64_t seed);
// Start and goal read back from an input image: the centroids of its red and blue discs.
std::optional<planner::Problem> problem_from_image(const core::RgbImage& input);

// The uniform part of every sampler: over the free space (the default), or over the map's whole
// box, obstacles included, as OMPL samples (a draw in an obstacle still steers the tree toward it).
enum class UniformKind { kFree, kBox };
constexpr std::array<std::pair<UniformKind, std::string_view>, 2> enum_names(UniformKind) {
  return {{{UniformKind::kFree, "free"}, {UniformKind::kBox, "box"}}};
}

// How a guided run spends its prediction time.
enum class InferenceMode {
  kBefore,   // predict, then plan (the paper): the run's times include the inference time
  kOverlap,  // predict on a worker thread (one LibTorch thread) while the planner starts with
             // unguided samples; guided samples from the moment the prediction is ready. Faster
             // wall time on two or more cores; not repeatable run to run (the switch moment
             // depends on timing).
};
constexpr std::array<std::pair<InferenceMode, std::string_view>, 2> enum_names(InferenceMode) {
  return {{{InferenceMode::kBefore, "before"}, {InferenceMode::kOverlap, "overlap"}}};
}

// One long-lived thread for predictions that overlap planning, on one LibTorch thread so that
// the planner keeps the other core. LibTorch sets itself up per thread (a fresh thread's first
// prediction costs ~100 ms), so the thread is made and warmed up once, in the constructor.
class InferenceThread {
 public:
  explicit InferenceThread(RegionPredictor& predictor);
  ~InferenceThread();  // runs the queued jobs, then joins
  InferenceThread(const InferenceThread&) = delete;
  InferenceThread& operator=(const InferenceThread&) = delete;
  // The future rethrows what the job threw.
  std::future<void> submit(std::function<void()> job);

 private:
  void loop();
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::packaged_task<void()>> jobs_;
  bool stop_ = false;
  std::thread thread_;
};

struct GuidedRun {
  planner::PlanResult result;  // times include whatever the planner waited for
  std::optional<Prediction> prediction;
  std::size_t guided_from_iteration = 0;  // first iteration with guided samples; 0 = none
};

// One planning run: unguided when `predict` is empty, else guided by its prediction (a weight
// without mass falls back to uniform sampling, with a warning). kOverlap runs `predict` on
// `background` (required then). `stop` is the termination without a time budget; `time_limit`
// (seconds) bounds the whole run, inference included.
GuidedRun plan_guided(planner::TreePlanner& planner, const planner::Problem& problem,
                      const core::OccupancyGrid& map, planner::Guidance guidance,
                      const std::function<Prediction()>& predict, InferenceMode mode,
                      InferenceThread* background, const planner::Termination& stop,
                      double time_limit, core::Rng& rng);

// Adds the inference time to a run's times (total, first solution, improvements): a user of a
// guided planner waits for both.
void add_inference_time(planner::PlanResult& result, double inference_s);

// The model used when --model is not given.
std::string default_model_path();

}  // namespace cganrrt::apps
