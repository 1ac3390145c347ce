// The exploring quality pass (SolveOptions::explore_work, btforge/planner/solve.cpp
// boost_if_promising): where the focused greedy pass stalls on FF's plateaus, the complete
// search's configuration finds the shorter plan and its tree is shipped.
#include <gtest/gtest.h>

#include "btforge/planner/solve.hpp"
#include "planner_fixture.hpp"
#include "tests/support/strips_suite.hpp"

namespace btforge::planner {
namespace {

// A small quality budget, so that on a 7x7 grid the focused pass stalls (61 actions stay; the
// pass finds 49) as it does on the IPC's visitall-sat grids with the default budget.
SolveOptions tight(std::uint64_t explore_work) {
  SolveOptions o;
  o.quality_pass_work = 100'000;
  o.quality_work_per_pabt = 0.0;
  o.explore_work = explore_work;
  return o;
}

TEST(ExplorePass, ShortensVisitallWhereTheFocusedPassStalls) {
  const auto l = testing::load_text(bench::visitall_yaml(7, 1));
  ASSERT_TRUE(l.ok()) << l.errors;
  const Result before = solve(l.problem(), tight(0));
  const Result after = solve(l.problem(), tight(100'000));
  ASSERT_EQ(before.status, Status::Solved) << before.reason;
  ASSERT_EQ(after.status, Status::Solved) << after.reason;
  EXPECT_EQ(after.method, "search-gbfs-ff-explore");
  EXPECT_LT(static_cast<double>(after.stats.executed_actions) * SolveOptions{}.quality_ratio,
            static_cast<double>(before.stats.executed_actions));
  std::size_t executed = 0;
  EXPECT_EQ(testing::tick_from_init(*l.grounded, after.tree, l.problem().init, 100'000, &executed),
            bt::Status::Success);
  EXPECT_EQ(executed, after.stats.executed_actions);
}

// Property: on every generated domain, with and without the pass, the shipped tree reaches the
// goal from init, executes what the statistics say, and the pass never makes the plan longer.
TEST(ExplorePass, EveryImprovedPlanStaysValidAndNoLonger) {
  for (const bench::Instance& inst : bench::suite(2)) {
    const auto l = testing::load_text(inst.yaml, inst.name);
    ASSERT_TRUE(l.ok()) << inst.name << ": " << l.errors;
    const Result off = solve(l.problem(), tight(0));
    const Result on = solve(l.problem(), tight(100'000));
    ASSERT_EQ(on.status, Status::Solved) << inst.name << ": " << on.reason;
    ASSERT_EQ(off.status, Status::Solved) << inst.name << ": " << off.reason;
    std::size_t executed = 0;
    EXPECT_EQ(testing::tick_from_init(*l.grounded, on.tree, l.problem().init, 1'000'000, &executed),
              bt::Status::Success)
        << inst.name;
    EXPECT_EQ(executed, on.stats.executed_actions) << inst.name;
    if (on.method == "search-gbfs-ff-explore") {
      EXPECT_LE(on.stats.executed_actions, off.stats.executed_actions) << inst.name;
    }
  }
}

}  // namespace
}  // namespace btforge::planner
