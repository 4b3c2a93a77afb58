#pragma once

// The state space of a car-like robot: poses (x, y, yaw) in pixel coordinates and the shortest
// curves between them for a car with a minimum turning radius, forward only (Dubins 1957, 6 words)
// or forward and reverse (Reeds and Shepp 1990, 48 words). Yaw is measured from the +x (column)
// axis toward +y (row), so the heading vector is (cos yaw, sin yaw) in pixels; a "left" turn
// increases yaw. Tested against OMPL's DubinsStateSpace and ReedsSheppStateSpace.
#include <array>
#include <cstddef>
#include <string_view>
#include <utility>

#include "cganrrt/core/geometry.hpp"

namespace cganrrt::planner {

struct Pose2 {
  Pose2() = default;
  Pose2(double px, double py, double heading = 0.0) : x(px), y(py), yaw(heading) {}
  // A point as a pose of heading `heading` (the point robot's poses: heading 0).
  Pose2(core::Point2 p, double heading = 0.0) : x(p.x), y(p.y), yaw(heading) {}  // NOLINT

  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;  // radians
  core::Point2 point() const { return {x, y}; }
  // Exactly the same pose (the same seed's paths compared).
  bool operator==(const Pose2& o) const { return x == o.x && y == o.y && yaw == o.yaw; }
  bool operator!=(const Pose2& o) const { return !(*this == o); }
};

// Wraps an angle to [-pi, pi).
double wrap_angle(double a);

enum class Motion { kDubins, kReedsShepp };
constexpr std::array<std::pair<Motion, std::string_view>, 2> enum_names(Motion) {
  return {{{Motion::kDubins, "dubins"}, {Motion::kReedsShepp, "reeds-shepp"}}};
}

// One piece of a curve: a left or right arc of the turning radius, or a straight line, driven
// forward (length > 0) or in reverse (length < 0). Lengths are in pixels of arc.
struct CurveSegment {
  enum Kind : unsigned char { kLeft, kStraight, kRight };
  Kind kind = kStraight;
  double length = 0.0;
};

// A shortest curve: up to five segments (Reeds-Shepp's longest words have five).
struct Curve {
  std::array<CurveSegment, 5> segments{};
  std::size_t count = 0;
  double length = 0.0;  // total arc length in pixels; +inf when no curve exists
};

// Shortest curves of one car.
class CarSteering {
 public:
  // Throws core::Error unless turning_radius > 0 and finite.
  CarSteering(Motion motion, double turning_radius);

  Motion motion() const { return motion_; }
  double turning_radius() const { return radius_; }

  // The shortest curve from `from` to `to`.
  Curve shortest(const Pose2& from, const Pose2& to) const;
  // Its length (the car's distance; for Dubins not symmetric).
  double distance(const Pose2& from, const Pose2& to) const { return shortest(from, to).length; }
  // The pose after `s` pixels of arc along `curve` from `from` (0 <= s <= curve.length), and the
  // gear there (+1 forward, -1 reverse).
  Pose2 pose_at(const Pose2& from, const Curve& curve, double s, int* gear = nullptr) const;

 private:
  Motion motion_;
  double radius_;
};

}  // namespace cganrrt::planner
