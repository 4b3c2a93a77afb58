#include "cganrrt/planner/tree.hpp"

#include <algorithm>
#include <cassert>

#include "cganrrt/core/error.hpp"

namespace cganrrt::planner {

Tree::Tree(double width, double height) : index_(width, height, 2.0) {}

void Tree::reset(core::Point2 root) {
  index_.clear();
  cost_.clear();
  parent_.clear();
  links_.clear();
  add(root, kNoNode, 0.0);
}

NodeId Tree::add(core::Point2 p, NodeId parent, double cost) {
  const NodeId id = index_.insert(p);
  NodeId sibling = kNoNode;
  if (parent != kNoNode) {
    sibling = links_[parent].first_child;
    links_[parent].first_child = id;
  }
  cost_.push_back(cost);
  parent_.push_back(parent);
  links_.push_back({kNoNode, sibling});
  return id;
}

void Tree::unlink_child(NodeId parent, NodeId child) {
  NodeId* link = &links_[parent].first_child;
  while (*link != child) {
    assert(*link != kNoNode);
    link = &links_[*link].next_sibling;
  }
  *link = links_[child].next_sibling;
  links_[child].next_sibling = kNoNode;
}

void Tree::reparent(NodeId node, NodeId new_parent, double new_cost) {
  assert(node != 0 && new_parent != kNoNode);
  unlink_child(parent_[node], node);
  parent_[node] = new_parent;
  links_[node].next_sibling = links_[new_parent].first_child;
  links_[new_parent].first_child = node;
  const double delta = new_cost - cost_[node];
  cost_[node] = new_cost;
  // Every descendant's cost shifts by the same delta, so the order of the walk is free: a FIFO
  // queue fed with first children and next siblings, prefetching each node as it is queued, keeps
  // many loads in flight instead of one pointer chase at a time. Each descendant is queued once
  // (as its parent's first child or its elder sibling's next), so a queue as large as the tree
  // never overflows.
  if (queue_.size() < size()) queue_.resize(size() + size() / 2);
  double* const cost = cost_.data();
  const Links* const links = links_.data();
  NodeId* const queue = queue_.data();
  std::size_t head = 0;
  std::size_t tail = 0;
  const auto push = [&](NodeId v) {
    if (v == kNoNode) return;
    __builtin_prefetch(&links[v]);
    __builtin_prefetch(&cost[v], 1);
    queue[tail++] = v;
  };
  push(links[node].first_child);
  while (head < tail) {
    const NodeId v = queue[head++];
    cost[v] += delta;
    push(links[v].first_child);
    push(links[v].next_sibling);
  }
}

core::Path Tree::path_to(NodeId n) const {
  core::Path path;
  for (NodeId v = n; v != kNoNode; v = parent_[v]) path.push_back(point(v));
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace cganrrt::planner
