// Trees stay small: no control node with a single child, no duplicate subtrees, and
// no alternative that can never apply. Checked on every must-solve domain and on random
// Blocksworld instances.
#include <gtest/gtest.h>

#include <set>

#include "tests/support/blocksworld_gen.hpp"
#include "btforge/planner/analysis/analysis.hpp"
#include "btforge/planner/pabt/expansion.hpp"
#include "btforge/planner/pabt/pabt.hpp"
#include "planner_fixture.hpp"
#include "tests/common/param_name.hpp"

namespace btforge::planner {
namespace {

using bt::NodeKind;

// Every problem found in `tree`, as text (empty list when the tree is fine).
std::vector<std::string> shape_problems(const bt::Tree& tree, const Analysis& a) {
  std::vector<std::string> out;
  const auto& g = a.grounded();
  const auto& n = tree.nodes();
  if (std::string e = tree.structure_error(); !e.empty()) out.push_back(e);
  std::vector<model::LiteralId> ppa_stack;  // literals of the PPA fallbacks above, by depth
  std::vector<std::int32_t> ends;
  for (std::int32_t i = 0; i < static_cast<std::int32_t>(n.size()); ++i) {
    while (!ends.empty() && ends.back() <= i) {
      ends.pop_back();
      ppa_stack.pop_back();
    }
    const std::string at = "node " + std::to_string(i) + ": ";
    model::LiteralId here = -1;
    if (bt::is_control(n[i].kind)) {
      const auto kids = tree.children(i);
      if (kids.size() < 2) out.push_back(at + "control node with a single child");
      for (std::size_t x = 0; x < kids.size(); ++x)
        for (std::size_t y = x + 1; y < kids.size(); ++y)
          if (tree.subtree(kids[x]) == tree.subtree(kids[y])) out.push_back(at + "two identical children");
      here = guarded_literal(tree, g, i);
      if (here >= 0 && n[i].kind == NodeKind::Fallback) {
        // A PPA: a nested PPA for the same literal would be an expansion cycle.
        for (model::LiteralId up : ppa_stack)
          if (up == here)
            out.push_back(at + "fallback for " + g.literal_name(here) + " inside one for the same literal");
        // Each alternative: an action that adds the literal and can apply (usable: reachable,
        // preconditions not mutex with each other).
        std::set<bt::LeafId> actions;
        for (std::size_t c = 1; c < kids.size(); ++c) {
          const std::int32_t k = kids[c];
          const std::int32_t act = n[k].kind == NodeKind::Action ? k : tree.children(k).back();
          if (!actions.insert(n[act].leaf).second) out.push_back(at + "the same action twice");
          if (!a.usable(n[act].leaf))
            out.push_back(at + "alternative " + g.action(n[act].leaf).name + " can never apply");
          // No alternative needs the literal it is there to achieve.
          const auto& pre = g.action(n[act].leaf).pre;
          if (std::find(pre.begin(), pre.end(), here) != pre.end())
            out.push_back(at + "an alternative needs its own goal");
        }
      } else {
        here = -1;
      }
      ends.push_back(i + n[i].size);
      ppa_stack.push_back(here);
    }
  }
  return out;
}

void check_domain(const testing::Loaded& l) {
  ASSERT_TRUE(l.ok()) << l.errors;
  const Problem p = l.problem();
  const Analysis a(p);
  const Result r = plan(a);
  ASSERT_EQ(r.status, Status::Solved) << r.reason;
  const auto problems = shape_problems(r.tree, a);
  EXPECT_TRUE(problems.empty()) << problems.front() << "\n" << bt::to_genome(r.tree, l.grounded->vocabulary);
}

class TreeShape : public ::testing::TestWithParam<const char*> {};

TEST_P(TreeShape, SmallTrees) { check_domain(testing::load_file(std::string("domains/") + GetParam() + ".yaml")); }

INSTANTIATE_TEST_SUITE_P(Domains, TreeShape,
                         ::testing::Values("tower3", "sussman", "croissant", "blocking", "door", "blocksworld4"),
                         btforge::testing::ParamName());

TEST(TreeShape, RandomBlocksworld) {
  for (int blocks : {4, 6, 10, 15}) {
    for (std::uint64_t seed = 0; seed < 5; ++seed) {
      SCOPED_TRACE("blocks " + std::to_string(blocks) + " seed " + std::to_string(seed));
      check_domain(testing::load_text(testing::blocksworld_yaml(blocks, seed)));
    }
  }
}

TEST(TreeShape, ThePropertiesCanFail) {
  // The checker itself: a hand-made tree with a single-child Sequence and duplicate children.
  const auto l = testing::load_file("domains/tower3.yaml");
  ASSERT_TRUE(l.ok()) << l.errors;
  const Analysis a(l.problem());
  const auto parse = bt::parse_genome("s( s( hand_empty ) f( clear(red) clear(red) ) )", l.grounded->vocabulary);
  ASSERT_TRUE(parse.ok());
  const auto problems = shape_problems(parse.tree, a);
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_NE(problems[0].find("single child"), std::string::npos);
  EXPECT_NE(problems[1].find("identical"), std::string::npos);
}

}  // namespace
}  // namespace btforge::planner
