#pragma once

// A car inside OMPL: OMPL's Dubins or Reeds-Shepp space over a cganrrt map, states valid where
// the car's disc footprint is free, motions checked by cganrrt's footprint check along the very
// curve OMPL drives. OMPL's planners then obey the same collision semantics as cganrrt's own.
//
//   auto si = ompl_adaptor::make_car_space_information(map, vehicle);
//   ompl::geometric::RRTstar planner(si);
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/DubinsStateSpace.h>

#include <memory>

#include "cganrrt/core/occupancy.hpp"
#include "cganrrt/planner/footprint.hpp"
#include "cganrrt/planner/steering.hpp"
#include "cganrrt/planner/tree_planner.hpp"

namespace cganrrt::ompl_adaptor {

namespace ob = ::ompl::base;

// A state of an SE(2) space (OMPL's car spaces are SE(2) spaces) as a pose, and back.
planner::Pose2 to_pose(const ob::State* state);
void set_pose(ob::State* state, const planner::Pose2& pose);

// OMPL's DubinsStateSpace with its distance and interpolation along cganrrt's shortest curves,
// which have the same lengths (tests/car/steering_test.cpp). OMPL 1.5.2's own Dubins words abort
// on an internal assertion (in dubinsRSR) for some pose pairs, which a long run meets.
class CurveDubinsStateSpace final : public ob::DubinsStateSpace {
 public:
  explicit CurveDubinsStateSpace(double turning_radius);
  double distance(const ob::State* a, const ob::State* b) const override;
  void interpolate(const ob::State* from, const ob::State* to, double t,
                   ob::State* state) const override;

 private:
  planner::CarSteering steering_;
};

// The car's curve between two states of make_car_space_information's space: OMPL's Reeds-Shepp
// word, or the Dubins space's (cganrrt's) curve.
planner::Curve car_curve(const ob::SpaceInformation& si, const planner::Vehicle& vehicle,
                         const ob::State* a, const ob::State* b);

// The space of a car (planner::Vehicle::is_car) on `map`: the map's box with any heading, a
// CurveDubinsStateSpace or OMPL's ReedsSheppStateSpace at the turning radius, states checked by
// the footprint, motions by the footprint along car_curve. `clearance` as for
// planner::TreePlanner. Set up; `map` must outlive it. Throws core::Error for the point robot.
ob::SpaceInformationPtr make_car_space_information(
    const core::OccupancyGrid& map, const planner::Vehicle& vehicle,
    std::shared_ptr<const planner::ClearanceField> clearance = nullptr);

}  // namespace cganrrt::ompl_adaptor
