#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "cganrrt/core/error.hpp"
#include "cganrrt/core/geometry.hpp"
#include "cganrrt/core/grid.hpp"
#include "cganrrt/core/occupancy.hpp"
#include "cganrrt/core/rng.hpp"

namespace cganrrt::planner {

// What a sampler may look at when it draws the next point.
struct SampleContext {
  core::Point2 start;
  core::Point2 goal;
  std::size_t iteration = 0;
  double best_cost = 0.0;  // +inf before the first solution
};

// Where the planner looks next. Guidance (a learned heatmap, a ground-truth mask, a test fixture)
// is just another sampler; the caller owns the seeded RNG, so the same seed gives the same tree.
class Sampler {
 public:
  virtual ~Sampler() = default;
  virtual core::Point2 sample(const SampleContext& ctx, core::Rng& rng) = 0;
};

// Picks index i with probability w[i] / sum(w) in O(1) (Vose's alias method).
class AliasTable {
 public:
  AliasTable() = default;
  // Throws core::InputError if a weight is negative or not finite, or if all are zero.
  explicit AliasTable(const std::vector<double>& weights);
  std::size_t size() const { return probability_.size(); }
  std::size_t sample(core::Rng& rng) const {
    const std::size_t i = rng.below(probability_.size());
    return rng.uniform() < probability_[i] ? i : alias_[i];
  }

 private:
  std::vector<double> probability_;
  std::vector<std::uint32_t> alias_;
};

// Uniform over the free space: a uniformly chosen free pixel, then a uniform point inside it.
class UniformSampler final : public Sampler {
 public:
  // Throws core::InputError if the map has no free pixel.
  explicit UniformSampler(const core::OccupancyGrid& map);
  core::Point2 sample(const SampleContext& ctx, core::Rng& rng) override;

 private:
  int width_ = 0;
  std::vector<std::uint32_t> free_cells_;
};

// Uniform over the map's whole box [0, W) x [0, H), obstacles included, as OMPL's planners sample:
// a draw inside an obstacle still extends the tree toward it (the steered point may be free).
class BoxSampler final : public Sampler {
 public:
  explicit BoxSampler(const core::OccupancyGrid& map);
  core::Point2 sample(const SampleContext& ctx, core::Rng& rng) override;

 private:
  double width_;
  double height_;
};

// Pixels drawn in proportion to a weight map (any non-negative weights, e.g. a GAN's predicted
// path region or a ground-truth mask), then a uniform point inside the pixel.
class HeatmapSampler final : public Sampler {
 public:
  // Throws core::InputError if the weights are negative, not finite, or all zero.
  explicit HeatmapSampler(const core::Grid<float>& weights);
  // True when the weights have positive total mass (the sampler can be built).
  static bool has_mass(const core::Grid<float>& weights);
  core::Point2 sample(const SampleContext& ctx, core::Rng& rng) override;

 private:
  int width_ = 0;
  std::vector<std::uint32_t> cells_;
  AliasTable table_;
};

// Draws from component k with probability weight_k / sum(weights). Keeping a uniform component
// means a bad prediction cannot make the planner incomplete.
class MixtureSampler final : public Sampler {
 public:
  struct Component {
    double weight;
    std::shared_ptr<Sampler> sampler;
  };
  explicit MixtureSampler(std::vector<Component> components);
  core::Point2 sample(const SampleContext& ctx, core::Rng& rng) override;

 private:
  std::vector<Component> components_;
  std::vector<double> cumulative_;
};

// The classic goal bias: until the first solution, the goal point itself with probability `share`
// (OMPL's RRT* uses 0.05), otherwise a draw of `inner`. Once a solution exists every draw is
// `inner`'s, as in OMPL: the goal is then a tree node, so drawing it again adds nothing.
class GoalBiasSampler final : public Sampler {
 public:
  // Throws core::Error unless 0 <= share < 1.
  GoalBiasSampler(double share, std::shared_ptr<Sampler> inner);
  core::Point2 sample(const SampleContext& ctx, core::Rng& rng) override;

 private:
  double share_;
  std::shared_ptr<Sampler> inner_;
};

// Informed sampling (Gammell et al. 2014) as a wrapper: before the first solution it draws from
// `inner`; afterwards only points that could still shorten the path, inside the ellipse with foci
// start and goal and major axis the best cost: draws of `inner` are kept when inside, and after a
// few misses a point is drawn uniformly in the ellipse and kept when free.
class InformedSampler final : public Sampler {
 public:
  InformedSampler(std::shared_ptr<Sampler> inner, const core::OccupancyGrid& map);
  core::Point2 sample(const SampleContext& ctx, core::Rng& rng) override;

 private:
  std::shared_ptr<Sampler> inner_;
  const core::OccupancyGrid& map_;
};

// A `T` another thread hands over once (guidance made while the planner already runs), kept
// alive here: readers see it or nothing. The owner joins the handing thread before destroying it.
template <class T>
class Handover {
 public:
  // Callable from any thread, once; `what` names a T in the error for a null one.
  void hand_over(std::shared_ptr<T> next, const char* what) {
    CGANRRT_CHECK(next != nullptr, "hand_over needs " << what);
    CGANRRT_CHECK(ready_.load(std::memory_order_relaxed) == nullptr, "hand_over happens once");
    next_ = std::move(next);
    ready_.store(next_.get(), std::memory_order_release);
  }
  // The handed-over T; null before the handover.
  T* get() const { return ready_.load(std::memory_order_acquire); }

 private:
  std::shared_ptr<T> next_;
  std::atomic<T*> ready_{nullptr};
};

// Draws from `first` until another thread hands over a sampler, then from that one: planning can
// start while its guidance (a generator's prediction) is still being computed. The handover is
// thread-safe and happens at most once; the owner joins the handing thread before destroying it.
class HandoverSampler final : public Sampler {
 public:
  explicit HandoverSampler(std::shared_ptr<Sampler> first);
  // Callable from any thread, once.
  void hand_over(std::shared_ptr<Sampler> next) { next_.hand_over(std::move(next), "a sampler"); }
  core::Point2 sample(const SampleContext& ctx, core::Rng& rng) override;
  // The iteration of the first draw from the handed-over sampler; 0 while there was none.
  std::size_t handover_iteration() const { return handover_iteration_; }

 private:
  std::shared_ptr<Sampler> first_;
  Handover<Sampler> next_;
  std::size_t handover_iteration_ = 0;
};

// What a planner samples from: uniform over the free space, optionally mixed with a heatmap
// (the share of draws it gets), optionally informed, optionally goal-biased (the share of draws
// that are the goal itself until the first solution; 0 in the paper).
struct Guidance {
  const core::Grid<float>* heatmap = nullptr;  // no guidance when null or without mass
  double heatmap_share = 0.5;
  bool informed = false;
  double goal_bias = 0.0;
  bool whole_box = false;  // the uniform part: BoxSampler instead of the free space
};
std::shared_ptr<Sampler> make_sampler(const core::OccupancyGrid& map, const Guidance& guidance);

}  // namespace cganrrt::planner
