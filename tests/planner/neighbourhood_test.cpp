// Plan neighbourhood graph search (btforge/planner/search/neighbourhood.hpp) and its place among the
// quality passes of btforge/planner/solve.
#include <gtest/gtest.h>

#include "btforge/planner/search/neighbourhood.hpp"
#include "btforge/planner/search/search.hpp"
#include "btforge/planner/solve.hpp"
#include "planner_fixture.hpp"
#include "random_strips_gen.hpp"
#include "tests/support/strips_suite.hpp"

namespace btforge::planner {
namespace {

// A corridor l0-l1-l2-l3 with a side room s between l1 and l2, and a key in the side room that
// the goal does not need: the plan walks through the room and back into the corridor.
const char* kCorridor = R"(domain: corridor
types:
  place: [l0, l1, l2, l3, s]
predicates:
  at: [place]
  link: [place, place]
actions:
  go:
    params: {x: place, y: place}
    pre: [at(x), link(x, y)]
    add: [at(y)]
    del: [at(x)]
init: [at(l0), link(l0, l1), link(l1, l0), link(l1, l2), link(l2, l1), link(l2, l3), link(l3, l2),
       link(l1, s), link(s, l1), link(s, l2), link(l2, s)]
goal: [at(l3)]
)";

using testing::action_named;

// The detour l1 -> s -> l2 is no redundant action (dropping either step breaks the plan), so
// action elimination keeps it; the graph joins l1 to l2 directly.
TEST(NeighbourhoodSearch, RemovesADetour) {
  const auto l = testing::load_text(kCorridor);
  ASSERT_TRUE(l.ok()) << l.errors;
  const model::Grounded& g = *l.grounded;
  std::vector<model::ActionId> plan;
  for (const char* step : {"go(l0,l1)", "go(l1,s)", "go(s,l2)", "go(l2,l3)"}) {
    plan.push_back(action_named(g, step));
    ASSERT_GE(plan.back(), 0) << step;
  }
  ASSERT_TRUE(plan_reaches_goal(g, l.problem().init, l.problem().goal, plan));
  ASSERT_EQ(eliminate_redundant_actions(g, l.problem().init, l.problem().goal, plan), plan);
  NeighbourhoodStats stats;
  const auto after = neighbourhood_search(g, l.problem().init, l.problem().goal, plan, {}, false, {}, &stats);
  EXPECT_TRUE(plan_reaches_goal(g, l.problem().init, l.problem().goal, after));
  EXPECT_EQ(after.size(), 3u);
  EXPECT_EQ(stats.improvements, 1u);
  EXPECT_GT(stats.work, 0u);
  NeighbourhoodLimits none;
  none.max_work = 0;
  EXPECT_EQ(neighbourhood_search(g, l.problem().init, l.problem().goal, plan, none, false), plan)
      << "no work, no graph beyond the plan's own";
}

// Property: on random tasks, the pass turns a plan with a random walk in front into a valid plan,
// never longer, never shorter than the optimum; with random action costs, never costlier.
TEST(NeighbourhoodSearch, KeepsPlansValidAndNeverWorseOnRandomTasks) {
  int shortened = 0;
  for (std::uint64_t seed = 0; seed < 150; ++seed) {
    const auto l = testing::load_text(testing::random_strips_yaml(seed, true, 12, 24));
    ASSERT_TRUE(l.ok()) << l.errors;
    model::Grounded g = *l.grounded;
    if (g.action_count() == 0) continue;  // the goal holds in init
    const SearchResult a = astar_search(l.problem(), {});
    ASSERT_EQ(a.outcome, SearchOutcome::Found) << "seed " << seed;
    model::State at = l.problem().init;
    std::vector<model::ActionId> walk = testing::applicable_walk(g, at, 4, seed * 11);
    Problem rest = l.problem();
    rest.init = at;
    const SearchResult tail = greedy_search(rest, {});
    if (tail.outcome != SearchOutcome::Found) continue;
    std::vector<model::ActionId> longer = walk;
    longer.insert(longer.end(), tail.plan.begin(), tail.plan.end());
    ASSERT_TRUE(plan_reaches_goal(g, l.problem().init, l.problem().goal, longer));
    const auto after = neighbourhood_search(g, l.problem().init, l.problem().goal, longer, {}, false);
    EXPECT_TRUE(plan_reaches_goal(g, l.problem().init, l.problem().goal, after)) << "seed " << seed;
    EXPECT_LE(after.size(), longer.size()) << "seed " << seed;
    EXPECT_GE(after.size(), a.plan.size()) << "seed " << seed;
    shortened += after.size() < longer.size() ? 1 : 0;
    // Costs 1-9 by action id: the cheapest path in the graph, never a costlier plan.
    for (std::size_t k = 0; k < g.action_count(); ++k) g.actions[k].cost = 1 + static_cast<int>((k * 7 + seed) % 9);
    const auto cheap = neighbourhood_search(g, l.problem().init, l.problem().goal, longer, {}, true);
    EXPECT_TRUE(plan_reaches_goal(g, l.problem().init, l.problem().goal, cheap)) << "seed " << seed;
    EXPECT_LE(plan_cost(g, cheap), plan_cost(g, longer)) << "seed " << seed;
    if (plan_cost(g, cheap) == plan_cost(g, longer)) {
      EXPECT_LE(cheap.size(), longer.size()) << "seed " << seed;
    }
  }
  EXPECT_GT(shortened, 20);
}

// The suite's zenotravel with 10 people, seed 1: weighted A*'s plan (33 actions) has a detour
// neither window shortening nor action elimination removes; the graph around it has a 32-step
// path. The tree built from it is the regression tree the search's plan gets, and it executes
// exactly those 32 actions.
TEST(NeighbourhoodSearch, SolveShortensTheSearchPlan) {
  const auto l = testing::load_text(bench::zenotravel_yaml(10, 1));
  ASSERT_TRUE(l.ok()) << l.errors;
  const Result r = solve(l.problem());
  ASSERT_EQ(r.status, Status::Solved) << r.reason;
  EXPECT_EQ(r.method, "search-wastar-ff");
  EXPECT_EQ(r.stats.executed_actions, 32u);
  std::size_t executed = 0;
  model::State end;
  EXPECT_EQ(testing::tick_from_init(*l.grounded, r.tree, l.problem().init, 10000, &executed, &end),
            bt::Status::Success);
  EXPECT_TRUE(testing::goal_holds(l.problem(), end));
  EXPECT_EQ(executed, 32u);
}

}  // namespace
}  // namespace btforge::planner
