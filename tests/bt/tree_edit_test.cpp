// bt::Tree keeps its invariants: the one raw edit (edit_nodes) is checked and undone when it
// leaves an inconsistent tree.
#include <gtest/gtest.h>

#include "btforge/bt/tree.hpp"

namespace btforge::bt {
namespace {

Tree two_leaf_parallel(std::int32_t threshold) {
  return Tree::make_control(NodeKind::Parallel, {Tree::make_leaf(Node::condition(0)), Tree::make_leaf(Node::action(0))},
                            threshold);
}

TEST(TreeEdit, AConsistentEditIsKept) {
  Tree t = two_leaf_parallel(2);
  ASSERT_TRUE(t.edit_nodes([](std::vector<Node>& n) { n[1] = Node::condition(3); }));
  EXPECT_EQ(t[1].leaf, 3);
  EXPECT_TRUE(t.structure_error().empty());
}

TEST(TreeEdit, AnInconsistentEditIsUndone) {
  Tree t = two_leaf_parallel(2);
  const Tree before = t;
  // Sizes that no longer add up, a size of 0 among them.
  EXPECT_FALSE(t.edit_nodes([](std::vector<Node>& n) { n[0].size = 7; }));
  EXPECT_EQ(t, before);
  EXPECT_FALSE(t.edit_nodes([](std::vector<Node>& n) { n[1].size = 0; }));
  EXPECT_EQ(t, before);
  // A control node left without children.
  EXPECT_FALSE(t.edit_nodes([](std::vector<Node>& n) { n.push_back(Node::control(NodeKind::Sequence)); }));
  EXPECT_EQ(t, before);
}

TEST(TreeEdit, ParallelThresholdsAreClampedToTheChildCount) {
  Tree t = two_leaf_parallel(2);
  // Dropping the last child leaves p2( with one child: clamped to p1(.
  ASSERT_TRUE(t.edit_nodes([](std::vector<Node>& n) {
    n.pop_back();
    n[0].size = 2;
  }));
  EXPECT_EQ(t[0].threshold, 1);
  Tree all = two_leaf_parallel(0);  // p( (all children) is not a count: unchanged
  all.clamp_parallel_thresholds();
  EXPECT_EQ(all[0].threshold, 0);
}

}  // namespace
}  // namespace btforge::bt
