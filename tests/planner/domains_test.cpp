// Every must-solve domain: planned, then the planned tree ticked by bt::Executor in the
// symbolic world from init until Success, with every goal literal holding at the end.
#include <gtest/gtest.h>

#include <algorithm>

#include "btforge/planner/pabt/pabt.hpp"
#include "planner_fixture.hpp"
#include "tests/common/param_name.hpp"

namespace btforge::planner {
namespace {

using testing::goal_holds;
using testing::load_file;
using testing::tick_from_init;

struct Solved {
  Result result;
  std::size_t executed = 0;
};

Solved plan_and_run(const testing::Loaded& l) {
  Solved s;
  const Problem p = l.problem();
  s.result = plan(p);
  EXPECT_EQ(s.result.status, Status::Solved) << s.result.reason;
  if (s.result.status != Status::Solved) return s;
  EXPECT_EQ(s.result.tree.structure_error(), "");
  model::State final_state;
  EXPECT_EQ(tick_from_init(*l.grounded, s.result.tree, p.init, 10'000, &s.executed, &final_state), bt::Status::Success);
  EXPECT_TRUE(goal_holds(p, final_state));
  // The statistics describe the tree and the verified run.
  EXPECT_EQ(s.result.stats.nodes, s.result.tree.size());
  EXPECT_EQ(s.result.stats.depth, s.result.tree.depth());
  EXPECT_EQ(s.result.stats.executed_actions, s.executed);
  EXPECT_GT(s.result.stats.planning_seconds, 0.0);
  EXPECT_TRUE(s.result.reason.empty());
  return s;
}

class MustSolve : public ::testing::TestWithParam<const char*> {};

TEST_P(MustSolve, PlannedTreeReachesTheGoalFromInit) {
  const auto l = load_file(std::string("domains/") + GetParam() + ".yaml");
  ASSERT_TRUE(l.ok()) << l.errors;
  plan_and_run(l);
}

INSTANTIATE_TEST_SUITE_P(Domains, MustSolve,
                         ::testing::Values("tower3", "sussman", "croissant", "blocking", "door", "blocksworld4",
                                           "split5"),
                         btforge::testing::ParamName());

TEST(Tower3, BuildsBottomUpWithOneActionPerStep) {
  const auto l = load_file("domains/tower3.yaml");
  ASSERT_TRUE(l.ok()) << l.errors;
  const Solved s = plan_and_run(l);
  // pick+place for each of three bricks, press twice: nothing undone.
  EXPECT_EQ(s.executed, 8u);
  EXPECT_EQ(s.result.stats.conflicts_resolved, 0u);
}

TEST(Sussman, InterleavesInsteadOfOscillating) {
  const auto l = load_file("domains/sussman.yaml");
  ASSERT_TRUE(l.ok()) << l.errors;
  const Solved s = plan_and_run(l);
  // The optimal interleaving: c to a free place, b onto c, a onto b.
  EXPECT_EQ(s.executed, 6u);
  EXPECT_GE(s.result.stats.conflicts_resolved, 1u);
}

TEST(Blocking, MovesTheBoxAwayFirst) {
  const auto l = load_file("domains/blocking.yaml");
  ASSERT_TRUE(l.ok()) << l.errors;
  const Problem p = l.problem();
  const Result r = plan(p);
  ASSERT_EQ(r.status, Status::Solved) << r.reason;
  model::StripsWorld world(*l.grounded);
  world.reset();
  bt::Executor ex(r.tree);
  bt::Status st = bt::Status::Running;
  for (int t = 0; t < 1000 && st == bt::Status::Running; ++t) st = ex.tick(world);
  ASSERT_EQ(st, bt::Status::Success);
  ASSERT_FALSE(world.executed().empty());
  EXPECT_EQ(l.grounded->action(world.executed().front()).template_index, *l.domain->find_action("push"));
  // push, green off red and away, red onto the target, green back on red.
  EXPECT_EQ(world.executed().size(), 7u);
}

TEST(Door, OpensTheDoorBeforeMovingThrough) {
  const auto l = load_file("domains/door.yaml");
  ASSERT_TRUE(l.ok()) << l.errors;
  const Problem p = l.problem();
  const Result r = plan(p);
  ASSERT_EQ(r.status, Status::Solved) << r.reason;
  model::StripsWorld world(*l.grounded);
  world.reset();
  bt::Executor ex(r.tree);
  bt::Status st = bt::Status::Running;
  for (int t = 0; t < 1000 && st == bt::Status::Running; ++t) st = ex.tick(world);
  ASSERT_EQ(st, bt::Status::Success);
  std::vector<std::string> names;
  for (model::ActionId a : world.executed()) names.push_back(l.grounded->action(a).name);
  ASSERT_FALSE(names.empty());
  EXPECT_EQ(names.front(), "open_door(kitchen_door,hall,kitchen)");
  EXPECT_EQ(names.back(), "drop(cup,hall)");
}

TEST(Croissant, GoalOrderInTheFileIsNotTheBuildOrder) {
  const auto l = load_file("domains/croissant.yaml");
  ASSERT_TRUE(l.ok()) << l.errors;
  const Solved s = plan_and_run(l);
  ASSERT_EQ(s.result.status, Status::Solved);
  // The file lists pressed(tip) first; the tree's top-level Sequence starts with a horn.
  const auto& g = *l.grounded;
  const auto& tree = s.result.tree;
  ASSERT_EQ(tree[0].kind, bt::NodeKind::Sequence);
  const std::int32_t first = tree.children(0).front();
  const std::int32_t cond = tree.node(first).kind == bt::NodeKind::Condition ? first : first + 1;
  const std::string name = g.literal_name(tree.node(cond).leaf);
  EXPECT_TRUE(name == "on(horn_left,spot_left)" || name == "on(horn_right,spot_right)") << name;
}

TEST(Planner, IsDeterministic) {
  const auto l = load_file("domains/sussman.yaml");
  ASSERT_TRUE(l.ok()) << l.errors;
  const Result a = plan(l.problem()), b = plan(l.problem());
  ASSERT_EQ(a.status, Status::Solved);
  EXPECT_EQ(a.tree, b.tree);
  EXPECT_EQ(a.stats.expansions, b.stats.expansions);
}

TEST(Planner, GoalAlreadyTrueGivesTheConditionsOnly) {
  const auto l = load_file("domains/tower3.yaml");
  ASSERT_TRUE(l.ok()) << l.errors;
  Problem p = l.problem();
  p.goal = {l.grounded->init.front()};  // hand_empty
  Limits as_planned;
  as_planned.expand_bare_goals = false;
  const Result r = plan(p, as_planned);
  ASSERT_EQ(r.status, Status::Solved) << r.reason;
  EXPECT_EQ(r.tree.size(), 1u);
  EXPECT_EQ(r.stats.expansions, 0u);
  // Shipped, the goal is expanded into its achievers for a disturbance (pabt.cpp,
  // expand_bare_goals); from init the tree still runs nothing.
  const Result reactive = plan(p);
  ASSERT_EQ(reactive.status, Status::Solved) << reactive.reason;
  EXPECT_EQ(reactive.tree[0].kind, bt::NodeKind::Fallback);
  EXPECT_EQ(reactive.tree.node(1).leaf, p.goal.front());
  EXPECT_GT(reactive.tree.size(), 1u);
  EXPECT_EQ(reactive.stats.executed_actions, 0u);
}

}  // namespace
}  // namespace btforge::planner
