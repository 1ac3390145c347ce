// Random Blocksworld (4-operator domain), 4 to 50 blocks: every instance solved, the planned tree
// reaching the goal from init under bt::Executor. Sizes above 20 are slow scenario tests (label
// `slow`).
#include <gtest/gtest.h>

#include "tests/support/blocksworld_gen.hpp"
#include "btforge/planner/pabt/pabt.hpp"
#include "btforge/planner/search/search.hpp"
#include "btforge/planner/solve.hpp"
#include "planner_fixture.hpp"
#include "tests/support/blocksworld_reference.hpp"

namespace btforge::planner {
namespace {

void solve_all(int blocks, std::uint64_t seeds) {
  double ratio_sum = 0.0;
  for (std::uint64_t seed = 0; seed < seeds; ++seed) {
    SCOPED_TRACE("blocks " + std::to_string(blocks) + " seed " + std::to_string(seed));
    const auto l = testing::load_text(testing::blocksworld_yaml(blocks, seed), "blocksworld.yaml");
    ASSERT_TRUE(l.ok()) << l.errors;
    const Problem p = l.problem();
    const Result r = plan(p);
    ASSERT_EQ(r.status, Status::Solved) << r.reason;
    std::size_t executed = 0;
    model::State final_state;
    ASSERT_EQ(testing::tick_from_init(*l.grounded, r.tree, p.init, 100'000, &executed, &final_state),
              bt::Status::Success);
    EXPECT_TRUE(testing::goal_holds(p, final_state));
    // Never worse than "everything to the table, then build" (4 actions per block).
    EXPECT_LE(executed, static_cast<std::size_t>(4 * blocks));
    ratio_sum += static_cast<double>(executed) / (4.0 * blocks);
  }
  // On average well below it.
  EXPECT_LT(ratio_sum / static_cast<double>(seeds), 0.8);
}

TEST(BlocksworldGenerator, DeterministicAndValid) {
  EXPECT_EQ(testing::blocksworld_yaml(12, 3), testing::blocksworld_yaml(12, 3));
  EXPECT_NE(testing::blocksworld_yaml(12, 3), testing::blocksworld_yaml(12, 4));
  for (int blocks : {4, 17, 50}) {
    const auto l = testing::load_text(testing::blocksworld_yaml(blocks, 7));
    ASSERT_TRUE(l.ok()) << l.errors;
    EXPECT_EQ(l.domain->objects.size(), static_cast<std::size_t>(blocks));
    EXPECT_EQ(l.domain->actions.size(), 4u);
    EXPECT_FALSE(l.grounded->goal.empty());
    // Every block is somewhere: on the table or on exactly one block.
    EXPECT_EQ(
        l.grounded->init.size() - 1 /* hand_empty */ -
            [&] {
              std::size_t clear = 0;
              for (auto i : l.grounded->init)
                if (l.grounded->literal_name(i).rfind("clear(", 0) == 0) ++clear;
              return clear;
            }(),
        static_cast<std::size_t>(blocks));
  }
}

TEST(Blocksworld, Small4To10) {
  for (int blocks = 4; blocks <= 10; ++blocks) solve_all(blocks, 25);
}
TEST(Blocksworld, Medium12To20) {
  for (int blocks : {12, 15, 20}) solve_all(blocks, 20);
}
TEST(BlocksworldSlow, Large25To50) {
  for (int blocks : {25, 30, 35, 40, 45, 50}) solve_all(blocks, 20);
}

// The benchmark's Blocksworld-specific reference (tests/support/blocksworld_reference.hpp, the
// optimum that bench/RESULTS.md compares plans with) agrees with A* on h_max, which is optimal,
// on small random instances of both generators.
TEST(BlocksworldReference, EqualsTheAStarOptimum) {
  int compared = 0;
  for (std::uint64_t table_one_in : {4, 12})
    for (int blocks = 4; blocks <= 7; ++blocks)
      for (std::uint64_t seed = 0; seed < 6; ++seed) {
        SCOPED_TRACE("blocks " + std::to_string(blocks) + " seed " + std::to_string(seed));
        const auto l = testing::load_text(testing::blocksworld_yaml(blocks, seed, table_one_in), "blocksworld.yaml");
        ASSERT_TRUE(l.ok()) << l.errors;
        const auto [init, goal] = testing::blocksworld_instance(blocks, seed, table_one_in);
        const bench::BlocksworldReference ref = bench::blocksworld_reference(init, goal);
        ASSERT_TRUE(ref.optimal);
        SearchLimits limits;
        limits.max_states = 2'000'000;
        const SearchResult a = astar_search(l.problem(), limits);
        if (a.outcome != SearchOutcome::Found) continue;
        EXPECT_EQ(a.plan.size(), static_cast<std::size_t>(2 * ref.moves));
        ++compared;
      }
  EXPECT_GT(compared, 40);
}

// Tall towers (bench_planner_blocksworld --tall), 40 blocks: planner::solve's tree executes at
// most 1.25x the optimum from init on every seed (1.06x median, 1.21x max when measured; the
// optimum itself is 3.15N median there, so a 3N target is out of reach for any planner).
TEST(BlocksworldSlow, TallTowersNearTheOptimum) {
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const auto l = testing::load_text(testing::blocksworld_yaml(40, seed, 12), "blocksworld.yaml");
    ASSERT_TRUE(l.ok()) << l.errors;
    const Result r = solve(l.problem());
    ASSERT_EQ(r.status, Status::Solved) << r.reason;
    const auto [init, goal] = testing::blocksworld_instance(40, seed, 12);
    const bench::BlocksworldReference ref = bench::blocksworld_reference(init, goal);
    ASSERT_TRUE(ref.optimal);
    EXPECT_GE(r.stats.executed_actions, static_cast<std::size_t>(2 * ref.moves));
    EXPECT_LE(static_cast<double>(r.stats.executed_actions), 1.25 * 2 * ref.moves);
  }
}

}  // namespace
}  // namespace btforge::planner
