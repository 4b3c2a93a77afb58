#pragma once

// The one tree-planner loop, over a state space (state_space.hpp), its motion checker and its
// tree (space_tree.hpp): sample -> nearest -> steer at most one step along the edge -> check ->
// connect (RRT: the nearest is the parent; RRT*: the cheapest free parent among the neighbours,
// then rewiring) -> try the exact edge to the goal. TreePlanner instantiates it for the point
// robot and for a car.
#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include "cganrrt/core/error.hpp"
#include "cganrrt/planner/heading_sampler.hpp"
#include "cganrrt/planner/loop_state.hpp"
#include "cganrrt/planner/space_tree.hpp"
#include "cganrrt/planner/tree_planner.hpp"

namespace cganrrt::planner::detail {

// The d-th root, d = 2 or 3.
inline double root(int d, double x) { return d == 2 ? std::sqrt(x) : std::cbrt(x); }

// gamma* of Karaman and Frazzoli, 2 (1 + 1/d)^(1/d) (mu / zeta_d)^(1/d), for a space of
// dimension d (2 or 3) and volume mu; zeta_d is the volume of the unit d-ball.
inline double rrt_star_gamma(int d, double mu) {
  constexpr double kPi = 3.14159265358979323846;
  const double zeta = d == 2 ? kPi : 4.0 / 3.0 * kPi;
  return 2.0 * root(d, 1.0 + 1.0 / d) * root(d, mu / zeta);
}

template <class Space, class Checker, class Nodes>
class TreeLoop {
 public:
  using State = typename Space::State;
  using Edge = typename Space::Edge;

  // `space` and `checker` are copied; the map behind them must outlive this.
  TreeLoop(const core::OccupancyGrid& map, Space space, Checker checker,
           const PlannerConfig& config)
      : space_(std::move(space)),
        checker_(std::move(checker)),
        config_(config),
        nodes_(space_, map.width(), map.height()),
        gamma_(config.rewire_factor *
               rrt_star_gamma(Space::kDimension,
                              space_.measure(static_cast<double>(map.free_cell_count())))),
        goal_reach_(std::max(config.goal_radius, Space::kGoalReachSteps * config.step_size)),
        yaw_tolerance_(config.goal_yaw_tolerance * 3.14159265358979323846 / 180) {
    CGANRRT_CHECK(config.step_size > 0, "step_size must be positive, got " << config.step_size);
    CGANRRT_CHECK(config.goal_radius >= 0,
                  "goal_radius must be non-negative, got " << config.goal_radius);
  }

  const Space& space() const { return space_; }
  const Checker& checker() const { return checker_; }
  const Nodes& nodes() const { return nodes_; }
  void seed(PlanResult path) { seed_ = std::move(path); }

  PlanResult solve(const State& start, const State& goal, Sampler& sampler,
                   HeadingSampler& headings, core::Rng& rng, const Termination& stop) {
    LoopState loop(stop, Space::point(start), Space::point(goal));
    PlanResult result;
    nodes_.reset(start);
    goal_ = kNoNode;
    arrived_.clear();
    const bool start_free = checker_.state_free(start);
    if (!start_free || !checker_.state_free(goal)) {
      result.status = start_free ? PlanStatus::kInvalidGoal : PlanStatus::kInvalidStart;
      result.nodes = 1;
      seed_.reset();
      return result;
    }
    if (seed_) plant_seed(start, goal);
    const auto record = [&] {
      if (const NodeId s = solution(); s != kNoNode) loop.offer(cost(s), size(), result);
    };
    try_goal(0, goal);
    record();
    while (loop.next(size())) {
      const State q = sample(loop.context(), sampler, headings, rng, goal);
      Edge to_q;
      const NodeId from = nodes_.nearest(q, to_q);
      const double length = std::min(config_.step_size, to_q.length);
      if (!(length > 0)) continue;
      const State from_state = nodes_.state(from);
      const Edge piece = space_.prefix(from_state, to_q, length);
      if (!checker_.edge_free(from_state, piece)) continue;
      const State p = space_.interpolate(from_state, to_q, length);
      const NodeId id = config_.connection == Connection::kRrt
                            ? nodes_.add(p, from, cost(from) + piece.length, piece)
                            : connect_rrt_star(from, p, piece);
      try_goal(id, goal);
      arrive(id, goal);
      record();
    }
    loop.finish(size(), result);
    const NodeId end = solution();
    if (end == kNoNode) {
      result.status = PlanStatus::kTimeout;
      return result;
    }
    result.status = PlanStatus::kSolved;
    result.length = cost(end);
    std::vector<NodeId> chain;
    for (NodeId v = end; v != kNoNode; v = nodes_.tree().parent(v)) chain.push_back(v);
    std::reverse(chain.begin(), chain.end());
    Space::append(result, nodes_.state(chain.front()), nullptr);
    for (std::size_t i = 1; i < chain.size(); ++i) {
      const Edge e = nodes_.edge_to(chain[i]);
      Space::append(result, nodes_.state(chain[i]), &e);
    }
    return result;
  }

