// Each mutation kind on hand-made trees: the result is valid and is what the thesis describes.
#include <gtest/gtest.h>

#include <map>

#include "btforge/ga/mutation.hpp"
#include "btforge/ga/random_genome.hpp"
#include "ga_fixture.hpp"

namespace btforge::ga {
namespace {

using bt::Node;
using bt::NodeKind;
using testing::tower;

class MutationTest : public ::testing::Test {
 protected:
  // 0 s, 1 f, 2 on(red,target), 3 place(red,target), 4 pick(red,table), 5 press(green,red)
  const std::string base = "s( f( on(red,target) place(red,target) ) pick(red,table) press(green,red) )";
  bt::Tree t = tower().tree(base);
  std::string text() const { return tower().text(t); }
  void expect_valid() const { EXPECT_EQ(t.structure_error(), "") << text(); }
};

TEST_F(MutationTest, AddLeafInsertsAmongTheChildren) {
  ASSERT_TRUE(add_leaf(t, 1, 1, tower().leaf("holding(red)")));
  expect_valid();
  EXPECT_EQ(text(), "s( f( on(red,target) holding(red) place(red,target) ) pick(red,table) press(green,red) )");
  ASSERT_TRUE(add_leaf(t, 0, 3, tower().leaf("hand_empty")));
  EXPECT_EQ(text(),
            "s( f( on(red,target) holding(red) place(red,target) ) pick(red,table) press(green,red) hand_empty )");
  EXPECT_FALSE(add_leaf(t, 2, 0, tower().leaf("hand_empty"))) << "a leaf has no children";
}

TEST_F(MutationTest, AddControlAdoptsTheNodesToItsRight) {
  ASSERT_TRUE(add_control(t, 4, Node::control(NodeKind::Fallback)));
  expect_valid();
  EXPECT_EQ(text(), "s( f( on(red,target) place(red,target) ) f( pick(red,table) press(green,red) ) )");
  t = tower().tree(base);
  ASSERT_TRUE(add_control(t, 3, Node::control(NodeKind::Sequence)));
  EXPECT_EQ(text(), "s( f( on(red,target) s( place(red,target) ) ) pick(red,table) press(green,red) )");
  t = tower().tree(base);
  ASSERT_TRUE(add_control(t, 0, Node::control(NodeKind::Fallback)));
  EXPECT_EQ(text(), "f( " + base + " )") << "at the root it wraps the whole tree";
  expect_valid();
}

TEST_F(MutationTest, AddUpNodeMovesTheRestUpOneLevel) {
  ASSERT_TRUE(add_up_node(t, 3));
  expect_valid();
  EXPECT_EQ(text(), "s( f( on(red,target) ) place(red,target) pick(red,table) press(green,red) )");
  t = tower().tree(base);
  EXPECT_FALSE(add_up_node(t, 4)) << "the root cannot be closed early";
  EXPECT_FALSE(add_up_node(t, 2)) << "a first child would leave its parent empty";
  EXPECT_EQ(text(), base);
}

TEST_F(MutationTest, DeleteLeafWithSiblings) {
  ASSERT_TRUE(delete_leaf(t, 4));
  expect_valid();
  EXPECT_EQ(text(), "s( f( on(red,target) place(red,target) ) press(green,red) )");
  t = tower().tree("s( f( on(red,target) ) pick(red,table) )");
  EXPECT_FALSE(delete_leaf(t, 2)) << "a sole child is the other kind's job";
}

TEST_F(MutationTest, DeleteSoleLeafTakesItsParent) {
  t = tower().tree("s( f( on(red,target) ) pick(red,table) )");
  ASSERT_TRUE(delete_sole_leaf_with_parent(t, 2));
  expect_valid();
  EXPECT_EQ(text(), "s( pick(red,table) )");
  // A chain of sole children goes up to the first ancestor with a sibling.
  t = tower().tree("s( f( s( on(red,target) ) ) pick(red,table) )");
  ASSERT_TRUE(delete_sole_leaf_with_parent(t, 3));
  EXPECT_EQ(text(), "s( pick(red,table) )");
  // Never the root.
  t = tower().tree("s( f( on(red,target) ) )");
  EXPECT_FALSE(delete_sole_leaf_with_parent(t, 2));
  t = tower().tree(base);
  EXPECT_FALSE(delete_sole_leaf_with_parent(t, 4)) << "pick has siblings";
}

TEST_F(MutationTest, DeleteControlLetsTheParentAdoptItsChildren) {
  ASSERT_TRUE(delete_control(t, 1));
  expect_valid();
  EXPECT_EQ(text(), "s( on(red,target) place(red,target) pick(red,table) press(green,red) )");
  t = tower().tree(base);
  EXPECT_FALSE(delete_control(t, 0)) << "a root with several children has no one to adopt them";
  t = tower().tree("s( f( on(red,target) place(red,target) ) )");
  ASSERT_TRUE(delete_control(t, 0));
  EXPECT_EQ(text(), "f( on(red,target) place(red,target) )");
}

TEST_F(MutationTest, DeleteUpNodeAdoptsTheRightSiblings) {
  ASSERT_TRUE(delete_up_node(t, 1));
  expect_valid();
  EXPECT_EQ(text(), "s( f( on(red,target) place(red,target) pick(red,table) press(green,red) ) )");
  t = tower().tree("s( pick(red,table) f( on(red,target) place(red,target) ) )");
  EXPECT_FALSE(delete_up_node(t, 2)) << "a last child has no right siblings";
  EXPECT_FALSE(delete_up_node(t, 0)) << "the root's up-node stays";
}

// Deleting the parent's up-node again restores the tree when the parent was a last child (else
// the parent would also adopt the siblings it had before).
TEST_F(MutationTest, UpNodeAddAndDeleteAreInverses) {
  Rng rng(5);
  const GeneSet genes = tower().genes();
  int checked = 0;
  for (int k = 0; k < 500; ++k) {
    const bt::Tree original = random_genome(genes, {2 + static_cast<int>(rng.below(12)), 0.5, 1000}, rng);
    for (std::int32_t i = 1; i < static_cast<std::int32_t>(original.size()); ++i) {
      bt::Tree x = original;
      const std::int32_t p = x.parent(i);
      if (p <= 0 || p + x[p].size != x.parent(p) + x[x.parent(p)].size) continue;
      if (!add_up_node(x, i)) continue;
      ASSERT_EQ(x.structure_error(), "");
      ASSERT_TRUE(delete_up_node(x, p));
      ASSERT_EQ(x, original);
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
}

TEST_F(MutationTest, SwitchLeafToAnotherLeaf) {
  ASSERT_TRUE(switch_leaf(t, 4, tower().leaf("pick(green,table)")));
  expect_valid();
  EXPECT_EQ(text(), "s( f( on(red,target) place(red,target) ) pick(green,table) press(green,red) )");
  ASSERT_TRUE(switch_leaf(t, 4, tower().leaf("holding(blue)")));
  EXPECT_EQ(text(), "s( f( on(red,target) place(red,target) ) holding(blue) press(green,red) )");
  EXPECT_FALSE(switch_leaf(t, 4, tower().leaf("holding(blue)"))) << "the same leaf is no mutation";
  EXPECT_FALSE(switch_leaf(t, 1, tower().leaf("holding(blue)"))) << "node 1 is a control node";
}

TEST_F(MutationTest, SwitchControlType) {
  ASSERT_TRUE(switch_control_type(t, 0, Node::control(NodeKind::Fallback)));
  expect_valid();
  EXPECT_EQ(text(), "f( f( on(red,target) place(red,target) ) pick(red,table) press(green,red) )");
  ASSERT_TRUE(switch_control_type(t, 1, Node::control(NodeKind::Parallel, 2)));
  EXPECT_EQ(text(), "f( p2( on(red,target) place(red,target) ) pick(red,table) press(green,red) )");
  // A threshold above the child count is clamped.
  t = tower().tree("s( f( on(red,target) place(red,target) ) pick(red,table) )");
  ASSERT_TRUE(switch_control_type(t, 1, Node::control(NodeKind::Parallel, 5)));
  EXPECT_EQ(text(), "s( p2( on(red,target) place(red,target) ) pick(red,table) )");
}

TEST_F(MutationTest, SwitchLeafToControlAdoptsItAndANewLeaf) {
  // An action goes last (a new leaf before it, e.g. its precondition) ...
  ASSERT_TRUE(switch_leaf_to_control(t, 4, Node::control(NodeKind::Fallback), tower().leaf("holding(red)")));
  expect_valid();
  EXPECT_EQ(text(), "s( f( on(red,target) place(red,target) ) f( holding(red) pick(red,table) ) press(green,red) )");
  // ... a condition goes first, followed by the new action.
  t = tower().tree(base);
  ASSERT_TRUE(switch_leaf_to_control(t, 2, Node::control(NodeKind::Sequence), tower().leaf("pick(red,table)")));
  EXPECT_EQ(text(), "s( f( s( on(red,target) pick(red,table) ) place(red,target) ) pick(red,table) press(green,red) )");
}

TEST_F(MutationTest, SwitchControlToLeafHandsTheChildrenToTheParent) {
  ASSERT_TRUE(switch_control_to_leaf(t, 1, tower().leaf("clear(red)")));
  expect_valid();
  EXPECT_EQ(text(), "s( clear(red) on(red,target) place(red,target) pick(red,table) press(green,red) )");
  t = tower().tree(base);
  EXPECT_FALSE(switch_control_to_leaf(t, 0, tower().leaf("clear(red)"))) << "the root stays a control node";
}

TEST_F(MutationTest, DeletingAChildClampsAParallelThreshold) {
  t = tower().tree("s( p2( on(red,target) place(red,target) ) pick(red,table) )");
  ASSERT_TRUE(delete_leaf(t, 2));
  expect_valid();
  EXPECT_EQ(text(), "s( p1( place(red,target) ) pick(red,table) )");
}

TEST_F(MutationTest, InsertGuardedActionPutsThePairWhereAsked) {
  ASSERT_TRUE(insert_guarded_action(t, 0, 0, Node::control(NodeKind::Sequence), tower().leaf("pressed(green)"),
                                    tower().leaf("pick(blue,table)")));
  expect_valid();
  EXPECT_EQ(text(),
            "s( s( pressed(green) pick(blue,table) ) f( on(red,target) place(red,target) ) pick(red,table) "
            "press(green,red) )");
  EXPECT_FALSE(insert_guarded_action(t, 3, 0, Node::control(NodeKind::Sequence), tower().leaf("hand_empty"),
                                     tower().leaf("pick(red,table)")))
      << "a leaf has no children";
  EXPECT_FALSE(insert_guarded_action(t, 0, 0, Node::control(NodeKind::Sequence), tower().leaf("hand_empty"),
                                     tower().leaf("hand_empty")))
      << "the second child is an action";
}

TEST_F(MutationTest, ReplaceSubtreeSplicesAnyTreeButNotAtTheRoot) {
  ASSERT_TRUE(replace_subtree(t, 1, tower().tree("f( holding(red) place(red,target) )")));
  expect_valid();
  EXPECT_EQ(text(), "s( f( holding(red) place(red,target) ) pick(red,table) press(green,red) )");
  ASSERT_TRUE(replace_subtree(t, 1, bt::Tree::make_leaf(tower().leaf("hand_empty"))));
  EXPECT_EQ(text(), "s( hand_empty pick(red,table) press(green,red) )");
  EXPECT_FALSE(replace_subtree(t, 0, tower().tree("f( holding(red) )")));
}

TEST_F(MutationTest, SameKindSwitchKeepsConditionsAndActions) {
  Rng rng(5);
  const GeneSet genes = tower().genes();
  MutationSettings only_switch;
  only_switch.p_add = 0.0;
  only_switch.p_delete = 0.0;
  only_switch.p_control = 0.0;
  only_switch.switch_same_kind = true;
  const bt::Tree two = tower().tree("f( on(red,target) pick(red,table) )");
  int leaf_switches = 0;
  for (int k = 0; k < 300; ++k) {
    const Mutant m = mutate(two, genes, only_switch, rng);
    ASSERT_TRUE(m.ok);
    if (m.kind != MutationKind::SwitchLeaf) continue;
    ++leaf_switches;
    EXPECT_EQ(m.tree[1].kind, NodeKind::Condition) << tower().text(m.tree);
    EXPECT_EQ(m.tree[2].kind, NodeKind::Action) << tower().text(m.tree);
  }
  EXPECT_GT(leaf_switches, 100);
}

TEST_F(MutationTest, FrontPutsTheGuardedActionFirst) {
  Rng rng(8);
  const GeneSet genes = tower().genes();
  MutationSettings s;
  s.p_guarded = 1.0;
  s.p_front = 1.0;
  const bt::Tree flat = tower().tree("f( place(red,target) pick(red,table) )");
  for (int k = 0; k < 100; ++k) {
    const Mutant m = mutate(flat, genes, s, rng);
    ASSERT_TRUE(m.ok);
    ASSERT_EQ(m.kind, MutationKind::InsertGuardedAction);
    ASSERT_EQ(m.tree.size(), 6u);
    EXPECT_TRUE(bt::is_control(m.tree[1].kind)) << tower().text(m.tree);
    EXPECT_EQ(m.tree[2].kind, NodeKind::Condition) << tower().text(m.tree);
    EXPECT_EQ(m.tree[3].kind, NodeKind::Action) << tower().text(m.tree);
  }
}

TEST_F(MutationTest, AnObservedGuardIsAConditionTheParentsEpisodeMadeTrue) {
  Rng rng(9);
  const GeneSet genes = tower().genes();
  MutationSettings s;
  s.p_guarded = 1.0;
  s.p_front = 1.0;
  s.p_observed = 1.0;
  const bt::Tree flat = tower().tree("f( place(red,target) pick(red,table) )");
  const bt::Node made = tower().tree("on(red,target)")[0];
  int asked = 0;
  s.made_true = [&](const bt::Tree& parent) {
    EXPECT_EQ(parent, flat);
    ++asked;
    return std::vector<bt::Node>{made};
  };
  for (int k = 0; k < 50; ++k) {
    const Mutant m = mutate(flat, genes, s, rng);
    ASSERT_EQ(m.kind, MutationKind::InsertGuardedAction);
    EXPECT_EQ(m.tree[2], made) << tower().text(m.tree);
  }
  EXPECT_EQ(asked, 50);
  // Nothing made true: a random condition, as without the setting.
  s.made_true = [](const bt::Tree&) { return std::vector<bt::Node>{}; };
  int others = 0;
  for (int k = 0; k < 50; ++k) others += mutate(flat, genes, s, rng).tree[2] != made;
  EXPECT_GT(others, 40);
}

TEST_F(MutationTest, GuardedActionAlternatesWithItsParent) {
  Rng rng(12);
  const GeneSet genes = tower().genes();
  MutationSettings s;
  s.p_guarded = 1.0;
  s.p_front = 1.0;
  for (const char* root : {"f( place(red,target) pick(red,table) )", "s( place(red,target) pick(red,table) )"}) {
    const bt::Tree parent = tower().tree(root);
    const NodeKind want = parent[0].kind == NodeKind::Fallback ? NodeKind::Sequence : NodeKind::Fallback;
    for (int k = 0; k < 50; ++k) {
      const Mutant m = mutate(parent, genes, s, rng);
      ASSERT_TRUE(m.ok);
      EXPECT_EQ(m.tree[1].kind, want) << tower().text(m.tree);
    }
  }
}

TEST_F(MutationTest, DeleteSubtreeTakesAWholeBranchAndHoistTakesItsParentsPlace) {
  const bt::Tree parent = tower().tree("s( f( on(red,target) s( hand_empty pick(red,table) ) ) place(red,target) )");
  bt::Tree t = parent;
  ASSERT_TRUE(delete_subtree(t, 1));
  EXPECT_EQ(tower().text(t), "s( place(red,target) )");
  t = parent;
  EXPECT_FALSE(delete_subtree(t, 0)) << "never the root";
  t = tower().tree("s( f( on(red,target) ) pick(red,table) )");
  EXPECT_FALSE(delete_subtree(t, 2)) << "a control node keeps a child";
  t = parent;
  ASSERT_TRUE(hoist_subtree(t, 3));  // s( hand_empty pick ) takes the place of f( on s(...) )
  EXPECT_EQ(tower().text(t), "s( s( hand_empty pick(red,table) ) place(red,target) )");
  t = parent;
  ASSERT_TRUE(hoist_subtree(t, 1));  // a child of the root becomes the root
  EXPECT_EQ(tower().text(t), "f( on(red,target) s( hand_empty pick(red,table) ) )");
  t = parent;
  EXPECT_FALSE(hoist_subtree(t, 6)) << "a leaf never becomes the root";
  EXPECT_EQ(t, parent);
}

TEST_F(MutationTest, MutateKindAppliesExactlyThatKind) {
  Rng rng(3);
  const GeneSet genes = tower().genes();
  for (int k = 0; k < kMutationKinds; ++k) {
    const auto kind = static_cast<MutationKind>(k);
    const bt::Tree parent =
        kind == MutationKind::DeleteSoleLeafWithParent ? tower().tree("s( f( on(red,target) ) pick(red,table) )") : t;
    auto m = mutate_kind(parent, kind, genes, rng);
    ASSERT_TRUE(m.has_value()) << to_string(kind) << " applies somewhere in " << tower().text(parent);
    EXPECT_EQ(m->structure_error(), "") << to_string(kind);
    EXPECT_NE(*m, parent) << to_string(kind);
  }
  const int delta_add =
      static_cast<int>(mutate_kind(t, MutationKind::AddLeaf, genes, rng)->size()) - static_cast<int>(t.size());
  EXPECT_EQ(delta_add, 1);
}

TEST_F(MutationTest, ThousandsOfMutationsAreValidAndNew) {
  Rng rng(11);
  const GeneSet genes = tower().genes({"s", "f", "p", "p2", "sm", "fm"});
  std::map<MutationKind, int> seen;
  bt::Tree current = tower().solution();
  MutationSettings settings;
  settings.p_guarded = 0.1;
  settings.p_subtree = 0.1;
  settings.p_front = 0.5;
  settings.p_prune = 0.1;
  for (int k = 0; k < 20000; ++k) {
    if (k % 200 == 0) current = random_genome(genes, {2 + static_cast<int>(rng.below(15)), 0.5, 1000}, rng);
    const Mutant m = mutate(current, genes, settings, rng);
    ASSERT_TRUE(m.ok);
    ASSERT_EQ(m.tree.structure_error(), "") << tower().text(current) << " --" << to_string(m.kind) << "--> ?";
    ASSERT_NE(m.tree, current);
    // Text round trip: the mutant is a tree the genome codec accepts.
    ASSERT_EQ(tower().tree(tower().text(m.tree)), m.tree);
    ++seen[m.kind];
    current = m.tree.size() > 60 ? tower().solution() : m.tree;
  }
  for (int k = 0; k < kMutationKinds; ++k)
    EXPECT_GT(seen[static_cast<MutationKind>(k)], 0) << to_string(static_cast<MutationKind>(k)) << " never drawn";
}

TEST_F(MutationTest, AFlatteningPruneMergesANestedSameKindControlIntoItsParent) {
  Rng rng(3);
  const GeneSet genes = tower().genes();
  MutationSettings settings;
  settings.p_prune = 1.0;
  settings.prune_flattens = true;
  const bt::Tree nested =
      tower().tree("s( f( on(red,target) f( place(red,target) pick(red,table) ) ) pressed(green) )");
  const bt::Tree merged = tower().tree("s( f( on(red,target) place(red,target) pick(red,table) ) pressed(green) )");
  int merges = 0;
  for (int k = 0; k < 300; ++k) {
    const Mutant m = mutate(nested, genes, settings, rng);
    ASSERT_TRUE(m.ok);
    if (m.kind != MutationKind::DeleteControl) continue;
    EXPECT_EQ(m.tree, merged) << tower().text(m.tree);
    ++merges;
  }
  EXPECT_GT(merges, 60);  // a third of the draws
  EXPECT_LT(merges, 140);
  // A Fallback under a Sequence ticks otherwise than in its parent's place: never merged.
  const bt::Tree alternating = tower().tree("s( f( on(red,target) place(red,target) ) pressed(green) )");
  for (int k = 0; k < 100; ++k) EXPECT_NE(mutate(alternating, genes, settings, rng).kind, MutationKind::DeleteControl);
  settings.prune_flattens = false;
  for (int k = 0; k < 100; ++k) EXPECT_NE(mutate(nested, genes, settings, rng).kind, MutationKind::DeleteControl);
}

TEST_F(MutationTest, ProbabilitiesChooseTheOperation) {
  Rng rng(2);
  const GeneSet genes = tower().genes();
  MutationSettings only_add;
  only_add.p_add = 1.0;
  only_add.p_delete = 0.0;
  MutationSettings only_delete;
  only_delete.p_add = 0.0;
  only_delete.p_delete = 1.0;
  for (int k = 0; k < 300; ++k) {
    const Mutant a = mutate(t, genes, only_add, rng);
    ASSERT_TRUE(a.ok);
    EXPECT_TRUE(a.kind == MutationKind::AddLeaf || a.kind == MutationKind::AddControl ||
                a.kind == MutationKind::AddUpNode);
    const Mutant d = mutate(t, genes, only_delete, rng);
    ASSERT_TRUE(d.ok);
    EXPECT_TRUE(d.kind == MutationKind::DeleteLeaf || d.kind == MutationKind::DeleteSoleLeafWithParent ||
                d.kind == MutationKind::DeleteControl || d.kind == MutationKind::DeleteUpNode);
  }
}

TEST_F(MutationTest, RootSwitchIsAlwaysATypeSwitch) {
  Rng rng(9);
  const GeneSet genes = tower().genes();
  MutationSettings only_switch;
  only_switch.p_add = 0.0;
  only_switch.p_delete = 0.0;
  only_switch.p_control = 0.0;  // would make every non-root control node a leaf
  bt::Tree two = tower().tree("s( pick(red,table) )");
  int root_switches = 0;
  for (int k = 0; k < 200; ++k) {
    const Mutant m = mutate(two, genes, only_switch, rng);
    ASSERT_TRUE(m.ok);
    ASSERT_TRUE(bt::is_control(m.tree[0].kind));
    if (m.kind == MutationKind::SwitchControlType) {
      ++root_switches;
      EXPECT_EQ(tower().text(m.tree), "f( pick(red,table) )");
    }
  }
  EXPECT_GT(root_switches, 50);
}

TEST_F(MutationTest, AcceptCanRejectCandidates) {
  Rng rng(4);
  const GeneSet genes = tower().genes();
  const Mutant m = mutate(t, genes, MutationSettings{}, rng, [](const bt::Tree&) { return false; });
  EXPECT_FALSE(m.ok);
  EXPECT_EQ(m.tree, t);
}

}  // namespace
}  // namespace btforge::ga
