#include "cganrrt/ompl_adaptor/car_curves.hpp"

#include <optional>

namespace cganrrt::ompl_adaptor {
namespace {

namespace ob = ompl::base;
using K = planner::CurveSegment;

// A word's segments, up to the first type `kind_of` maps to none, lengths scaled by `radius`.
template <class Path, class KindOf>
planner::Curve curve_of(const Path& path, int count, double radius, KindOf kind_of) {
  planner::Curve c;
  for (int k = 0; k < count; ++k) {
    const std::optional<K::Kind> kind = kind_of(path.type_[k]);
    if (!kind) break;
    c.segments[c.count++] = {*kind, path.length_[k] * radius};
  }
  c.length = path.length() * radius;
  return c;
}

}  // namespace

planner::Curve to_curve(const ob::DubinsStateSpace& space, const ob::State* a, const ob::State* b,
                        double radius) {
  return curve_of(space.dubins(a, b), 3, radius,
                  [](ob::DubinsStateSpace::DubinsPathSegmentType t) -> std::optional<K::Kind> {
                    return t == ob::DubinsStateSpace::DUBINS_LEFT    ? K::kLeft
                           : t == ob::DubinsStateSpace::DUBINS_RIGHT ? K::kRight
                                                                     : K::kStraight;
                  });
}

planner::Curve to_curve(const ob::ReedsSheppStateSpace& space, const ob::State* a,
                        const ob::State* b, double radius) {
  return curve_of(
      space.reedsShepp(a, b), 5, radius,
      [](ob::ReedsSheppStateSpace::ReedsSheppPathSegmentType t) -> std::optional<K::Kind> {
        if (t == ob::ReedsSheppStateSpace::RS_NOP) return std::nullopt;
        return t == ob::ReedsSheppStateSpace::RS_LEFT    ? K::kLeft
               : t == ob::ReedsSheppStateSpace::RS_RIGHT ? K::kRight
                                                         : K::kStraight;
      });
}

}  // namespace cganrrt::ompl_adaptor
