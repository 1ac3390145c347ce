// PA-BT's opportunistic achievers and promoted ready goals (btforge/planner/pabt/expansion.hpp,
// Expander::set_opportunities and promote_ready_goal; pabt.cpp keeps the shortest of the
// opportunistic trees and the plain one): a block goes straight to its final place instead of
// by the table, and every tree still reaches the goal.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "btforge/model/strips_world.hpp"
#include "btforge/bt/executor.hpp"
#include "btforge/planner/pabt/pabt.hpp"
#include "btforge/planner/solve.hpp"
#include "planner_fixture.hpp"
#include "random_strips_gen.hpp"
#include "tests/support/blocksworld_gen.hpp"
#include "tests/support/blocksworld_reference.hpp"

namespace btforge::planner {
namespace {

// The actions `tree` executes from init, by name.
std::vector<std::string> executed_names(const model::Grounded& g, const Problem& p, const bt::Tree& tree) {
  model::StripsWorld world(g);
  world.reset();
  world.set_state(p.init);
  bt::Executor ex(tree);
  model::tick_until_done(ex, world, 100'000);
  std::vector<std::string> out;
  for (model::ActionId a : world.executed()) out.push_back(g.action(a).name);
  return out;
}

// Six blocks, init b5/b1/b2 and b4/b6/b3, goal b6/b5/b2/b1 and b4/b3. The goal order puts
// on(b4,b3) before on(b5,b2); plain PA-BT clears b3 by putting b6 on the table and later moves it
// onto b5 (16 actions). Promoting on(b5,b2), which two actions achieve once b2 is on b1, makes b5
// final first, and the block lifted off b3 then goes straight onto it: the optimum, 14.
TEST(Opportunism, ABlockLiftedOnTheWayGoesStraightToItsFinalPlace) {
  const auto l = testing::load_text(testing::blocksworld_yaml(6, 23), "blocksworld.yaml");
  ASSERT_TRUE(l.ok()) << l.errors;
  const Problem p = l.problem();
  const Result r = plan(p);
  ASSERT_EQ(r.status, Status::Solved) << r.reason;
  const auto [init, goal] = testing::blocksworld_instance(6, 23);
  const bench::BlocksworldReference ref = bench::blocksworld_reference(init, goal);
  ASSERT_TRUE(ref.optimal);
  EXPECT_EQ(r.stats.executed_actions, static_cast<std::uint64_t>(2 * ref.moves));
  const std::vector<std::string> plan_names = executed_names(*l.grounded, p, r.tree);
  EXPECT_EQ(plan_names.size(), r.stats.executed_actions);
  EXPECT_NE(std::find(plan_names.begin(), plan_names.end(), "stack(b6,b5)"), plan_names.end());
  EXPECT_EQ(std::find(plan_names.begin(), plan_names.end(), "putdown(b6)"), plan_names.end());
}

// Twenty random 20-block instances: the median executed length over the optimum was 1.11 with
// plain PA-BT (bench/RESULTS.md, "Blocksworld: blocks straight to their final place").
TEST(Opportunism, TwentyBlocksWithinFivePercentOfTheOptimumMedian) {
  std::vector<double> over;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const auto l = testing::load_text(testing::blocksworld_yaml(20, seed), "blocksworld.yaml");
    ASSERT_TRUE(l.ok()) << l.errors;
    const Result r = plan(l.problem());
    ASSERT_EQ(r.status, Status::Solved) << r.reason;
    const auto [init, goal] = testing::blocksworld_instance(20, seed);
    const bench::BlocksworldReference ref = bench::blocksworld_reference(init, goal);
    ASSERT_TRUE(ref.optimal);
    over.push_back(static_cast<double>(r.stats.executed_actions) / (2.0 * ref.moves));
  }
  std::sort(over.begin(), over.end());
  EXPECT_LE((over[9] + over[10]) / 2.0, 1.05);
}

// Property: on random STRIPS tasks and random Blocksworld, every tree PA-BT returns reaches the
// goal from init and executes what its statistics say, and solve() keeps that.
TEST(Opportunism, EveryTreeStillReachesTheGoal) {
  struct Task {
    std::string name, yaml;
    bool also_solve;  // solve()'s quality passes are the slow part on Blocksworld
  };
  std::vector<Task> tasks;
  for (std::uint64_t seed = 0; seed < 150; ++seed)
    tasks.push_back({"random " + std::to_string(seed), testing::random_strips_yaml(seed, true), true});
  for (int blocks = 3; blocks <= 12; ++blocks)
    for (std::uint64_t seed = 0; seed < 6; ++seed)
      tasks.push_back({"blocks " + std::to_string(blocks) + " seed " + std::to_string(seed),
                       testing::blocksworld_yaml(blocks, seed, 2 + seed % 11), seed == 0});
  int solved = 0;
  for (const Task& task : tasks) {
    SCOPED_TRACE(task.name);
    const auto l = testing::load_text(task.yaml, task.name);
    ASSERT_TRUE(l.ok()) << l.errors;
    const Problem p = l.problem();
    std::vector<Result> results{plan(p)};
    if (task.also_solve) results.push_back(solve(p));
    for (const Result& r : results) {
      if (r.status != Status::Solved) continue;
      ++solved;
      std::size_t executed = 0;
      model::State final_state;
      ASSERT_EQ(testing::tick_from_init(*l.grounded, r.tree, p.init, 1'000'000, &executed, &final_state),
                bt::Status::Success);
      EXPECT_TRUE(testing::goal_holds(p, final_state));
      EXPECT_EQ(executed, r.stats.executed_actions);
    }
  }
  EXPECT_GT(solved, 150);
}

}  // namespace
}  // namespace btforge::planner
