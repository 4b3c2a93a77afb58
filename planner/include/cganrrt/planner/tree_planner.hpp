#pragma once

#include <array>
#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "cganrrt/core/config.hpp"
#include "cganrrt/core/geometry.hpp"
#include "cganrrt/core/occupancy.hpp"
#include "cganrrt/core/render.hpp"
#include "cganrrt/core/rng.hpp"
#include "cganrrt/core/stats.hpp"
#include "cganrrt/planner/footprint.hpp"
#include "cganrrt/planner/heading_sampler.hpp"
#include "cganrrt/planner/sampler.hpp"
#include "cganrrt/planner/state_space.hpp"
#include "cganrrt/planner/steering.hpp"
#include "cganrrt/planner/termination.hpp"
#include "cganrrt/planner/tree.hpp"

namespace cganrrt::planner {

// How a new point joins the tree: nearest parent (RRT) or choose-parent + rewire (RRT*).
enum class Connection { kRrt, kRrtStar };
constexpr std::array<std::pair<Connection, std::string_view>, 2> enum_names(Connection) {
  return {{{Connection::kRrt, "rrt"}, {Connection::kRrtStar, "rrtstar"}}};
}

struct PlannerConfig {
  Connection connection = Connection::kRrtStar;
  double step_size = 6.0;    // longest edge added per iteration (px)
  double goal_radius = 3.0;  // a node this close to the goal tries to connect it exactly
  // RRT* neighbourhood radius r(n) = min(gamma (log n / n)^(1/2), step_size) with
  // gamma = rewire_factor * gamma*, gamma* = 2 (1 + 1/d)^(1/d) (free area / pi)^(1/2), d = 2
  // (Karaman & Frazzoli 2011); rewire_factor > 1 keeps asymptotic optimality.
  double rewire_factor = 1.1;
  // Cars: a node within goal_radius of the goal whose heading is within this many degrees of the
  // goal's reaches the goal as it is. 0: a path ends exactly at the goal pose (the exact curve to
  // it is tried either way).
  double goal_yaw_tolerance = 0.0;

  template <class A>
  void serialize(A& a) {
    a.visit("connection", connection);
    a.visit("step_size", step_size, core::positive());
    a.visit("goal_radius", goal_radius, core::non_negative());
    a.visit("rewire_factor", rewire_factor, core::positive());
    a.visit("goal_yaw_tolerance", goal_yaw_tolerance, core::between(0, 180));
  }
};

// kUnreachable: no way joins start and goal at all (a proof, found before planning);
// kExhausted: a search expanded every state its motions reach (a finer resolution may find one).
// kInterrupted: a front end's polled() check ended the run (Ctrl-C); the path is the best so far.
enum class PlanStatus {
  kSolved,
  kTimeout,
  kInvalidStart,
  kInvalidGoal,
  kUnreachable,
  kExhausted,
  kInterrupted
};
constexpr std::array<std::pair<PlanStatus, std::string_view>, 7> enum_names(PlanStatus) {
  return {{{PlanStatus::kSolved, "solved"},
           {PlanStatus::kTimeout, "timeout"},
           {PlanStatus::kInvalidStart, "invalid_start"},
           {PlanStatus::kInvalidGoal, "invalid_goal"},
           {PlanStatus::kUnreachable, "unreachable"},
           {PlanStatus::kExhausted, "exhausted"},
           {PlanStatus::kInterrupted, "interrupted"}}};
}

// A moment of the run: the first solution or a later improvement.
struct Milestone {
  double time_s = 0.0;
  std::size_t iteration = 0;
  std::size_t nodes = 0;
  double length = 0.0;
};

// What a search planner (HybridAStar) did, besides its result's expansions (iterations) and nodes.
struct SearchStats {
  std::size_t expansions = 0;
  double heuristic_s = 0.0;  // the 2-D field of the heuristic
  double search_s = 0.0;     // the search itself
  std::size_t analytic_tries = 0;
  double primitive_length = 0.0;  // px of arc, as resolved
  // SearchGoal::kOptimal at weight <= 1 ended with no open node able to beat its path: the
  // shortest path of the search's model.
  bool proven = false;
};

struct PlanResult {
  PlanStatus status = PlanStatus::kTimeout;
  // Start first, goal last; empty when unsolved. A car's poses carry its heading (radians);
  // the point robot's heading is 0, as it has none.
  std::vector<Pose2> path;
  double length = std::numeric_limits<double>::infinity();
  std::size_t iterations = 0;
  std::size_t nodes = 0;
  double time_s = 0.0;
  std::optional<Milestone> first_solution;
  std::vector<Milestone> improvements;  // every later decrease of the best cost
  // A car's steering curve from each pose to the next; empty for the point robot, whose path is
  // straight segments.
  std::vector<Curve> curves;
  // A search's statistics: HybridAStar's own result, or a tree run that refined its path.
  std::optional<SearchStats> search;

