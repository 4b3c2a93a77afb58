#include "cganrrt/ompl_adaptor/car_space.hpp"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include <algorithm>
#include <utility>

#include "cganrrt/core/error.hpp"
#include "cganrrt/ompl_adaptor/car_curves.hpp"

namespace cganrrt::ompl_adaptor {
namespace {

// The footprint along car_curve. The last valid fraction of a blocked motion is found to 1/64 of
// the motion (only BIT* and RRT-Connect-style planners ask for it).
class FootprintMotionValidator final : public ob::MotionValidator {
 public:
  FootprintMotionValidator(const ob::SpaceInformationPtr& si, planner::FootprintChecker checker,
                           const planner::Vehicle& vehicle)
      : ob::MotionValidator(si),
        checker_(std::move(checker)),
        vehicle_(vehicle),
        steering_(vehicle.motion(), vehicle.turning_radius) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const planner::Curve c = car_curve(*si_, vehicle_, s1, s2);
    const bool free = checker_.curve_free(steering_, to_pose(s1), c, c.length);
    free ? ++valid_ : ++invalid_;
    return free;
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    if (checkMotion(s1, s2)) return true;
    double lo = 0;
    double hi = 1;
    ob::State* probe = si_->allocState();
    for (int k = 0; k < 6; ++k) {
      const double mid = (lo + hi) / 2;
      si_->getStateSpace()->interpolate(s1, s2, mid, probe);
      (checkMotion(s1, probe) ? lo : hi) = mid;
    }
    if (last_valid.first != nullptr) {
      si_->getStateSpace()->interpolate(s1, s2, lo, last_valid.first);
    }
    last_valid.second = lo;
    si_->freeState(probe);
    return false;
  }

 private:
  planner::FootprintChecker checker_;
  planner::Vehicle vehicle_;
  planner::CarSteering steering_;
};

}  // namespace

planner::Pose2 to_pose(const ob::State* state) {
  const auto* se2 = state->as<ob::SE2StateSpace::StateType>();
  return {se2->getX(), se2->getY(), se2->getYaw()};
}

void set_pose(ob::State* state, const planner::Pose2& pose) {
  auto* se2 = state->as<ob::SE2StateSpace::StateType>();
  se2->setXY(pose.x, pose.y);
  se2->setYaw(pose.yaw);
}

CurveDubinsStateSpace::CurveDubinsStateSpace(double turning_radius)
    : ob::DubinsStateSpace(turning_radius), steering_(planner::Motion::kDubins, turning_radius) {}

double CurveDubinsStateSpace::distance(const ob::State* a, const ob::State* b) const {
  return steering_.distance(to_pose(a), to_pose(b));
}

void CurveDubinsStateSpace::interpolate(const ob::State* from, const ob::State* to, double t,
                                        ob::State* state) const {
  const planner::Pose2 a = to_pose(from);
  const planner::Curve c = steering_.shortest(a, to_pose(to));
  set_pose(state, steering_.pose_at(a, c, std::clamp(t, 0.0, 1.0) * c.length));
}

planner::Curve car_curve(const ob::SpaceInformation& si, const planner::Vehicle& vehicle,
                         const ob::State* a, const ob::State* b) {
  if (vehicle.kind == planner::VehicleKind::kDubins) {
    return planner::CarSteering(planner::Motion::kDubins, vehicle.turning_radius)
        .shortest(to_pose(a), to_pose(b));
  }
  return to_curve(*si.getStateSpace()->as<ob::ReedsSheppStateSpace>(), a, b,
                  vehicle.turning_radius);
}

ob::SpaceInformationPtr make_car_space_information(
    const core::OccupancyGrid& map, const planner::Vehicle& vehicle,
    std::shared_ptr<const planner::ClearanceField> clearance) {
  CGANRRT_CHECK(vehicle.is_car(), "make_car_space_information needs a car, got the point robot");
  ob::StateSpacePtr space;
  if (vehicle.kind == planner::VehicleKind::kDubins) {
    space = std::make_shared<CurveDubinsStateSpace>(vehicle.turning_radius);
  } else {
    space = std::make_shared<ob::ReedsSheppStateSpace>(vehicle.turning_radius);
  }
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, 0);
  bounds.setHigh(0, map.width());
  bounds.setLow(1, 0);
  bounds.setHigh(1, map.height());
  space->as<ob::SE2StateSpace>()->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  const planner::FootprintChecker checker(planner::clearance_of(map, std::move(clearance)),
                                          vehicle.robot_radius);
  si->setStateValidityChecker(
      [checker](const ob::State* s) { return checker.pose_free(to_pose(s)); });
  si->setMotionValidator(std::make_shared<FootprintMotionValidator>(si, checker, vehicle));
  si->setup();
  return si;
}

}  // namespace cganrrt::ompl_adaptor
