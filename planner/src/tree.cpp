#include "cganrrt/planner/tree.hpp"

#include <algorithm>
#include <cassert>

#include "cganrrt/core/error.hpp"

namespace cganrrt::planner {

Tree::Tree(double width, double height) : index_(width, height, 2.0) {}

void Tree::reset(core::Point2 root) {
  index_.clear();
  nodes_.clear();
  add(root, kNoNode, 0.0);
}

NodeId Tree::add(core::Point2 p, NodeId parent, double cost) {
  const NodeId id = index_.insert(p);
  NodeId sibling = kNoNode;
  if (parent != kNoNode) {
    sibling = nodes_[parent].first_child;
    nodes_[parent].first_child = id;
  }
  nodes_.push_back({cost, parent, kNoNode, sibling});
  return id;
}

void Tree::unlink_child(NodeId parent, NodeId child) {
  NodeId* link = &nodes_[parent].first_child;
  while (*link != child) {
    assert(*link != kNoNode);
    link = &nodes_[*link].next_sibling;
  }
  *link = nodes_[child].next_sibling;
  nodes_[child].next_sibling = kNoNode;
}

void Tree::reparent(NodeId node, NodeId new_parent, double new_cost) {
  assert(node != 0 && new_parent != kNoNode);
  unlink_child(nodes_[node].parent, node);
  Node& n = nodes_[node];
  n.parent = new_parent;
  n.next_sibling = nodes_[new_parent].first_child;
  nodes_[new_parent].first_child = node;
  const double delta = new_cost - n.cost;
  n.cost = new_cost;
  // Depth-first over the subtree with an explicit stack; each node is pushed once, so a stack as
  // large as the tree never overflows.
  if (stack_.size() < nodes_.size()) stack_.resize(nodes_.size() + nodes_.size() / 2);
  Node* const nodes = nodes_.data();
  NodeId* const stack = stack_.data();
  std::size_t top = 0;
  for (NodeId c = n.first_child; c != kNoNode; c = nodes[c].next_sibling) stack[top++] = c;
  while (top > 0) {
    Node& d = nodes[stack[--top]];
    d.cost += delta;
    for (NodeId c = d.first_child; c != kNoNode; c = nodes[c].next_sibling) stack[top++] = c;
  }
}

core::Path Tree::path_to(NodeId n) const {
  core::Path path;
  for (NodeId v = n; v != kNoNode; v = nodes_[v].parent) path.push_back(point(v));
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace cganrrt::planner