  // The path's points: its poses without their headings.
  core::Path points() const;
};

// What a trace point of a result counts: the iterations or the tree's nodes at that moment.
enum class TraceCount { kIterations, kNodes };
// A result's best cost over time, its first solution then each improvement, for core/stats.hpp.
std::vector<core::TracePoint> trace_of(const PlanResult& result, TraceCount count);

// Where a run starts and ends: a car's poses, their yaws radians from +x toward +y; the point
// robot ignores the yaws.
struct Problem {
  Pose2 start;
  Pose2 goal;
};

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

// The tree planner: RRT, RRT* and (with an informed sampler) informed RRT*, for the point robot
// and for both cars, through one loop over the robot's state space (state_space.hpp): sample ->
// nearest -> steer at most step_size along the shortest edge -> check -> connect (RRT: the nearest
// is the parent; RRT*: the cheapest free parent among the r-disc neighbours, then rewiring) -> try
// the exact edge to the goal.
//
// The RRT* neighbourhood has the radius min(gamma (log n / n)^(1/d), cap), gamma from Karaman and
// Frazzoli for the space's dimension d (a car's heading counts in arc length at its turning
// radius) and the cap one step (the point robot) or two (a car). A car's neighbours are exact
// under the curve metric, found through lower bounds that prune most curve computations; the node
// a car's sample extends from is the nearest under the curve metric among the 32 nearest in the
// plane (CarTree). A car's node within max(goal_radius, 2 step_size) of the goal tries the
// shortest curve to the goal pose, so a solved path ends exactly at it, heading included; with a
// goal_yaw_tolerance, a node within goal_radius and that tolerance ends one as well, whichever is
// cheaper. A car's sample at the goal point itself (a goal bias) takes the goal's heading.
class TreePlanner {
 public:
  // The point robot on `map`, which must outlive this.
  TreePlanner(const core::OccupancyGrid& map, const PlannerConfig& config);
  // Any robot. A car's `clearance`, when given, is the map's field (built from this very map)
  // shared with other checkers; else one is built. Throws core::Error for a bad config.
  TreePlanner(const core::OccupancyGrid& map, const Vehicle& vehicle, const PlannerConfig& config,
              std::shared_ptr<const ClearanceField> clearance = nullptr);
  ~TreePlanner();
  TreePlanner(const TreePlanner&) = delete;
  TreePlanner& operator=(const TreePlanner&) = delete;

  // Runs until `stop` says so. "No path" and a start or goal in collision are statuses. A car's
  // headings come from `headings` (uniform when null); the point robot has none. The result's
  // path is the tree nodes' poses; a car's also holds the curve from each to the next, and its
  // length is the arc length. Throws core::Error only when `stop` has no iteration or time budget.
  PlanResult solve(const Problem& problem, Sampler& sampler, core::Rng& rng,
                   const Termination& stop, HeadingSampler* headings = nullptr);

  // A path that the next solve() starts its tree with, then forgets: a solved result on this map
  // for this robot from that solve's start to its goal (HybridAStar's, say). Its waypoints join
  // the tree as a chain, so the first solution is this path, found at once, and RRT* rewires and
  // improves it from there; an informed sampler is bounded by its cost at once.
  void seed(PlanResult path);

  const Vehicle& vehicle() const { return vehicle_; }
  // The tree of the last solve.
  const Tree& tree() const;
  // Every tree edge as chords at most `spacing` apart (a point robot's edge is one), for drawing.
  std::vector<core::Segment> tree_edges(double spacing = 1.0) const;
  // A car's steering and its footprint's clearance field; throw core::Error for the point robot.
  const CarSteering& steering() const;
  const ClearanceField& clearance() const;
  const PlannerConfig& config() const { return config_; }

 private:
  class Loop;
  template <class Space, class Checker, class Nodes>
  class LoopOf;
  Vehicle vehicle_;
  PlannerConfig config_;
  std::unique_ptr<Loop> loop_;
};

}  // namespace cganrrt::planner