 private:
  enum class Check : unsigned char { kUnknown, kFree, kBlocked };
  // A neighbour of a new state p: its cost-to-come through the node (exact once `edge` is the
  // exact edge from the node to p, else by the space's bound), and whether that edge is free.
  struct Near {
    double cost;
    double bound;
    NodeId node;
    Check check;
    bool exact;
    Edge edge;
  };

  std::size_t size() const { return nodes_.tree().size(); }
  double cost(NodeId v) const { return nodes_.tree().cost(v); }

  State sample(const SampleContext& ctx, Sampler& sampler, HeadingSampler& headings, core::Rng& rng,
               const State& goal) {
    const core::Point2 x = sampler.sample(ctx, rng);
    if constexpr (Space::kDimension == 2) {
      return x;
    } else {
      // A sample at the goal point itself (a goal bias) takes the goal's heading.
      const double yaw = x == goal.point() ? goal.yaw : headings.sample(x, ctx, rng);
      return {x.x, x.y, yaw};
    }
  }

  // RRT*: the cheapest free parent among the neighbours within r(n), then the neighbours rewired
  // through p where that is cheaper. Candidates are taken cheapest first, by their bound until
  // their exact edge is known, so only the winner's edge needs a collision check and most exact
  // edges of a car are never computed.
  NodeId connect_rrt_star(NodeId from, const State& p, const Edge& piece) {
    const double n = static_cast<double>(size() + 1);
    const double radius = std::min(gamma_ * root(Space::kDimension, std::log(n) / n),
                                   Space::kNeighbourSteps * config_.step_size);
    const Near through_from{
        cost(from) + piece.length, piece.length, from, Check::kFree, true, piece};
    near_.clear();
    bool has_from = false;
    nodes_.for_each_near(p, radius, [&](NodeId v, double bound) {
      if (v == from) {
        near_.push_back(through_from);
        has_from = true;
      } else {
        near_.push_back({cost(v) + bound, bound, v, Check::kUnknown, false, Edge{}});
      }
    });
    if (!has_from) near_.push_back(through_from);
    // The steered-from node is always a free candidate, so a parent is found.
    std::size_t chosen = 0;
    for (;;) {
      chosen = near_.size();
      for (std::size_t i = 0; i < near_.size(); ++i) {
        if (near_[i].check != Check::kBlocked &&
            (chosen == near_.size() || near_[i].cost < near_[chosen].cost)) {
          chosen = i;
        }
      }
      Near& c = near_[chosen];
      if (!c.exact) {
        c.edge = space_.edge(nodes_.state(c.node), p);
        c.exact = true;
        if constexpr (!Space::kExactBound) {
          // The exact cost is higher than the bound: choose again. A curve longer than the
          // radius is no neighbour.
          c.cost = cost(c.node) + c.edge.length;
          if (c.edge.length > radius) c.check = Check::kBlocked;
          continue;
        }
      }
      if (c.check == Check::kUnknown) {
        c.check = checker_.edge_free(nodes_.state(c.node), c.edge) ? Check::kFree : Check::kBlocked;
      }
      if (c.check == Check::kFree) break;
    }
    const NodeId parent = near_[chosen].node;
    const NodeId id = nodes_.add(p, parent, near_[chosen].cost, near_[chosen].edge);
    const double cost_p = cost(id);
    for (Near& c : near_) {
      if (c.node == parent || !improves(cost_p + c.bound, cost(c.node))) continue;
      if constexpr (Space::kExactBound) {
        // The edge back is as long and as free as the edge here.
        if (c.check == Check::kUnknown) {
          c.check = checker_.edge_free(nodes_.state(c.node), space_.edge(nodes_.state(c.node), p))
                        ? Check::kFree
                        : Check::kBlocked;
        }
        if (c.check == Check::kFree) {
          nodes_.reparent(c.node, id, cost_p + c.bound, space_.edge(p, nodes_.state(c.node)));
        }
      } else {
        const Edge e = space_.edge(p, nodes_.state(c.node));
        const double through_p = cost_p + e.length;
        if (e.length > radius || !improves(through_p, cost(c.node))) continue;
        if (!checker_.edge_free(p, e)) continue;
        nodes_.reparent(c.node, id, through_p, e);
      }
    }
    return id;
  }

