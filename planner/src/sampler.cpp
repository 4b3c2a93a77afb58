#include "cganrrt/planner/sampler.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "cganrrt/core/error.hpp"

namespace cganrrt::planner {

AliasTable::AliasTable(const std::vector<double>& weights) {
  double total = 0.0;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    const double w = weights[i];
    if (!(w >= 0.0) || !std::isfinite(w)) {
      throw core::InputError("sampling weight " + std::to_string(i) +
                             " must be finite and non-negative, got " + std::to_string(w));
    }
    total += w;
  }
  if (!(total > 0.0)) throw core::InputError("sampling weights are all zero; nothing to sample");
  const std::size_t n = weights.size();
  probability_.assign(n, 0.0);
  alias_.assign(n, 0);
  std::vector<double> scaled(n);
  std::vector<std::uint32_t> small;
  std::vector<std::uint32_t> large;
  for (std::size_t i = 0; i < n; ++i) {
    scaled[i] = weights[i] * static_cast<double>(n) / total;
    (scaled[i] < 1.0 ? small : large).push_back(static_cast<std::uint32_t>(i));
  }
  while (!small.empty() && !large.empty()) {
    const std::uint32_t s = small.back();
    small.pop_back();
    const std::uint32_t l = large.back();
    probability_[s] = scaled[s];
    alias_[s] = l;
    scaled[l] = (scaled[l] + scaled[s]) - 1.0;
    if (scaled[l] < 1.0) {
      large.pop_back();
      small.push_back(l);
    }
  }
  for (const std::uint32_t i : large) probability_[i] = 1.0;
  for (const std::uint32_t i : small) probability_[i] = 1.0;  // rounding leftovers
}

namespace {
core::Point2 jitter_in_cell(std::uint32_t cell, int width, core::Rng& rng) {
  const auto x = static_cast<double>(cell % static_cast<std::uint32_t>(width));
  const auto y = static_cast<double>(cell / static_cast<std::uint32_t>(width));
  return {x + rng.uniform(), y + rng.uniform()};
}
}  // namespace

UniformSampler::UniformSampler(const core::OccupancyGrid& map) : width_(map.width()) {
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      if (!map.occupied(x, y)) {
        free_cells_.push_back(static_cast<std::uint32_t>(y * map.width() + x));
      }
    }
  }
  if (free_cells_.empty()) throw core::InputError("the map has no free pixel to sample");
}

core::Point2 UniformSampler::sample(const SampleContext&, core::Rng& rng) {
  return jitter_in_cell(free_cells_[rng.below(free_cells_.size())], width_, rng);
}

BoxSampler::BoxSampler(const core::OccupancyGrid& map)
    : width_(map.width()), height_(map.height()) {}

core::Point2 BoxSampler::sample(const SampleContext&, core::Rng& rng) {
  const double x = rng.uniform() * width_;
  return {x, rng.uniform() * height_};
}

bool HeatmapSampler::has_mass(const core::Grid<float>& weights) {
  for (const float w : weights.cells()) {
    if (w > 0.0f && std::isfinite(w)) return true;
  }
  return false;
}

HeatmapSampler::HeatmapSampler(const core::Grid<float>& weights) : width_(weights.width()) {
  std::vector<double> w;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    const float v = weights.cells()[i];
    if (!(v >= 0.0f) || !std::isfinite(v)) {
      throw core::InputError("heatmap weight at pixel " + std::to_string(i) +
                             " must be finite and non-negative, got " + std::to_string(v));
    }
    if (v > 0.0f) {
      cells_.push_back(static_cast<std::uint32_t>(i));
      w.push_back(v);
    }
  }
  if (cells_.empty()) throw core::InputError("the heatmap is all zero; nothing to sample");
  table_ = AliasTable(w);
}

core::Point2 HeatmapSampler::sample(const SampleContext&, core::Rng& rng) {
  return jitter_in_cell(cells_[table_.sample(rng)], width_, rng);
}

MixtureSampler::MixtureSampler(std::vector<Component> components)
    : components_(std::move(components)) {
  double total = 0.0;
  for (const auto& c : components_) {
    CGANRRT_CHECK(c.sampler != nullptr, "mixture component without a sampler");
    CGANRRT_CHECK(c.weight >= 0.0 && std::isfinite(c.weight),
                  "mixture weight must be finite and non-negative, got " << c.weight);
    total += c.weight;
    cumulative_.push_back(total);
  }
  CGANRRT_CHECK(total > 0.0, "mixture weights sum to zero");
  for (double& c : cumulative_) c /= total;
}

