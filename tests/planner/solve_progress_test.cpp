// SolveOptions::progress (btforge/planner/solve.hpp): told the stages and the solve's counted
// work, never less than before, and only told: the tree and the statistics that do not read a
// clock are the same with and without it.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "btforge/bt/genome.hpp"
#include "btforge/planner/solve.hpp"
#include "planner_fixture.hpp"
#include "tests/support/strips_suite.hpp"

namespace btforge::planner {
namespace {

struct Told {
  std::vector<std::string> stages;
  std::vector<std::uint64_t> work;
};

void expect_same(const Result& a, const Result& b, const model::Grounded& g) {
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.method, b.method);
  EXPECT_EQ(a.reason, b.reason);
  EXPECT_EQ(bt::to_genome(a.tree, g.vocabulary), bt::to_genome(b.tree, g.vocabulary));
  EXPECT_EQ(a.stats.work, b.stats.work);
  EXPECT_EQ(a.stats.search_work, b.stats.search_work);
  EXPECT_EQ(a.stats.expansions, b.stats.expansions);
  EXPECT_EQ(a.stats.searches, b.stats.searches);
  EXPECT_EQ(a.stats.executed_actions, b.stats.executed_actions);
}

Told solve_told(const Problem& p, SolveOptions options, Result& out) {
  Told told;
  options.progress = [&told](const SolveProgress& s) {
    told.stages.emplace_back(s.stage);
    told.work.push_back(s.work);
  };
  out = solve(p, options);
  return told;
}

TEST(SolveProgress, ToldIncreasingWorkAndChangesNothing) {
  const auto l = testing::load_text(bench::gripper_yaml(20), "gripper.yaml");
  ASSERT_TRUE(l.ok()) << l.errors;
  const Problem p = l.problem();
  for (bool search_only : {false, true}) {
    SCOPED_TRACE(search_only ? "search only" : "PA-BT first");
    SolveOptions options;
    options.use_pabt = !search_only;
    options.limits.net_poll_work = 1 << 10;  // PA-BT tells its work this often
    const Result plain = solve(p, options);
    ASSERT_EQ(plain.status, Status::Solved) << plain.reason;
    Result with;
    const Told told = solve_told(p, options, with);
    expect_same(plain, with, *l.grounded);
    ASSERT_GT(told.work.size(), 1u);
    EXPECT_EQ(told.stages[0], "analysis");
    EXPECT_EQ(told.stages[1], search_only ? "search" : "pabt");
    for (std::size_t i = 1; i < told.work.size(); ++i) EXPECT_LE(told.work[i - 1], told.work[i]) << "call " << i;
    // Told inside the first planning stage, not only at its boundaries, and of work that grows.
    std::size_t first_stage_calls = 0;
    while (1 + first_stage_calls < told.stages.size() && told.stages[1 + first_stage_calls] == told.stages[1])
      ++first_stage_calls;
    EXPECT_GT(first_stage_calls, 2u);
    EXPECT_GT(told.work.back(), told.work.front());
  }
}

// A task PA-BT gives up on goes to the searches: they tell their work too, added up over them.
TEST(SolveProgress, SearchesAfterPabtGaveUpTellTheirWork) {
  const auto l = testing::load_text(bench::gripper_yaml(12), "gripper.yaml");
  ASSERT_TRUE(l.ok()) << l.errors;
  const Problem p = l.problem();
  SolveOptions options;
  options.limits.max_work = 1000;  // PA-BT gives up at once
  const Result plain = solve(p, options);
  ASSERT_EQ(plain.status, Status::Solved) << plain.reason;
  ASSERT_EQ(plain.method.rfind("search", 0), 0u) << plain.method;
  Result with;
  const Told told = solve_told(p, options, with);
  expect_same(plain, with, *l.grounded);
  std::size_t in_search = 0;
  for (std::size_t i = 0; i < told.stages.size(); ++i) {
    in_search += told.stages[i] == "search";
    if (i > 0) {
      EXPECT_LE(told.work[i - 1], told.work[i]) << "call " << i;
    }
  }
  EXPECT_GT(in_search, 1u);
}

}  // namespace
}  // namespace btforge::planner
