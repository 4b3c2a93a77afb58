#include "cganrrt/planner/tree.hpp"

#include <gtest/gtest.h>

#include "cganrrt/core/rng.hpp"

namespace cganrrt::planner {
namespace {

bool is_descendant(const Tree& tree, NodeId v, NodeId ancestor) {
  for (; v != kNoNode; v = tree.parent(v)) {
    if (v == ancestor) return true;
  }
  return false;
}

// Random trees with random re-parentings: every cost stays the parent's cost plus the edge, and
// every node stays reachable from the root, whatever the order of the subtree walk.
TEST(Tree, ReparentKeepsEveryDescendantCostExact) {
  core::Rng rng(11);
  Tree tree(64, 64);
  for (int round = 0; round < 3; ++round) {
    tree.reset({rng.uniform(0, 64), rng.uniform(0, 64)});
    for (int i = 0; i < 3000; ++i) {
      const core::Point2 p{rng.uniform(0, 64), rng.uniform(0, 64)};
      if (i % 3 != 0 || tree.size() < 3) {
        const auto parent = static_cast<NodeId>(rng.below(tree.size()));
        tree.add(p, parent, tree.cost(parent) + core::distance(tree.point(parent), p));
        continue;
      }
      const auto node = static_cast<NodeId>(1 + rng.below(tree.size() - 1));
      const auto to = static_cast<NodeId>(rng.below(tree.size()));
      if (is_descendant(tree, to, node)) continue;
      tree.reparent(node, to, tree.cost(to) + core::distance(tree.point(to), tree.point(node)));
    }
    for (NodeId v = 1; v < tree.size(); ++v) {
      const NodeId u = tree.parent(v);
      ASSERT_NE(u, kNoNode);
      ASSERT_NEAR(tree.cost(v), tree.cost(u) + core::distance(tree.point(u), tree.point(v)), 1e-9);
      ASSERT_EQ(tree.path_to(v).front(), tree.point(0));
    }
  }
}

// A rewire needs a real gain: the costs of a car run in which a node at its ancestor's state
// looked cheaper by one rounding step (re-parenting that ancestor under it closed a cycle) are no
// improvement, while the smallest gain a 2-D RRT* run rewired by (6e-8 px) still is.
TEST(Tree, ARewireNeedsMoreThanRounding) {
  EXPECT_FALSE(improves(49.836117511675013, 49.836117511675027));
  EXPECT_FALSE(improves(2.0, 2.0));
  EXPECT_FALSE(improves(3.0, 2.0));
  EXPECT_TRUE(improves(421.16343421508304, 421.16343427889024));
  EXPECT_TRUE(improves(1.0, 2.0));
  EXPECT_TRUE(improves(0.0, 1e-9));
}

}  // namespace
}  // namespace cganrrt::planner
