#pragma once

// A tree of a state space's states with the two queries the tree planner asks of it: the node to
// extend toward a sample, and the nodes whose edge to a state can be short enough to rewire.
// PointTree answers them exactly from the tree's spatial index; CarTree through lower bounds
// that prune most curve computations (CarSpace::bound), over nodes indexed by position within
// heading bins.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "cganrrt/planner/point_index.hpp"
#include "cganrrt/planner/state_space.hpp"
#include "cganrrt/planner/tree.hpp"

namespace cganrrt::planner {

class PointTree {
 public:
  using State = core::Point2;
  using Edge = Line;

  PointTree(const PointSpace& /*space*/, int width, int height) : tree_(width, height) {}

  void reset(State root) { tree_.reset(root); }
  NodeId add(State s, NodeId parent, double cost, const Edge& /*edge*/) {
    return tree_.add(s, parent, cost);
  }
  void reparent(NodeId v, NodeId parent, double cost, const Edge& /*edge*/) {
    tree_.reparent(v, parent, cost);
  }
  State state(NodeId v) const { return tree_.point(v); }
  // The edge from v's parent to v.
  Edge edge_to(NodeId v) const { return PointSpace::edge(tree_.point(tree_.parent(v)), state(v)); }
  const Tree& tree() const { return tree_; }

  // The nearest node, and the edge from it to q.
  NodeId nearest(State q, Edge& to_q) const {
    const NodeId v = tree_.nearest(q);
    to_q = PointSpace::edge(tree_.point(v), q);
    return v;
  }
  // Calls visit(node, bound) for every node within `radius` of q, the bound being the distance.
  template <class Visit>
  void for_each_near(State q, double radius, Visit&& visit) const {
    tree_.for_each_near(q, radius, [&](NodeId v, double d2) { visit(v, std::sqrt(d2)); });
  }

 private:
  Tree tree_;
};

class CarTree {
 public:
  using State = Pose2;
  using Edge = Curve;
  static constexpr int kHeadingBins = 16;
  // nearest() takes the shortest curve among this many nodes nearest in the plane (all of them in
  // a smaller tree): an exact nearest would scan most of the tree for a car with a wide turning
  // circle, whose curves to a sample of another heading are long.
  static constexpr std::size_t kNearestCandidates = 32;

  // `space` must outlive this.
  CarTree(const CarSpace& space, int width, int height);

  void reset(const State& root);
  NodeId add(const State& s, NodeId parent, double cost, const Edge& edge);
  void reparent(NodeId v, NodeId parent, double cost, const Edge& edge) {
    tree_.reparent(v, parent, cost);
    curve_[v] = edge;
  }
  State state(NodeId v) const { return {tree_.point(v).x, tree_.point(v).y, yaw_[v]}; }
  const Edge& edge_to(NodeId v) const { return curve_[v]; }
  const Tree& tree() const { return tree_; }

  // The node with the shortest curve to q among the kNearestCandidates nearest in the plane, and
  // that curve.
  NodeId nearest(const State& q, Edge& to_q) const;
  // Calls visit(node, bound) for every node whose curve to q or from q can be at most `radius`
  // long (CarSpace::bound): only the bins whose heading bound is within the radius are visited.
  template <class Visit>
  void for_each_near(const State& q, double radius, Visit&& visit) const {
    // The bins by their heading bound: the smallest turn from q's heading into the bin's range.
    std::array<std::pair<double, int>, kHeadingBins> order;
    for (int b = 0; b < kHeadingBins; ++b) order[b] = {bin_bound(q.yaw, b), b};
    std::sort(order.begin(), order.end());
    for (const auto& [bin_bound, b] : order) {
      if (bin_bound > radius) break;
      const Bin& bin = bins_[b];
      bin.index.for_each_within(q.point(), radius, [&](std::uint32_t local, double d2) {
        const NodeId v = bin.nodes[local];
        const double lower = std::max(std::sqrt(d2), space_.heading_bound(yaw_[v], q.yaw));
        if (lower <= radius) visit(v, lower);
      });
    }
  }

 private:
  // The nodes of one heading bin, by position.
  struct Bin {
    PointIndex index;
    std::vector<NodeId> nodes;  // by the index's ids
  };
  static int bin_of(double yaw);
  // The least arc to turn from `yaw` into bin b's headings.
  double bin_bound(double yaw, int b) const;

  const CarSpace& space_;
  Tree tree_;
  std::vector<double> yaw_;
  std::vector<Curve> curve_;  // from the parent to each node
  std::vector<Bin> bins_;
  mutable std::vector<std::pair<double, NodeId>> bounded_;  // nearest()'s candidates
};

}  // namespace cganrrt::planner
