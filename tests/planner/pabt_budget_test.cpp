// PA-BT's further runs (the plain one and the goal-order variants, btforge/planner/pabt/pabt.cpp)
// are bounded by counted work only: what is left of Limits::max_work, at most a fixed multiple of
// the first run's. The CPU safety net then never decides the tree on a task PA-BT solves within
// its budget; where it fires the cut run is dropped and Statistics::time_limits says so.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "btforge/planner/pabt/pabt.hpp"
#include "btforge/planner/solve.hpp"
#include "planner_fixture.hpp"
#include "tests/support/blocksworld_gen.hpp"

namespace btforge::planner {
namespace {

// A machine of known speed (Limits::cpu_clock): `seconds_per_unit` CPU seconds a unit of
// counted work. `most` is the most work it was asked about.
thread_local double seconds_per_unit = 0.0;
thread_local std::uint64_t most = 0;
double machine(std::uint64_t work) {
  most = std::max(most, work);
  return static_cast<double>(work) * seconds_per_unit;
}

// Twenty blocks, where the first run takes opportunities and four further runs follow it.
testing::Loaded twenty_blocks() { return testing::load_text(testing::blocksworld_yaml(20, 3), "blocksworld.yaml"); }

// With half the work all runs spend by default, the further runs stop at what is left of
// max_work, at the same point every time, and the whole of PA-BT stays within it (each run may
// overrun by its last tick and expansion). The first run still fits.
TEST(PabtBudget, FurtherRunsStopAtTheWorkLeft) {
  const auto l = twenty_blocks();
  ASSERT_TRUE(l.ok()) << l.errors;
  const Result full = plan(l.problem());
  ASSERT_EQ(full.status, Status::Solved) << full.reason;
  ASSERT_GT(full.stats.plain_executed_actions, 0u);  // the further runs ran
  Limits half;
  half.max_work = full.stats.work / 2;
  const Result a = plan(l.problem(), half);
  const Result b = plan(l.problem(), half);
  ASSERT_EQ(a.status, Status::Solved) << a.reason;
  EXPECT_LE(a.stats.work, half.max_work + half.max_work / 100);
  EXPECT_LT(a.stats.work, full.stats.work);
  EXPECT_EQ(a.stats.time_limits, 0u);
  EXPECT_EQ(a.tree, b.tree);
  EXPECT_EQ(a.stats.work, b.stats.work);
  EXPECT_EQ(a.stats.executed_actions, b.stats.executed_actions);
}

// Limits for a machine so slow that max_work takes 95% of the safety net (a run overruns its
// budget by at most its last tick and expansion, well under 1% here).
Limits on_a_slow_machine(std::uint64_t max_work, double net_seconds) {
  Limits lim;
  lim.max_work = max_work;
  lim.cpu_clock = machine;
  lim.net_poll_work = 1024;
  lim.max_seconds = net_seconds;
  seconds_per_unit = 0.95 * net_seconds / static_cast<double>(max_work);
  most = 0;
  return lim;
}

// The same tree, work and figures on an idle machine and on one so slow (or loaded) that the
// counted budget takes nearly all of the CPU net: every run is bounded by work, never by the net.
TEST(PabtBudget, SameTreeOnAMachineWhereTheBudgetNearlyFillsTheNet) {
  const auto l = twenty_blocks();
  ASSERT_TRUE(l.ok()) << l.errors;
  Limits idle;
  idle.max_work = plan(l.problem()).stats.work / 2;
  const Result r = plan(l.problem(), idle);
  ASSERT_EQ(r.status, Status::Solved) << r.reason;
  const Limits slow = on_a_slow_machine(idle.max_work, 10.0);
  const Result s = plan(l.problem(), slow);
  EXPECT_GT(machine(most), 0.9 * slow.max_seconds);  // the net was near
  EXPECT_EQ(s.stats.time_limits, 0u);
  EXPECT_EQ(s.status, Status::Solved) << s.reason;
  EXPECT_EQ(s.tree, r.tree);
  EXPECT_EQ(s.stats.work, r.stats.work);
  EXPECT_EQ(s.stats.executed_actions, r.stats.executed_actions);
  EXPECT_EQ(s.stats.plain_executed_actions, r.stats.plain_executed_actions);
  EXPECT_EQ(s.stats.plain_work_units, r.stats.plain_work_units);
}

// Where the net fires anyway, after the first run (a machine slower than the budget assumes),
// the run it cut is dropped, the best tree so far is kept, nothing more runs, and the hit is
// counted: by plan() and by solve(), which --json reports as time_limits.
TEST(PabtBudget, ARunCutByTheNetIsDroppedAndCounted) {
  const auto l = twenty_blocks();
  ASSERT_TRUE(l.ok()) << l.errors;
  const Result full = plan(l.problem());
  ASSERT_EQ(full.status, Status::Solved) << full.reason;
  // The first run fits in half the work (FurtherRunsStopAtTheWorkLeft); the net fires there.
  Limits cut;
  cut.cpu_clock = machine;
  cut.net_poll_work = 1024;
  cut.max_seconds = 5.0;
  seconds_per_unit = 10.0 / static_cast<double>(full.stats.work);
  const Result r = plan(l.problem(), cut);
  ASSERT_EQ(r.status, Status::Solved) << r.reason;
  EXPECT_EQ(r.stats.time_limits, 1u);
  EXPECT_LT(r.stats.work, full.stats.work);
  EXPECT_GE(r.stats.executed_actions, full.stats.executed_actions);
  std::size_t executed = 0;
  EXPECT_EQ(testing::tick_from_init(*l.grounded, r.tree, l.problem().init, 100'000, &executed), bt::Status::Success);
  EXPECT_EQ(executed, r.stats.executed_actions);
  const Result again = plan(l.problem(), cut);
  EXPECT_EQ(again.tree, r.tree);
  EXPECT_EQ(again.stats.work, r.stats.work);

  SolveOptions options;
  options.limits = cut;
  options.limits.max_seconds = 10.0;  // PA-BT's net is half of it (search_time_share): the same
  const Result solved = solve(l.problem(), options);
  ASSERT_EQ(solved.status, Status::Solved) << solved.reason;
  EXPECT_GE(solved.stats.time_limits, 1u);
}

// The work PA-BT had done each time the net read the clock.
thread_local std::vector<std::uint64_t> readings;
double record(std::uint64_t work) {
  readings.push_back(work);
  return 0.0;
}

// A further run that needs more than 4 times the first run's work (pabt.cpp's kVariantWorkFactor)
// stops there, by work, at the same point every time: on 12 blocks (seed 8, half of them on the
// table) the first run solves the task in 10.6 K units and the second variant would need 4.6
// times that. The net, reading its clock only as each attempt starts, gives where every run
// began (no run restarts here).
TEST(PabtBudget, AFurtherRunStopsAtItsShareOfTheFirstRunsWork) {
  const auto l = testing::load_text(testing::blocksworld_yaml(12, 8, 2), "blocksworld.yaml");
  ASSERT_TRUE(l.ok()) << l.errors;
  Limits lim;
  lim.cpu_clock = record;
  lim.net_poll_work = UINT64_MAX / 2;
  readings.clear();
  const Result r = plan(l.problem(), lim);
  ASSERT_EQ(r.status, Status::Solved) << r.reason;
  // The start, then the first run and five further ones, none restarted.
  ASSERT_EQ(readings.size(), 7u);
  std::vector<std::uint64_t> starts = readings;
  starts.push_back(r.stats.work);
  const std::uint64_t first = starts[2] - starts[1], cap = 4 * first;
  int capped = 0;
  for (std::size_t k = 2; k + 1 < starts.size(); ++k) {
    const std::uint64_t run = starts[k + 1] - starts[k];
    EXPECT_LE(run, cap + cap / 20) << "run " << k - 1;
    capped += run >= cap ? 1 : 0;
  }
  EXPECT_EQ(capped, 1);
  readings.clear();
  const Result again = plan(l.problem(), lim);
  EXPECT_EQ(again.tree, r.tree);
  EXPECT_EQ(again.stats.work, r.stats.work);
  EXPECT_EQ(readings, std::vector<std::uint64_t>(starts.begin(), starts.end() - 1));
}

}  // namespace
}  // namespace btforge::planner
