#pragma once

#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "cganrrt/core/geometry.hpp"
#include "cganrrt/planner/point_index.hpp"

namespace cganrrt::planner {

using NodeId = std::uint32_t;
inline constexpr NodeId kNoNode = std::numeric_limits<NodeId>::max();

// Whether a path of cost `through` improves on a node's `current` cost by more than rounding, the
// test of every rewire. Costs along a branch are sums, so a node that reaches an ancestor's state
// again (a car's goal sample at the goal node, say) can look a hair cheaper than that ancestor by
// rounding alone; re-parenting the ancestor under it would close a cycle in the tree.
inline bool improves(double through, double current) {
  return through < current - 1e-12 * (1.0 + current);
}

// A search tree rooted at the start: positions, parents, costs-to-come and child lists, with a
// spatial index over the positions. Re-parenting keeps every descendant's cost exact.
class Tree {
 public:
  Tree(double width, double height);

  void reset(core::Point2 root);
  NodeId add(core::Point2 p, NodeId parent, double cost);
  // Moves `node` under `new_parent` with cost-to-come `new_cost`, shifting all its descendants.
  void reparent(NodeId node, NodeId new_parent, double new_cost);

  std::size_t size() const { return cost_.size(); }
  core::Point2 point(NodeId n) const { return index_.point(n); }
  NodeId parent(NodeId n) const { return parent_[n]; }
  double cost(NodeId n) const { return cost_[n]; }

  NodeId nearest(core::Point2 q) const { return index_.nearest(q); }
  // The k nodes nearest to q as (squared distance, node) pairs, ascending (PointIndex::nearest_k).
  void nearest_k(core::Point2 q, std::size_t k, std::vector<std::pair<double, NodeId>>& out) const {
    index_.nearest_k(q, k, out);
  }
  // Calls visit(node, squared distance) for every node within distance r of q.
  template <class Visit>
  void for_each_near(core::Point2 q, double r, Visit&& visit) const {
    index_.for_each_within(q, r, visit);
  }

  // Root first, `n` last.
  core::Path path_to(NodeId n) const;

 private:
  void unlink_child(NodeId parent, NodeId child);

  // Structure of arrays: the hot loops (cost lookups of neighbours, the subtree walk after a
  // re-parenting) read only costs and child links, densely packed.
  struct Links {
    NodeId first_child;
    NodeId next_sibling;
  };
  PointIndex index_;
  std::vector<double> cost_;
  std::vector<NodeId> parent_;
  std::vector<Links> links_;
  std::vector<NodeId> queue_;
};

}  // namespace cganrrt::planner
