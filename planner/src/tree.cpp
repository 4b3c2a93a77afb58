#include "cganrrt/planner/tree.hpp"

#include <algorithm>
#include <cassert>

#include "cganrrt/core/error.hpp"

namespace cganrrt::planner {

Tree::Tree(double width, double height) : index_(width, height, 2.0) {}

void Tree::reset(core::Point2 root) {
  index_.clear();
  parent_.clear();
  first_child_.clear();
  next_sibling_.clear();
  cost_.clear();
  add(root, kNoNode, 0.0);
}

NodeId Tree::add(core::Point2 p, NodeId parent, double cost) {
  const NodeId id = index_.insert(p);
  parent_.push_back(parent);
  first_child_.push_back(kNoNode);
  cost_.push_back(cost);
  if (parent != kNoNode) {
    next_sibling_.push_back(first_child_[parent]);
    first_child_[parent] = id;
  } else {
    next_sibling_.push_back(kNoNode);
  }
  return id;
}

void Tree::unlink_child(NodeId parent, NodeId child) {
  NodeId* link = &first_child_[parent];
  while (*link != child) {
    assert(*link != kNoNode);
    link = &next_sibling_[*link];
  }
  *link = next_sibling_[child];
  next_sibling_[child] = kNoNode;
}

void Tree::reparent(NodeId node, NodeId new_parent, double new_cost) {
  assert(node != 0 && new_parent != kNoNode);
  unlink_child(parent_[node], node);
  parent_[node] = new_parent;
  next_sibling_[node] = first_child_[new_parent];
  first_child_[new_parent] = node;
  const double delta = new_cost - cost_[node];
  cost_[node] = new_cost;
  stack_.clear();
  for (NodeId c = first_child_[node]; c != kNoNode; c = next_sibling_[c]) stack_.push_back(c);
  while (!stack_.empty()) {
    const NodeId n = stack_.back();
    stack_.pop_back();
    cost_[n] += delta;
    for (NodeId c = first_child_[n]; c != kNoNode; c = next_sibling_[c]) stack_.push_back(c);
  }
}

core::Path Tree::path_to(NodeId n) const {
  core::Path path;
  for (NodeId v = n; v != kNoNode; v = parent_[v]) path.push_back(point(v));
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace cganrrt::planner
