#pragma once

// Where a car's heading comes from when the tree planner draws a sample: uniformly, from a
// region's heading histogram, along a region's way to the goal, or handed over mid-run.
#include <memory>
#include <optional>
#include <vector>

#include "cganrrt/core/geometry.hpp"
#include "cganrrt/core/occupancy.hpp"
#include "cganrrt/core/rng.hpp"
#include "cganrrt/planner/sampler.hpp"

namespace cganrrt::planner {

// Where a car's heading comes from when a sample is drawn at point `at`.
class HeadingSampler {
 public:
  virtual ~HeadingSampler() = default;
  virtual double sample(core::Point2 at, const SampleContext& ctx, core::Rng& rng) = 0;
};

// Any heading, uniformly.
class UniformHeading final : public HeadingSampler {
 public:
  double sample(core::Point2 at, const SampleContext& ctx, core::Rng& rng) override;
};

// Headings from a per-pixel histogram (a heading-aware corridor) with probability `share`, and
// uniformly otherwise or where the pixel has none: a bad histogram cannot make the planner
// incomplete. A drawn bin is jittered uniformly within itself.
class HistogramHeading final : public HeadingSampler {
 public:
  // `weight`: per pixel of a width x height map, `bins` weights (bin k centred on k 2 pi / bins);
  // not owned, must outlive this.
  HistogramHeading(int width, int height, int bins, const std::vector<float>& weight, double share);
  double sample(core::Point2 at, const SampleContext& ctx, core::Rng& rng) override;

 private:
  int width_;
  int height_;
  int bins_;
  const std::vector<float>& weight_;
  double share_;
  UniformHeading uniform_;
};

// How FlowHeading draws: with probability `share` the way to the goal at the sample's pixel,
// turned by a uniform jitter of at most `jitter` radians; any heading otherwise. A Reeds-Shepp
// car still reverses where its curve to the sample does.
struct FlowHeadingOptions {
  double share = 0.5;
  double jitter = 0.5;  // radians, about 29 degrees
};

// Headings along a region's way to the goal, for a region that has no heading histogram of its
// own (a generator's, the 2-D corridor's). The way at a pixel is down the gradient of the grid
// distance to the goal through the region's free pixels (core::grid_distances; finite
// differences): the direction a shortest path inside the region leaves the pixel in, to the
// 22.5 degrees of an 8-connected grid. Where the pixel cannot reach the goal through the region,
// or is the goal's own, any heading: like HistogramHeading, a bad region cannot make the planner
// incomplete.
class FlowHeading final : public HeadingSampler {
 public:
  FlowHeading(const core::OccupancyGrid& region, core::Point2 goal, FlowHeadingOptions options);
  double sample(core::Point2 at, const SampleContext& ctx, core::Rng& rng) override;
  // The way to the goal at pixel (x, y) in radians, or nullopt where there is none.
  std::optional<double> way(int x, int y) const;

 private:
  int width_;
  int height_;
  std::vector<float> distance_;  // to the goal, +inf where unreachable
  FlowHeadingOptions options_;
  UniformHeading uniform_;
};

// Uniform headings until another thread hands over a heading sampler (a region's, made while
// the planner already runs), then that one's. The handover is thread-safe and happens at most
// once; the owner joins the handing thread before destroying it.
class HandoverHeading final : public HeadingSampler {
 public:
  // Callable from any thread, once.
  void hand_over(std::shared_ptr<HeadingSampler> next) {
    next_.hand_over(std::move(next), "a heading sampler");
  }
  double sample(core::Point2 at, const SampleContext& ctx, core::Rng& rng) override;
  // Whether a draw came from the handed-over sampler.
  bool served() const { return served_; }

 private:
  UniformHeading first_;
  Handover<HeadingSampler> next_;
  bool served_ = false;
};

}  // namespace cganrrt::planner
