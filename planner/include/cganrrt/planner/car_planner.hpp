#pragma once

// RRT and RRT* for a car-like robot (SE(2)): the paper's algorithms with steering curves for
// edges, the curve length as the metric, and a disc footprint checked along every curve.
#include <array>
#include <memory>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "cganrrt/core/config.hpp"
#include "cganrrt/core/occupancy.hpp"
#include "cganrrt/core/rng.hpp"
#include "cganrrt/planner/footprint.hpp"
#include "cganrrt/planner/point_index.hpp"
#include "cganrrt/planner/sampler.hpp"
#include "cganrrt/planner/steering.hpp"
#include "cganrrt/planner/termination.hpp"
#include "cganrrt/planner/tree.hpp"
#include "cganrrt/planner/tree_planner.hpp"

namespace cganrrt::planner {

// The robot: a point (today's default, any-angle motion) or a car with a minimum turning radius,
// forward only (Dubins) or forward and reverse (Reeds-Shepp), with a disc footprint.
enum class VehicleKind { kHolonomic, kDubins, kReedsShepp };
constexpr std::array<std::pair<VehicleKind, std::string_view>, 3> enum_names(VehicleKind) {
  return {{{VehicleKind::kHolonomic, "holonomic"},
           {VehicleKind::kDubins, "dubins"},
           {VehicleKind::kReedsShepp, "reeds-shepp"}}};
}

struct Vehicle {
  VehicleKind kind = VehicleKind::kHolonomic;
  double turning_radius = 12.0;  // px; cars only
  double robot_radius = 2.0;     // px: the disc footprint; cars only

  bool is_car() const { return kind != VehicleKind::kHolonomic; }
  Motion motion() const {
    return kind == VehicleKind::kDubins ? Motion::kDubins : Motion::kReedsShepp;
  }

  template <class A>
  void serialize(A& a) {
    a.visit("motion", kind);
    a.visit("turning_radius", turning_radius, core::positive());
    a.visit("robot_radius", robot_radius, core::non_negative());
  }
};

// A problem's start and goal as a car's poses (its yaws are Problem::start_yaw and goal_yaw).
inline Pose2 start_pose(const Problem& p) { return {p.start.x, p.start.y, p.start_yaw}; }
inline Pose2 goal_pose(const Problem& p) { return {p.goal.x, p.goal.y, p.goal_yaw}; }

// Where a car's heading comes from when a sample is drawn at point `at`.
class HeadingSampler {
 public:
  virtual ~HeadingSampler() = default;
  virtual double sample(core::Point2 at, const SampleContext& ctx, core::Rng& rng) = 0;
};

// Any heading, uniformly.
class UniformHeading final : public HeadingSampler {
 public:
  double sample(core::Point2 at, const SampleContext& ctx, core::Rng& rng) override;
};

// Headings from a per-pixel histogram (a heading-aware corridor) with probability `share`, and
// uniformly otherwise or where the pixel has none: a bad histogram cannot make the planner
// incomplete. A drawn bin is jittered uniformly within itself.
class HistogramHeading final : public HeadingSampler {
 public:
  // `weight`: per pixel of a width x height map, `bins` weights (bin k centred on k 2 pi / bins);
  // not owned, must outlive this.
  HistogramHeading(int width, int height, int bins, const std::vector<float>& weight, double share);
  double sample(core::Point2 at, const SampleContext& ctx, core::Rng& rng) override;

 private:
  int width_;
  int height_;
  int bins_;
  const std::vector<float>& weight_;
  double share_;
  UniformHeading uniform_;
};

// How FlowHeading draws: with probability `share` the way to the goal at the sample's pixel,
// turned by a uniform jitter of at most `jitter` radians; any heading otherwise. A Reeds-Shepp
// car still reverses where its curve to the sample does.
struct FlowHeadingOptions {
  double share = 0.5;
  double jitter = 0.5;  // radians, about 29 degrees
};

// Headings along a region's way to the goal, for a region that has no heading histogram of its
// own (a generator's, the 2-D corridor's). The way at a pixel is down the gradient of the grid
// distance to the goal through the region's free pixels (core::grid_distances; finite
// differences): the direction a shortest path inside the region leaves the pixel in, to the
// 22.5 degrees of an 8-connected grid. Where the pixel cannot reach the goal through the region,
// or is the goal's own, any heading: like HistogramHeading, a bad region cannot make the planner
// incomplete.
class FlowHeading final : public HeadingSampler {
 public:
  FlowHeading(const core::OccupancyGrid& region, core::Point2 goal, FlowHeadingOptions options);
  double sample(core::Point2 at, const SampleContext& ctx, core::Rng& rng) override;
  // The way to the goal at pixel (x, y) in radians, or nullopt where there is none.
  std::optional<double> way(int x, int y) const;

 private:
  int width_;
  int height_;
  std::vector<float> distance_;  // to the goal, +inf where unreachable
  FlowHeadingOptions options_;
  UniformHeading uniform_;
};

// Uniform headings until another thread hands over a heading sampler (a region's, made while
// the planner already runs), then that one's. The handover is thread-safe and happens at most
// once; the owner joins the handing thread before destroying it.
class HandoverHeading final : public HeadingSampler {
 public:
  // Callable from any thread, once.
  void hand_over(std::shared_ptr<HeadingSampler> next) {
    next_.hand_over(std::move(next), "a heading sampler");
  }
  double sample(core::Point2 at, const SampleContext& ctx, core::Rng& rng) override;
  // Whether a draw came from the handed-over sampler.
  bool served() const { return served_; }

