#pragma once

// cganrrt inside OMPL: a 2-D space for a cganrrt map with its exact motion validator, and a
// region (the generator's, the corridor's, your own) as OMPL samplers, so OMPL's planners draw
// with probability `share` from the region and otherwise as they always do. On a car's space
// (OMPL's Dubins and Reeds-Shepp spaces are SE(2) spaces) a region draw is a pose, its heading from
// a planner::HeadingSampler (guided::region_headings: the region's way to the goal) or uniform.
//
//   auto si = ompl_adaptor::make_space_information(map);
//   auto objective = std::make_shared<ompl_adaptor::RegionObjective>(si, region_weight, 0.5);
//   pdef->setOptimizationObjective(objective);  // BIT*, Informed RRT*, RRT* with informed sampling
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/samplers/InformedStateSampler.h>
#include <ompl/util/RandomNumbers.h>

#include <memory>

#include "cganrrt/core/geometry.hpp"
#include "cganrrt/core/grid.hpp"
#include "cganrrt/core/occupancy.hpp"

namespace cganrrt::planner {
class HeadingSampler;
}

namespace cganrrt::ompl_adaptor {

namespace ob = ::ompl::base;

// A state of make_space_information's space as a point (x = column), and back.
core::Point2 to_point(const ob::State* state);
void set_point(ob::State* state, core::Point2 p);

// A RealVectorStateSpace(2) over the map's box [0, W] x [0, H], states valid where
// OccupancyGrid::point_free, motions checked exactly by OccupancyGrid::segment_free; or, with
// `discrete_step_px` > 0, by OMPL's own discrete checks of states that far apart (for comparison:
// they can cut obstacle corners). Set up; `map` must outlive it.
ob::SpaceInformationPtr make_space_information(const core::OccupancyGrid& map,
                                               double discrete_step_px = 0.0);

// A region as OMPL samples it: a weight per map pixel (>= 0, some mass), a pixel drawn in
// proportion to it and a uniform point inside the pixel; for a car, a heading at the point from
// `headings`, or uniform without one. Draws come from a generator seeded from OMPL's, so
// ompl::RNG::setSeed makes them repeatable.
class RegionDraw {
 public:
  // Throws core::InputError for weights without mass.
  explicit RegionDraw(const core::Grid<float>& weight,
                      std::shared_ptr<planner::HeadingSampler> headings = nullptr);
  core::Point2 draw();
  // A car's heading (radians) at a drawn point.
  double heading(core::Point2 at);

 private:
  struct Impl;
  std::shared_ptr<Impl> impl_;
};

// A state sampler for planners that sample the space (RRT*, RRT, PRM...): with probability
// `share` a region draw, otherwise `base`'s uniform draw. Near and Gaussian draws are base's. On
// an SE(2) space (a car's Dubins or Reeds-Shepp space) a region draw is a pose: the drawn point
// with the region's heading there (RegionDraw::heading). The informed sampler below does the
// same.
class RegionStateSampler : public ob::StateSampler {
 public:
  RegionStateSampler(const ob::StateSpace* space, ob::StateSamplerPtr base, RegionDraw region,
                     double share);
  void sampleUniform(ob::State* state) override;
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override;
  void sampleGaussian(ob::State* state, const ob::State* mean, double stdDev) override;

 private:
  ob::StateSamplerPtr base_;
  RegionDraw region_;
  double share_;
};
// Hands RegionStateSampler out: space->setStateSamplerAllocator(region_sampler_allocator(...)).
// `headings`: a car's, as RegionDraw takes them.
ob::StateSamplerAllocator region_sampler_allocator(
    const core::Grid<float>& weight, double share,
    std::shared_ptr<planner::HeadingSampler> headings = nullptr);

// An informed sampler: with probability `share` a region draw, kept when it lies inside the
// informed set (its heuristic solution cost within [min_cost, max_cost)); otherwise, or after
// `max_calls` region draws outside it, `base`'s draw (OMPL's direct informed sampler). Before the
// first solution the informed set is the whole space.
class RegionInformedSampler : public ob::InformedSampler {
 public:
  RegionInformedSampler(const ob::ProblemDefinitionPtr& pdef, unsigned int max_calls,
                        ob::InformedSamplerPtr base, RegionDraw region, double share);
  bool sampleUniform(ob::State* state, const ob::Cost& max_cost) override;
  bool sampleUniform(ob::State* state, const ob::Cost& min_cost, const ob::Cost& max_cost) override;
  bool hasInformedMeasure() const override { return base_->hasInformedMeasure(); }
  double getInformedMeasure(const ob::Cost& current_cost) const override {
    return base_->getInformedMeasure(current_cost);
  }

 private:
  // A region draw inside the informed set, when the coin says region; false to fall back.
  bool draw_in_region(ob::State* state, const ob::Cost* min_cost, const ob::Cost& max_cost);

  ob::InformedSamplerPtr base_;
  RegionDraw region_;
  double share_;
  ::ompl::RNG rng_;
};

// Path length, handing out RegionInformedSampler wherever OMPL asks its objective for an informed
// sampler (BIT*, Informed RRT*, RRT* with setInformedSampling(true)). `headings`: a car's, as
// RegionDraw takes them.
class RegionObjective : public ob::PathLengthOptimizationObjective {
 public:
  RegionObjective(const ob::SpaceInformationPtr& si, const core::Grid<float>& weight, double share,
                  std::shared_ptr<planner::HeadingSampler> headings = nullptr);
  ob::InformedSamplerPtr allocInformedStateSampler(const ob::ProblemDefinitionPtr& pdef,
                                                   unsigned int max_calls) const override;

 private:
  RegionDraw region_;
  double share_;
};

}  // namespace cganrrt::ompl_adaptor
