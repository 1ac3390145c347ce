// PA-BT's work budget must see the expander's own scans: a condition with thousands of achievers
// costs thousands of units to expand, or a task of such actions runs into the CPU safety net
// instead, and its result depends on the machine's load (btforge/planner/pabt/expansion.hpp).
#include <gtest/gtest.h>

#include <string>

#include "btforge/planner/pabt/pabt.hpp"
#include "planner_fixture.hpp"

namespace btforge::planner {
namespace {

// One goal literal with `n` achievers, only one of which applies in init (the others need a step).
std::string many_achievers(int n) {
  std::string items;
  for (int i = 0; i < n; ++i) items += (i ? ", i" : "i") + std::to_string(i);
  return "domain: lamps\ntypes:\n  item: [" + items +
         "]\npredicates:\n  has: [item]\n  lit: []\nactions:\n  light:\n    params: {x: item}\n"
         "    pre: [has(x)]\n    add: [lit]\n    del: []\n  get:\n    params: {x: item}\n    pre: []\n"
         "    add: [has(x)]\n    del: []\ninit: [has(i0)]\ngoal: [lit]\n";
}

TEST(ExpansionWork, ScanningAchieversIsCountedAsWork) {
  const int n = 1500;
  const auto l = testing::load_text(many_achievers(n));
  ASSERT_TRUE(l.ok()) << l.errors;
  const Result r = plan(l.problem());
  ASSERT_EQ(r.status, Status::Solved) << r.reason;
  EXPECT_EQ(r.stats.executed_actions, 1u);
  // One expansion of `lit` reads every achiever: the counted work must say so.
  EXPECT_GE(r.stats.work, static_cast<std::uint64_t>(n));
  EXPECT_EQ(r.stats.time_limits, 0u);
}

TEST(ExpansionWork, AWorkBudgetBelowTheScanStopsPlanningByWork) {
  const auto l = testing::load_text(many_achievers(1500));
  ASSERT_TRUE(l.ok()) << l.errors;
  Limits limits;
  limits.max_work = 200;
  const Result r = plan(l.problem(), limits);
  EXPECT_EQ(r.status, Status::GaveUp);
  EXPECT_NE(r.reason.find("work limit 200"), std::string::npos) << r.reason;
  EXPECT_EQ(r.stats.time_limits, 0u);
}

}  // namespace
}  // namespace btforge::planner
