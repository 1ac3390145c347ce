// Random Blocksworld (4-operator domain), 4 to 50 blocks: every instance solved, the planned tree
// reaching the goal from init under bt::Executor. Sizes above 20 are slow scenario tests (label
// `slow`).
#include <gtest/gtest.h>

#include "blocksworld_gen.hpp"
#include "planner/pabt.hpp"
#include "planner_fixture.hpp"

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
                if (l.grounded->literal_names[static_cast<std::size_t>(i)].rfind("clear(", 0) == 0) ++clear;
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

}  // namespace
}  // namespace btforge::planner
