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
#include "cganrrt/planner/sampler.hpp"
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
  core::Path path;  // start first, goal last; empty when unsolved
  double length = std::numeric_limits<double>::infinity();
  std::size_t iterations = 0;
  std::size_t nodes = 0;
  double time_s = 0.0;
  std::optional<Milestone> first_solution;
  std::vector<Milestone> improvements;  // every later decrease of the best cost
  // A car's path (CarPlanner): the heading at each point (radians) and the steering curve from
  // each point to the next. Empty for the point robot, whose path is straight segments.
  std::vector<double> headings;
  std::vector<Curve> curves;
  // A search's statistics: HybridAStar's own result, or a tree run that refined its path.
  std::optional<SearchStats> search;
};

struct Problem {
  core::Point2 start;
  core::Point2 goal;
  // A car's headings at start and goal, radians from +x toward +y (ignored for the point robot).
  double start_yaw = 0.0;
  double goal_yaw = 0.0;
};

// Strategy for joining a collision-free point to the tree (see Connection).
class Connector {
 public:
  virtual ~Connector() = default;
  // `nearest` reaches `p` without collision. Adds p and returns its node.
  virtual NodeId connect(Tree& tree, NodeId nearest, core::Point2 p) = 0;
};

// The one tree-planner loop: sample -> nearest -> steer -> check -> connect -> goal check.
class TreePlanner {
 public:
  TreePlanner(const core::OccupancyGrid& map, const PlannerConfig& config);
  ~TreePlanner();
  TreePlanner(const TreePlanner&) = delete;
  TreePlanner& operator=(const TreePlanner&) = delete;

  // Runs until `stop` says so. Never throws for "no path": the status says it. Throws
  // core::Error only when `stop` has no iteration or time budget.
  PlanResult solve(const Problem& problem, Sampler& sampler, core::Rng& rng,
                   const Termination& stop);

  // The tree of the last solve, e.g. for drawing.
  const Tree& tree() const { return tree_; }
  std::vector<core::Segment> tree_edges() const;
  const PlannerConfig& config() const { return config_; }

 private:
  const core::OccupancyGrid& map_;
  PlannerConfig config_;
  Tree tree_;
  std::unique_ptr<Connector> connector_;
};

// A point at most `step` from `from` towards `to`.
core::Point2 steer(core::Point2 from, core::Point2 to, double step);

// gamma* of Karaman & Frazzoli for a 2-D free space of `free_area` square pixels.
double rrt_star_gamma(double free_area);

}  // namespace cganrrt::planner
