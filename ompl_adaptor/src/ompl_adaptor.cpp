#include "cganrrt/ompl_adaptor/ompl_adaptor.hpp"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "cganrrt/core/rng.hpp"
#include "cganrrt/planner/sampler.hpp"
#include "cganrrt/planner/tree_planner.hpp"

namespace cganrrt::ompl_adaptor {

namespace {

class ExactMotionValidator final : public ob::MotionValidator {
 public:
  ExactMotionValidator(const ob::SpaceInformationPtr& si, const core::OccupancyGrid& map)
      : ob::MotionValidator(si), map_(map) {}
  bool checkMotion(const ob::State* a, const ob::State* b) const override {
    const bool free = map_.segment_free(to_point(a), to_point(b));
    if (free)
      ++valid_;
    else
      ++invalid_;
    return free;
  }
  // The exact check knows no last valid point along the motion: it reports the motion's start.
  bool checkMotion(const ob::State* a, const ob::State* b,
                   std::pair<ob::State*, double>& last_valid) const override {
    if (checkMotion(a, b)) return true;
    if (last_valid.first != nullptr) si_->copyState(last_valid.first, a);
    last_valid.second = 0.0;
    return false;
  }

 private:
  const core::OccupancyGrid& map_;
};

}  // namespace

void set_point(ob::State* state, core::Point2 p) {
  auto* v = state->as<ob::RealVectorStateSpace::StateType>();
  v->values[0] = p.x;
  v->values[1] = p.y;
}

namespace {
// A region draw as a state of `space`: the point, and on an SE(2) space (a car's: OMPL's Dubins
// and Reeds-Shepp spaces are SE(2) spaces) the region's heading there.
void place(const ob::StateSpace* space, ob::State* state, RegionDraw& region) {
  const core::Point2 p = region.draw();
  if (dynamic_cast<const ob::SE2StateSpace*>(space) != nullptr) {
    auto* se2 = state->as<ob::SE2StateSpace::StateType>();
    se2->setXY(p.x, p.y);
    se2->setYaw(region.heading(p));
    return;
  }
  set_point(state, p);
}
}  // namespace

core::Point2 to_point(const ob::State* state) {
  const auto* v = state->as<ob::RealVectorStateSpace::StateType>();
  return {v->values[0], v->values[1]};
}

ob::SpaceInformationPtr make_space_information(const core::OccupancyGrid& map,
                                               double discrete_step_px) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, 0.0);
  bounds.setHigh(0, map.width());
  bounds.setLow(1, 0.0);
  bounds.setHigh(1, map.height());
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([&map](const ob::State* s) { return map.point_free(to_point(s)); });
  if (discrete_step_px > 0) {
    si->setStateValidityCheckingResolution(discrete_step_px / space->getMaximumExtent());
  } else {
    si->setMotionValidator(std::make_shared<ExactMotionValidator>(si, map));
  }
  si->setup();
  return si;
}

struct RegionDraw::Impl {
  planner::HeatmapSampler sampler;
  core::Rng rng;
  std::shared_ptr<planner::HeadingSampler> headings;  // uniform when null
};

RegionDraw::RegionDraw(const core::Grid<float>& weight,
                       std::shared_ptr<planner::HeadingSampler> headings) {
  // Seeded from OMPL's seed sequence: repeatable after ompl::RNG::setSeed.
  ::ompl::RNG seeder;
  const auto seed =
      static_cast<std::uint64_t>(seeder.uniformInt(0, std::numeric_limits<int>::max()));
  impl_ = std::make_shared<Impl>(
      Impl{planner::HeatmapSampler(weight), core::Rng(seed), std::move(headings)});
}

core::Point2 RegionDraw::draw() {
  return impl_->sampler.sample(planner::SampleContext{}, impl_->rng);
}

double RegionDraw::heading(core::Point2 at) {
  if (impl_->headings == nullptr) {
    planner::UniformHeading uniform;
    return uniform.sample(at, planner::SampleContext{}, impl_->rng);
  }
  return impl_->headings->sample(at, planner::SampleContext{}, impl_->rng);
}

RegionStateSampler::RegionStateSampler(const ob::StateSpace* space, ob::StateSamplerPtr base,
                                       RegionDraw region, double share)
    : ob::StateSampler(space), base_(std::move(base)), region_(std::move(region)), share_(share) {}

void RegionStateSampler::sampleUniform(ob::State* state) {
  if (rng_.uniform01() < share_) {
    place(space_, state, region_);
  } else {
    base_->sampleUniform(state);
  }
}
void RegionStateSampler::sampleUniformNear(ob::State* state, const ob::State* near,
                                           double distance) {
  base_->sampleUniformNear(state, near, distance);
}
void RegionStateSampler::sampleGaussian(ob::State* state, const ob::State* mean, double std_dev) {
  base_->sampleGaussian(state, mean, std_dev);
}

ob::StateSamplerAllocator region_sampler_allocator(
    const core::Grid<float>& weight, double share,
    std::shared_ptr<planner::HeadingSampler> headings) {
  return [weight, share, headings](const ob::StateSpace* space) -> ob::StateSamplerPtr {
    return std::make_shared<RegionStateSampler>(space, space->allocDefaultStateSampler(),
                                                RegionDraw(weight, headings), share);
  };
}

RegionInformedSampler::RegionInformedSampler(const ob::ProblemDefinitionPtr& pdef,
                                             unsigned int max_calls, ob::InformedSamplerPtr base,
                                             RegionDraw region, double share)
    : ob::InformedSampler(pdef, max_calls),
      base_(std::move(base)),
      region_(std::move(region)),
      share_(share) {}

bool RegionInformedSampler::sampleUniform(ob::State* state, const ob::Cost& max_cost) {
  if (draw_in_region(state, nullptr, max_cost)) return true;
  return base_->sampleUniform(state, max_cost);
}

bool RegionInformedSampler::sampleUniform(ob::State* state, const ob::Cost& min_cost,
                                          const ob::Cost& max_cost) {
  if (draw_in_region(state, &min_cost, max_cost)) return true;
  return base_->sampleUniform(state, min_cost, max_cost);
}

bool RegionInformedSampler::draw_in_region(ob::State* state, const ob::Cost* min_cost,
                                           const ob::Cost& max_cost) {
  if (!(rng_.uniform01() < share_)) return false;
  const bool bounded = opt_->isFinite(max_cost);
  for (unsigned i = 0; i < std::max(1u, numIters_); ++i) {
    place(space_.get(), state, region_);
    if (!bounded) return true;
    const ob::Cost h = heuristicSolnCost(state);
    if (opt_->isCostBetterThan(h, max_cost) &&
        (min_cost == nullptr || !opt_->isCostBetterThan(h, *min_cost))) {
      return true;
    }
  }
  return false;
}

RegionObjective::RegionObjective(const ob::SpaceInformationPtr& si, const core::Grid<float>& weight,
                                 double share, std::shared_ptr<planner::HeadingSampler> headings)
    : ob::PathLengthOptimizationObjective(si),
      region_(weight, std::move(headings)),
      share_(share) {}

ob::InformedSamplerPtr RegionObjective::allocInformedStateSampler(
    const ob::ProblemDefinitionPtr& pdef, unsigned int max_calls) const {
  return std::make_shared<RegionInformedSampler>(
      pdef, max_calls,
      ob::PathLengthOptimizationObjective::allocInformedStateSampler(pdef, max_calls), region_,
      share_);
}

}  // namespace cganrrt::ompl_adaptor
