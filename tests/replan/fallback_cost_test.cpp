// The planner's tree under random action failures on a task with action costs: PA-BT's tree,
// appended after the plan's regression tree, is left out where the plan's tree acts in every
// state PA-BT's could start an action in (btforge/planner/solve.cpp, plan_tree_uncovered). Then a
// failed cheap step is retried on the next tick instead of running the costly alternative in
// the same tick, and the tree still recovers from every state PA-BT's tree recovers from.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "btforge/planner/solve.hpp"
#include "btforge/sim/episode.hpp"
#include "btforge/sim/symbolic_world.hpp"
#include "tests/planner/planner_fixture.hpp"
#include "tests/planner/random_strips_gen.hpp"

namespace btforge::planner {
namespace {

// The goal has a one-step achiever that costs 100 and a three-step way that costs 3; no step
// needs anything the plan does not make, so the plan's R_0 is empty.
constexpr const char* kCostTrap = R"(domain: costtrap
types: {thing: [t]}
predicates: {g: [thing], m1: [thing], m2: [thing]}
actions:
  direct: {params: {x: thing}, pre: [], add: [g(x)], cost: 100}
  step1:  {params: {x: thing}, pre: [], add: [m1(x)], cost: 1}
  step2:  {params: {x: thing}, pre: [m1(x)], add: [m2(x)], cost: 1}
  step3:  {params: {x: thing}, pre: [m2(x)], add: [g(x)], cost: 1}
init: []
goal: [g(t)]
)";

// Every literal set at random, then each negated literal made the complement of its atom.
model::State random_state(const model::Grounded& g, std::mt19937_64& rng) {
  model::State s(g.literal_count());
  for (std::size_t l = 0; l < g.literal_count(); ++l)
    if (!g.literals[l].negated && rng() % 2 == 0) s.set(l);
  for (std::size_t l = 0; l < g.literal_count(); ++l) {
    const model::LiteralId c = g.complement_of(static_cast<model::LiteralId>(l));
    if (g.literals[l].negated && c >= 0) s[l] = !s.test(bt::to_index(c));
  }
  return s;
}

TEST(FallbackCost, RandomFailuresRetryTheCheapPlan) {
  const auto l = testing::load_text(kCostTrap);
  ASSERT_TRUE(l.ok()) << l.errors;
  SolveOptions retry;
  retry.retry_covered_steps = true;
  const Result r = solve(l.problem(), retry);
  ASSERT_EQ(r.status, Status::Solved) << r.reason;
  sim::SymbolicWorld world(*l.grounded);
  world.set_action_failure_probability(0.3);
  double cost = 0.0;
  const int episodes = 200;
  for (int seed = 1; seed <= episodes; ++seed) {
    sim::EpisodeOptions opt;
    opt.seed = static_cast<std::uint64_t>(seed);
    const sim::EpisodeResult e = sim::run_episode(r.tree, world, opt, l.domain->cost);
    ASSERT_EQ(e.outcome, sim::Outcome::Success) << "seed " << seed << ": " << e.reason;
    cost += e.action_cost;
  }
  // The plan costs 3 and a failed step adds nothing; the costly branch made it about 55.
  EXPECT_LE(cost / episodes, 3.5);
}

// By default the costlier branch stays: ticked until its status (BehaviorTree.CPP's
// tickWhileRunning), the tree still reaches the goal after a random failure, where the retrying
// tree returns Failure.
TEST(FallbackCost, TheDefaultTreeReachesTheGoalTickedUntilItsStatus) {
  const auto l = testing::load_text(kCostTrap);
  ASSERT_TRUE(l.ok()) << l.errors;
  SolveOptions retry;
  retry.retry_covered_steps = true;
  const Result fallback = solve(l.problem());
  const Result retrying = solve(l.problem(), retry);
  ASSERT_EQ(fallback.status, Status::Solved) << fallback.reason;
  ASSERT_EQ(retrying.status, Status::Solved) << retrying.reason;
  EXPECT_GT(fallback.tree.size(), retrying.tree.size());
  sim::SymbolicWorld world(*l.grounded);
  world.set_action_failure_probability(0.3);
  int reached = 0, reached_retrying = 0;
  for (int seed = 1; seed <= 200; ++seed) {
    sim::EpisodeOptions opt;
    opt.seed = static_cast<std::uint64_t>(seed);
    opt.until = sim::Until::Status;
    reached += sim::run_episode(fallback.tree, world, opt, l.domain->cost).outcome == sim::Outcome::Success;
    reached_retrying += sim::run_episode(retrying.tree, world, opt, l.domain->cost).outcome == sim::Outcome::Success;
  }
  EXPECT_EQ(reached, 200);
  EXPECT_LT(reached_retrying, 150);
}

// A disturbance puts the world in any state: where PA-BT's tree alone reaches the goal from
// it, the shipped tree does too, with or without PA-BT's branch.
TEST(FallbackCost, RecoversWherePabtRecovers) {
  int compared = 0, dropped = 0;
  for (std::uint64_t seed = 0; seed <= 120; ++seed) {
    std::string y = seed == 0 ? std::string(kCostTrap) : testing::random_strips_yaml(seed, true, 8, 14);
    std::mt19937_64 rng(seed);
    if (seed > 0)
      for (std::size_t at = y.find("\n  act"); at != std::string::npos; at = y.find("\n  act", at + 1)) {
        const std::size_t eol = y.find('\n', at + 1);
        y.insert(eol + 1, "    cost: " + std::to_string(1 + rng() % 9) + "\n");
      }
    const auto l = testing::load_text(y);
    ASSERT_TRUE(l.ok()) << l.errors;
    const Problem p = l.problem();
    SolveOptions retry;
    retry.retry_covered_steps = true;
    const Result r = solve(p, retry);
    SolveOptions only_pabt;
    only_pabt.use_search = false;
    const Result pabt = solve(p, only_pabt);
    if (r.status != Status::Solved || pabt.status != Status::Solved || r.method.rfind("search", 0) != 0) continue;
    SCOPED_TRACE("seed " + std::to_string(seed));
    const auto last = r.tree.children(0);
    if (r.tree[0].kind != bt::NodeKind::Fallback || r.tree.subtree(last.back()).nodes() != pabt.tree.nodes()) ++dropped;
    for (int k = 0; k < 40; ++k) {
      const model::State s = random_state(*l.grounded, rng);
      if (testing::tick_from_init(*l.grounded, pabt.tree, s, 400) != bt::Status::Success) continue;
      model::State end;
      EXPECT_EQ(testing::tick_from_init(*l.grounded, r.tree, s, 400, nullptr, &end), bt::Status::Success) << y;
      EXPECT_TRUE(testing::goal_holds(p, end));
      ++compared;
    }
  }
  EXPECT_GT(compared, 200);
  EXPECT_GT(dropped, 0);  // costtrap at least: the rule was exercised
}

}  // namespace
}  // namespace btforge::planner
