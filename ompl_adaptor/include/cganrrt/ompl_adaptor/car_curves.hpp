#pragma once

// OMPL's car words as cganrrt curves, so that cganrrt's footprint check can walk exactly the
// curve an OMPL planner drives, and the two steering implementations can be compared.
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>

#include "cganrrt/planner/steering.hpp"

namespace cganrrt::ompl_adaptor {

// OMPL's shortest word between two states of `space` (turning radius `radius`) as a Curve in the
// same units.
planner::Curve to_curve(const ompl::base::DubinsStateSpace& space, const ompl::base::State* a,
                        const ompl::base::State* b, double radius);
planner::Curve to_curve(const ompl::base::ReedsSheppStateSpace& space, const ompl::base::State* a,
                        const ompl::base::State* b, double radius);

}  // namespace cganrrt::ompl_adaptor