 private:
  UniformHeading first_;
  Handover<HeadingSampler> next_;
  bool served_ = false;
};

// A pose of a densely sampled path, with the gear it is driven in (+1 forward, -1 reverse).
struct DensePose {
  Pose2 pose;
  int gear = 1;
};

// The car's tree-planner loop: sample (x, y from a planner::Sampler, yaw from a HeadingSampler)
// -> nearest under the curve metric -> steer at most step_size of arc along the shortest curve ->
// check the footprint along it -> connect (RRT: the nearest is the parent; RRT*: the cheapest
// free parent among the neighbours, then rewiring) -> try the exact curve to the goal pose.
//
// The RRT* neighbours are exact under the curve metric, found through lower bounds that prune
// most curve computations: a curve is never shorter than its chord, nor than the turning radius
// times the heading change it makes (headings change only on arcs). The nodes are indexed by
// position within heading bins, so a query visits only the bins whose heading bound can still be
// within the radius. The node a sample extends from is the one with the shortest curve to it
// among its kNearestCandidates nearest nodes in the plane (all of them in a smaller tree):
// an exact nearest would scan most of the tree for a car with a wide turning circle, whose curves
// to a sample of another heading are long. The RRT* neighbourhood has the radius
// min(gamma (log n / n)^(1/3), 2 step_size) in arc length, gamma from Karaman and Frazzoli for
// d = 3 with the heading measured in arc length at the turning radius. Every new node within
// max(goal_radius, 2 step_size) of the goal tries the shortest curve to the goal pose, so a
// solved path ends exactly at the goal, heading included; with a goal_yaw_tolerance, a node within
// goal_radius and that tolerance of the goal pose ends one as well, whichever is cheaper. A sample
// that is the goal point itself (a goal bias) takes the goal's heading.
class CarPlanner {
 public:
  // Throws core::Error for a non-car vehicle or a bad config. `clearance`, when given, is the
  // map's field (built from this very map) shared with other checkers; else one is built.
  CarPlanner(const core::OccupancyGrid& map, const Vehicle& vehicle, const PlannerConfig& config,
             std::shared_ptr<const ClearanceField> clearance = nullptr);
  CarPlanner(const CarPlanner&) = delete;
  CarPlanner& operator=(const CarPlanner&) = delete;

  // Runs until `stop` says so; "no path" and a footprint in collision at start or goal are
  // statuses. The result's path holds the waypoints (tree nodes), `headings` their yaw and
  // `curves` the curve from each to the next; `length` is the arc length.
  PlanResult solve(const Pose2& start, const Pose2& goal, Sampler& sampler,
                   HeadingSampler& headings, core::Rng& rng, const Termination& stop);

  // A path that the next solve() starts its tree with, then forgets: a solved car result on this
  // map for this car from that solve's start pose to its goal pose (HybridAStar's, say). Its
  // waypoints join the tree as a chain, so the first solution is this path, found at once, and
  // RRT* rewires and improves it from there; an informed sampler is bounded by its cost at once.
  void seed(PlanResult path);

  const CarSteering& steering() const { return steering_; }
  const FootprintChecker& checker() const { return checker_; }
  // Every tree edge as a polyline of points at most `spacing` apart, for drawing.
  std::vector<core::Path> tree_curves(double spacing) const;

 private:
  Pose2 pose(NodeId v) const { return {tree_.point(v).x, tree_.point(v).y, yaw_[v]}; }
  NodeId add(const Pose2& p, NodeId parent, double cost, const Curve& curve);
  // The node nearest to q under the curve metric, and the curve from it to q.
  NodeId nearest(const Pose2& q, Curve& curve) const;

  // The nodes of one heading bin, by position.
  struct Bin {
    PointIndex index;
    std::vector<NodeId> nodes;  // by the index's ids
  };
  static constexpr int kHeadingBins = 16;
  static constexpr std::size_t kNearestCandidates = 32;
  int bin_of(double yaw) const;
  // A lower bound of the curve length between headings a and b.
  double heading_bound(double a, double b) const;
  // max(chord, heading_bound): a lower bound of the curve length from a to b (and b to a).
  double curve_lower_bound(const Pose2& a, const Pose2& b) const;
  // Calls visit(node, lower bound) for every node whose curve lower bound to q is at most
  // `radius`: every node whose curve to q (or from q) can be that short.
  template <class Visit>
  void for_each_near(const Pose2& q, double radius, Visit&& visit) const;

  const core::OccupancyGrid& map_;
  Vehicle vehicle_;
  PlannerConfig config_;
  CarSteering steering_;
  FootprintChecker checker_;
  double gamma_;
  Tree tree_;
  std::vector<double> yaw_;
  std::vector<Curve> curve_;  // from the parent to each node
  std::vector<Bin> bins_;
  std::optional<PlanResult> seed_;
  mutable std::vector<std::pair<double, NodeId>> bounded_;  // nearest()'s candidates
};

// The path of a solved car result at most `spacing` px of arc apart, start first.
std::vector<DensePose> dense_path(const CarSteering& steering, const PlanResult& result,
                                  double spacing);

}  // namespace cganrrt::planner
