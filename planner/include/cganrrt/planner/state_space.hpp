#pragma once

// The state spaces of the tree planner, after OMPL's split: a space says what a state is, the
// shortest edge between two states, a lower bound of its length and where along an edge a state
// lies; a motion checker says whether a state and an edge are free. The samplers (sampler.hpp,
// heading_sampler.hpp) are the third piece. TreePlanner's one loop sees only these.
//
// A space also states what the loop may rely on:
// - kExactBound: bound(a, b) is the length of edge(a, b), and an edge is as long and as free
//   driven either way (the point robot's segments), so a check made for one direction serves both;
// - kNeighbourSteps: the RRT* neighbourhood's radius cap in steps (a car's curves to its
//   neighbours need more room than one step of arc);
// - kGoalReachSteps: a node this many steps from the goal tries the exact edge to it (besides
//   PlannerConfig::goal_radius): a car reaches the goal pose only by its exact curve.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

#include "cganrrt/core/geometry.hpp"
#include "cganrrt/core/occupancy.hpp"
#include "cganrrt/planner/footprint.hpp"
#include "cganrrt/planner/steering.hpp"

namespace cganrrt::planner {

struct PlanResult;

// A straight edge to `to`.
struct Line {
  core::Point2 to;
  double length = 0.0;
};

// The point robot: points of the plane, straight edges, Euclidean length.
class PointSpace {
 public:
  using State = core::Point2;
  using Edge = Line;
  static constexpr int kDimension = 2;
  static constexpr bool kExactBound = true;
  static constexpr double kNeighbourSteps = 1.0;
  static constexpr double kGoalReachSteps = 0.0;

  static core::Point2 point(State s) { return s; }
  // A problem's pose as a state: its point.
  static State state_of(const Pose2& p) { return p.point(); }
  static double bound(State a, State b) { return core::distance(a, b); }
  static Edge edge(State a, State b) { return {b, core::distance(a, b)}; }
  // The state `s` along `e` from `from` (0 <= s <= e.length), and the first `s` of `e`.
  static State interpolate(State from, const Edge& e, double s) {
    if (s >= e.length) return e.to;
    return from + (s / e.length) * (e.to - from);
  }
  static Edge prefix(State from, const Edge& e, double s) {
    const State to = interpolate(from, e, s);
    return {to, core::distance(from, to)};
  }
  // The volume of the space over a free area: the area itself.
  static double measure(double free_area) { return free_area; }
  // A planned path's i-th state, and the edge that reaches it from the (i-1)-th.
  static State path_state(const PlanResult& path, std::size_t i);
  static Edge path_edge(const PlanResult& path, std::size_t i);
  // Appends a state (reached by `edge`, null for the start) to a path.
  static void append(PlanResult& path, State s, const Edge* edge);
  // A point has no heading to be lenient about (PlannerConfig::goal_yaw_tolerance): it reaches
  // the goal only at the goal.
  static double heading_gap(State, State) { return std::numeric_limits<double>::infinity(); }
};

// A car: poses, the shortest Dubins or Reeds-Shepp curves as edges, their arc length. A curve is
// never shorter than its chord, nor than the turning radius times the heading change it makes
// (headings change only on arcs): bound() is the larger of the two.
class CarSpace {
 public:
  using State = Pose2;
  using Edge = Curve;
  static constexpr int kDimension = 3;
  static constexpr bool kExactBound = false;
  static constexpr double kNeighbourSteps = 2.0;
  static constexpr double kGoalReachSteps = 2.0;

  explicit CarSpace(const CarSteering& steering) : steering_(steering) {}
  const CarSteering& steering() const { return steering_; }

  static core::Point2 point(const State& s) { return s.point(); }
  static const State& state_of(const Pose2& p) { return p; }
  // A lower bound of the curve length between headings a and b.
  double heading_bound(double a, double b) const {
    return steering_.turning_radius() * std::fabs(wrap_angle(a - b));
  }
  double bound(const State& a, const State& b) const {
    return std::max(core::distance(a.point(), b.point()), heading_bound(a.yaw, b.yaw));
  }
  Edge edge(const State& a, const State& b) const { return steering_.shortest(a, b); }
  State interpolate(const State& from, const Edge& e, double s) const {
    return steering_.pose_at(from, e, s);
  }
  // The first `s` of `e`: a prefix of a shortest curve is a shortest curve.
  Edge prefix(const State& from, const Edge& e, double s) const;
  // The volume over a free area: the heading counts in arc length at the turning radius.
  double measure(double free_area) const;
  static State path_state(const PlanResult& path, std::size_t i);
  static Edge path_edge(const PlanResult& path, std::size_t i);
  static void append(PlanResult& path, const State& s, const Edge* edge);
  // The heading error from a to b, radians in [0, pi].
  static double heading_gap(const State& a, const State& b) {
    return std::fabs(wrap_angle(a.yaw - b.yaw));
  }

 private:
  CarSteering steering_;
};

// The point robot's validity: the map's exact cell test for states and segments.
class SegmentChecker {
 public:
  explicit SegmentChecker(const core::OccupancyGrid& map) : map_(map) {}
  bool state_free(core::Point2 p) const { return map_.point_free(p); }
  bool edge_free(core::Point2 from, const Line& e) const { return map_.segment_free(from, e.to); }

 private:
  const core::OccupancyGrid& map_;
};

// A car's validity: its disc footprint at a pose and along a whole curve (FootprintChecker).
class CurveChecker {
 public:
  CurveChecker(const CarSteering& steering, FootprintChecker footprint)
      : steering_(steering), footprint_(std::move(footprint)) {}
  const FootprintChecker& footprint() const { return footprint_; }
  bool state_free(const Pose2& p) const { return footprint_.pose_free(p); }
  bool edge_free(const Pose2& from, const Curve& c) const {
    return footprint_.curve_free(steering_, from, c, c.length);
  }

 private:
  CarSteering steering_;
  FootprintChecker footprint_;
};

// A pose of a densely sampled path, with the gear it is driven in (+1 forward, -1 reverse).
struct DensePose {
  Pose2 pose;
  int gear = 1;
};

// The path of a solved car result at most `spacing` px of arc apart, start first.
std::vector<DensePose> dense_path(const CarSteering& steering, const PlanResult& result,
                                  double spacing);

// A stretch of a dense path in one gear, from one change of gear (a cusp) to the next.
struct GearRun {
  core::Path points;  // the first is the last of the run before (the cusp), if any
  int gear = 1;
  double length = 0.0;  // px of arc, as the polyline of `points`
};
// A dense path split at its changes of gear, what a controller follows one at a time. A run
// shorter than `shortest` px joins the run before it (the first joins the next), so that a jog of
// a fraction of a pixel does not split a path; runs on either side of it in one gear join too.
std::vector<GearRun> gear_runs(const std::vector<DensePose>& dense, double shortest = 0.0);

}  // namespace cganrrt::planner
