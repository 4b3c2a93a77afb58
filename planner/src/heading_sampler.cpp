#include "cganrrt/planner/heading_sampler.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cganrrt/core/distances.hpp"
#include "cganrrt/core/error.hpp"
#include "cganrrt/planner/steering.hpp"

namespace cganrrt::planner {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr float kInfF = std::numeric_limits<float>::infinity();

}  // namespace

double UniformHeading::sample(core::Point2 /*at*/, const SampleContext& /*ctx*/, core::Rng& rng) {
  return (2 * rng.uniform() - 1) * kPi;
}

double HandoverHeading::sample(core::Point2 at, const SampleContext& ctx, core::Rng& rng) {
  HeadingSampler* const next = next_.get();
  if (next == nullptr) return first_.sample(at, ctx, rng);
  served_ = true;
  return next->sample(at, ctx, rng);
}

HistogramHeading::HistogramHeading(int width, int height, int bins,
                                   const std::vector<float>& weight, double share)
    : width_(width), height_(height), bins_(bins), weight_(weight), share_(share) {
  CGANRRT_CHECK(bins > 0 && weight.size() == static_cast<std::size_t>(width) * height * bins,
                "HistogramHeading: " << weight.size() << " weights for a " << width << "x" << height
                                     << " map of " << bins << " bins");
  CGANRRT_CHECK(share >= 0 && share <= 1,
                "HistogramHeading: share must be in [0, 1], got " << share);
}

double HistogramHeading::sample(core::Point2 at, const SampleContext& ctx, core::Rng& rng) {
  if (rng.uniform() >= share_) return uniform_.sample(at, ctx, rng);
  const int x = std::clamp(static_cast<int>(at.x), 0, width_ - 1);
  const int y = std::clamp(static_cast<int>(at.y), 0, height_ - 1);
  const float* w = weight_.data() + (static_cast<std::size_t>(y) * width_ + x) * bins_;
  double total = 0;
  for (int k = 0; k < bins_; ++k) total += w[k];
  if (!(total > 0)) return uniform_.sample(at, ctx, rng);
  double pick = rng.uniform() * total;
  int k = 0;
  while (k < bins_ - 1 && pick >= w[k]) pick -= w[k++];
  const double bin = 2 * kPi / bins_;
  return wrap_angle((k + rng.uniform() - 0.5) * bin);
}

FlowHeading::FlowHeading(const core::OccupancyGrid& region, core::Point2 goal,
                         FlowHeadingOptions options)
    : width_(region.width()), height_(region.height()), options_(options) {
  CGANRRT_CHECK(options.share >= 0 && options.share <= 1,
                "FlowHeading: share must be in [0, 1], got " << options.share);
  CGANRRT_CHECK(options.jitter >= 0 && options.jitter <= kPi,
                "FlowHeading: jitter must be in [0, pi], got " << options.jitter);
  distance_ = core::grid_distances(region, static_cast<int>(std::floor(goal.x)),
                                   static_cast<int>(std::floor(goal.y)));
}

std::optional<double> FlowHeading::way(int x, int y) const {
  const auto distance = [this](int px, int py) {
    if (px < 0 || py < 0 || px >= width_ || py >= height_) return kInfF;
    return distance_[static_cast<std::size_t>(py) * width_ + px];
  };
  const float here = distance(x, y);
  if (!std::isfinite(here)) return std::nullopt;
  // One component of the distance's gradient: central where both neighbours reach the goal,
  // one-sided where one does, 0 where neither does (a corridor one pixel wide).
  const auto slope = [here](float before, float after) -> double {
    const bool b = std::isfinite(before);
    const bool a = std::isfinite(after);
    if (b && a) return 0.5 * (static_cast<double>(after) - before);
    if (a) return static_cast<double>(after) - here;
    if (b) return static_cast<double>(here) - before;
    return 0.0;
  };
  const double gx = slope(distance(x - 1, y), distance(x + 1, y));
  const double gy = slope(distance(x, y - 1), distance(x, y + 1));
  if (gx == 0 && gy == 0) return std::nullopt;  // the goal's pixel
  return std::atan2(-gy, -gx);
}

double FlowHeading::sample(core::Point2 at, const SampleContext& ctx, core::Rng& rng) {
  if (rng.uniform() >= options_.share) return uniform_.sample(at, ctx, rng);
  const std::optional<double> w =
      way(static_cast<int>(std::floor(at.x)), static_cast<int>(std::floor(at.y)));
  if (!w) return uniform_.sample(at, ctx, rng);
  return wrap_angle(*w + (2 * rng.uniform() - 1) * options_.jitter);
}

}  // namespace cganrrt::planner
