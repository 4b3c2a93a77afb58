#include "cganrrt/planner/tree_planner.hpp"

#include <algorithm>
#include <cmath>

#include "cganrrt/core/error.hpp"
#include "cganrrt/planner/loop_state.hpp"

namespace cganrrt::planner {
namespace {

constexpr double kPi = 3.14159265358979323846;

// RRT: the new point's parent is the nearest node.
class NearestConnector final : public Connector {
 public:
  NodeId connect(Tree& tree, NodeId nearest, core::Point2 p) override {
    return tree.add(p, nearest, tree.cost(nearest) + core::distance(tree.point(nearest), p));
  }
};

// RRT*: choose the cheapest collision-free parent among the r-disc neighbours, then rewire the
// neighbours through the new node where that is shorter. Candidates are tried in order of cost so
// that only the winner's edge needs a collision check (and its result is reused when rewiring).
class RewireConnector final : public Connector {
 public:
  RewireConnector(const core::OccupancyGrid& map, double gamma, double step)
      : map_(map), gamma_(gamma), step_(step) {}

  NodeId connect(Tree& tree, NodeId nearest, core::Point2 p) override {
    const double n = static_cast<double>(tree.size() + 1);
    const double radius = std::min(gamma_ * std::sqrt(std::log(n) / n), step_);
    candidates_.clear();
    bool has_nearest = false;
    tree.for_each_near(p, radius, [&](NodeId v, double d2) {
      const double d = std::sqrt(d2);
      candidates_.push_back({tree.cost(v) + d, d, v, v == nearest ? kFree : kUnknown});
      has_nearest = has_nearest || v == nearest;
    });
    if (!has_nearest) {
      const double d = core::distance(tree.point(nearest), p);
      candidates_.push_back({tree.cost(nearest) + d, d, nearest, kFree});
    }
    // Try candidates cheapest first; usually the first one is free, so select rather than sort.
    std::size_t chosen = 0;
    for (;;) {
      chosen = candidates_.size();
      for (std::size_t i = 0; i < candidates_.size(); ++i) {
        if (candidates_[i].state != kBlocked &&
            (chosen == candidates_.size() || candidates_[i].cost < candidates_[chosen].cost)) {
          chosen = i;
        }
      }
      Candidate& c = candidates_[chosen];
      if (c.state == kUnknown)
        c.state = map_.segment_free(tree.point(c.node), p) ? kFree : kBlocked;
      if (c.state == kFree) break;
    }
    // The nearest node is always a free candidate, so a parent was found.
    const Candidate& parent = candidates_[chosen];
    const double new_cost = parent.cost;
    const NodeId id = tree.add(p, parent.node, new_cost);
    for (Candidate& c : candidates_) {
      if (c.node == parent.node) continue;
      if (new_cost + c.distance >= tree.cost(c.node)) continue;
      if (c.state == kUnknown)
        c.state = map_.segment_free(tree.point(c.node), p) ? kFree : kBlocked;
      if (c.state == kFree) tree.reparent(c.node, id, new_cost + c.distance);
    }
    return id;
  }

 private:
  enum State : unsigned char { kUnknown, kFree, kBlocked };
  struct Candidate {
    double cost;  // cost-to-come of p through this node
    double distance;
    NodeId node;
    State state;
  };
  const core::OccupancyGrid& map_;
  double gamma_;
  double step_;
  std::vector<Candidate> candidates_;
};

}  // namespace

core::Point2 steer(core::Point2 from, core::Point2 to, double step) {
  const double d = core::distance(from, to);
  if (d <= step) return to;
  return from + (step / d) * (to - from);
}

double rrt_star_gamma(double free_area) {
  constexpr double kDim = 2.0;
  return 2.0 * std::pow(1.0 + 1.0 / kDim, 1.0 / kDim) * std::sqrt(free_area / kPi);
}

TreePlanner::TreePlanner(const core::OccupancyGrid& map, const PlannerConfig& config)
    : map_(map), config_(config), tree_(map.width(), map.height()) {
  CGANRRT_CHECK(config.step_size > 0, "step_size must be positive, got " << config.step_size);
  CGANRRT_CHECK(config.goal_radius >= 0,
                "goal_radius must be non-negative, got " << config.goal_radius);
  switch (config.connection) {
    case Connection::kRrt:
      connector_ = std::make_unique<NearestConnector>();
      break;
    case Connection::kRrtStar: {
      const double gamma =
          config.rewire_factor * rrt_star_gamma(static_cast<double>(map.free_cell_count()));
      connector_ = std::make_unique<RewireConnector>(map, gamma, config.step_size);
      break;
    }
  }
}

TreePlanner::~TreePlanner() = default;

PlanResult TreePlanner::solve(const Problem& problem, Sampler& sampler, core::Rng& rng,
                              const Termination& stop) {
  LoopState loop(stop, problem.start, problem.goal);
  PlanResult result;
  tree_.reset(problem.start);
  if (!map_.point_free(problem.start)) {
    result.status = PlanStatus::kInvalidStart;
    result.nodes = tree_.size();
    return result;
  }
  if (!map_.point_free(problem.goal)) {
    result.status = PlanStatus::kInvalidGoal;
    result.nodes = tree_.size();
    return result;
  }

  NodeId goal = kNoNode;
  // A node within the goal radius joins the goal to the tree, or re-parents it when cheaper.
  const auto try_goal = [&](NodeId v) {
    const core::Point2 p = tree_.point(v);
    const double d = core::distance(p, problem.goal);
    if (d > config_.goal_radius || v == goal) return;
    const double c = tree_.cost(v) + d;
    if (goal != kNoNode && c >= tree_.cost(goal)) return;
    if (!map_.segment_free(p, problem.goal)) return;
    if (goal == kNoNode) {
      goal = tree_.add(problem.goal, v, c);
    } else {
      tree_.reparent(goal, v, c);
    }
  };
  const auto record = [&] {
    if (goal != kNoNode) loop.offer(tree_.cost(goal), tree_.size(), result);
  };

  try_goal(0);
  record();
  while (loop.next(tree_.size())) {
    const core::Point2 x = sampler.sample(loop.context(), rng);
    const NodeId nearest = tree_.nearest(x);
    const core::Point2 from = tree_.point(nearest);
    const core::Point2 p = steer(from, x, config_.step_size);
    if (p == from || !map_.segment_free(from, p)) continue;
    try_goal(connector_->connect(tree_, nearest, p));
    record();
  }

  loop.finish(tree_.size(), result);
  if (goal != kNoNode) {
    result.status = PlanStatus::kSolved;
    result.path = tree_.path_to(goal);
    result.length = tree_.cost(goal);
  } else {
    result.status = PlanStatus::kTimeout;
  }
  return result;
}

std::vector<core::Segment> TreePlanner::tree_edges() const {
  std::vector<core::Segment> edges;
  edges.reserve(tree_.size());
  for (NodeId v = 1; v < tree_.size(); ++v) {
    edges.emplace_back(tree_.point(tree_.parent(v)), tree_.point(v));
  }
  return edges;
}

}  // namespace cganrrt::planner