  // A node within reach of the goal joins the goal to the tree by the exact edge, or re-parents
  // it when that is cheaper.
  void try_goal(NodeId v, const State& goal) {
    const State s = nodes_.state(v);
    if (v == goal_ || core::distance(Space::point(s), Space::point(goal)) > goal_reach_) return;
    const Edge e = space_.edge(s, goal);
    const double c = cost(v) + e.length;
    if (goal_ != kNoNode && !improves(c, cost(goal_))) return;
    if (!checker_.edge_free(s, e)) return;
    if (goal_ == kNoNode) {
      goal_ = nodes_.add(goal, v, c, e);
    } else {
      nodes_.reparent(goal_, v, c, e);
    }
  }

  // A node inside the goal set of goal_radius and goal_yaw_tolerance (a car's) ends a path as it
  // is; rewiring lowers the costs of such nodes, so solution() looks up the cheapest when needed.
  void arrive(NodeId v, const State& goal) {
    if (!(yaw_tolerance_ > 0) || v == goal_) return;
    const State s = nodes_.state(v);
    if (core::distance(Space::point(s), Space::point(goal)) <= config_.goal_radius &&
        Space::heading_gap(s, goal) <= yaw_tolerance_) {
      arrived_.push_back(v);
    }
  }
  NodeId solution() const {
    NodeId best = goal_;
    for (const NodeId v : arrived_) {
      if (best == kNoNode || cost(v) < cost(best)) best = v;
    }
    return best;
  }

  // The seed path's states join the tree as a chain from the root; its last is the goal.
  void plant_seed(const State& start, const State& goal) {
    const PlanResult& path = *seed_;
    CGANRRT_CHECK(path.status == PlanStatus::kSolved && path.path.size() >= 2,
                  "TreePlanner::seed needs a solved path");
    CGANRRT_CHECK(path.path.front().point() == Space::point(start) &&
                      path.path.back().point() == Space::point(goal),
                  "TreePlanner::seed: the path does not join this start and goal");
    NodeId prev = 0;
    for (std::size_t i = 1; i < path.path.size(); ++i) {
      const Edge e = Space::path_edge(path, i);
      const State s = i + 1 == path.path.size() ? goal : Space::path_state(path, i);
      prev = nodes_.add(s, prev, cost(prev) + e.length, e);
    }
    goal_ = prev;
    seed_.reset();
  }

  Space space_;
  Checker checker_;
  PlannerConfig config_;
  Nodes nodes_;
  double gamma_;
  double goal_reach_;     // a node this close to the goal tries the exact edge to it
  double yaw_tolerance_;  // goal_yaw_tolerance in radians
  NodeId goal_ = kNoNode;
  std::vector<NodeId> arrived_;
  std::optional<PlanResult> seed_;
  std::vector<Near> near_;
};

}  // namespace cganrrt::planner::detail