core::Point2 MixtureSampler::sample(const SampleContext& ctx, core::Rng& rng) {
  const double u = rng.uniform();
  std::size_t k = 0;
  while (k + 1 < cumulative_.size() && u >= cumulative_[k]) ++k;
  return components_[k].sampler->sample(ctx, rng);
}

InformedSampler::InformedSampler(std::shared_ptr<Sampler> inner, const core::OccupancyGrid& map)
    : inner_(std::move(inner)), map_(map) {
  CGANRRT_CHECK(inner_ != nullptr, "informed sampler without an inner sampler");
}

core::Point2 InformedSampler::sample(const SampleContext& ctx, core::Rng& rng) {
  constexpr int kTries = 16;
  const double c_best = ctx.best_cost;
  const double c_min = core::distance(ctx.start, ctx.goal);
  if (!std::isfinite(c_best) || c_best <= c_min) return inner_->sample(ctx, rng);
  const core::Point2 f1 = ctx.start;
  const core::Point2 f2 = ctx.goal;
  const auto inside = [&](core::Point2 p) {
    return core::distance(p, f1) + core::distance(p, f2) <= c_best;
  };
  for (int i = 0; i < kTries; ++i) {
    const core::Point2 p = inner_->sample(ctx, rng);
    if (inside(p)) return p;
  }
  const double a = c_best / 2;
  const double b = std::sqrt(c_best * c_best - c_min * c_min) / 2;
  const core::Point2 centre = 0.5 * (f1 + f2);
  const double cos_t = (f2.x - f1.x) / c_min;
  const double sin_t = (f2.y - f1.y) / c_min;
  for (int i = 0; i < kTries; ++i) {
    const double r = std::sqrt(rng.uniform());
    const double phi = rng.uniform(0, 6.283185307179586);
    const double ex = a * r * std::cos(phi);
    const double ey = b * r * std::sin(phi);
    const core::Point2 p{centre.x + cos_t * ex - sin_t * ey, centre.y + sin_t * ex + cos_t * ey};
    if (map_.point_free(p) && p.x < map_.width() && p.y < map_.height()) return p;
  }
  return inner_->sample(ctx, rng);
}

HandoverSampler::HandoverSampler(std::shared_ptr<Sampler> first) : first_(std::move(first)) {
  CGANRRT_CHECK(first_ != nullptr, "HandoverSampler needs a first sampler");
}

core::Point2 HandoverSampler::sample(const SampleContext& ctx, core::Rng& rng) {
  Sampler* const next = next_.get();
  if (next == nullptr) return first_->sample(ctx, rng);
  if (handover_iteration_ == 0) handover_iteration_ = std::max<std::size_t>(1, ctx.iteration);
  return next->sample(ctx, rng);
}

GoalBiasSampler::GoalBiasSampler(double share, std::shared_ptr<Sampler> inner)
    : share_(share), inner_(std::move(inner)) {
  CGANRRT_CHECK(share >= 0.0 && share < 1.0, "goal bias must be in [0, 1), got " << share);
}

core::Point2 GoalBiasSampler::sample(const SampleContext& ctx, core::Rng& rng) {
  if (!std::isfinite(ctx.best_cost) && rng.uniform() < share_) return ctx.goal;
  return inner_->sample(ctx, rng);
}

std::shared_ptr<Sampler> make_sampler(const core::OccupancyGrid& map, const Guidance& guidance) {
  std::shared_ptr<Sampler> sampler;
  if (guidance.whole_box) {
    sampler = std::make_shared<BoxSampler>(map);
  } else {
    sampler = std::make_shared<UniformSampler>(map);
  }
  if (guidance.heatmap != nullptr && HeatmapSampler::has_mass(*guidance.heatmap) &&
      guidance.heatmap_share > 0) {
    const double share = guidance.heatmap_share;
    sampler = std::make_shared<MixtureSampler>(std::vector<MixtureSampler::Component>{
        {share, std::make_shared<HeatmapSampler>(*guidance.heatmap)}, {1.0 - share, sampler}});
  }
  if (guidance.informed) sampler = std::make_shared<InformedSampler>(sampler, map);
  if (guidance.goal_bias != 0)  // the constructor checks the range
    sampler = std::make_shared<GoalBiasSampler>(guidance.goal_bias, sampler);
  return sampler;
}

}  // namespace cganrrt::planner
