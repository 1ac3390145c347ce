// The complete fallback (btforge/planner/search/search, btforge/planner/search/plan_tree, btforge/planner/solve): a
// tree for tasks PA-BT gives up on, proofs of unsolvability, and property tests on seeded random tasks.
#include <gtest/gtest.h>

#include "btforge/model/pddl_reader.hpp"
#include "btforge/planner/pabt/pabt.hpp"
#include "btforge/planner/search/plan_improve.hpp"
#include "btforge/planner/search/plan_tree.hpp"
#include "btforge/planner/heuristics/relaxed.hpp"
#include "btforge/planner/search/search.hpp"
#include "btforge/planner/solve.hpp"
#include "tests/support/blocksworld_gen.hpp"
#include "planner_fixture.hpp"
#include "random_strips_gen.hpp"
#include "tests/support/strips_suite.hpp"

#include <limits>
#include <set>
#include <thread>

namespace btforge::planner {
namespace {

// Seed 143 of the 20-literal, 40-action random tasks: PA-BT finds an expansion cycle (every
// achiever of q1 needs q7, which is being achieved above it) and gives up.
testing::Loaded pabt_cannot() { return testing::load_text(testing::random_strips_yaml(143, true, 20, 40)); }

// Three pigeons, two holes, a hole holds one pigeon: every pair of goals is reachable (no
// pairwise mutex proves it), all three are not.
const char* kPigeonhole = R"(domain: pigeonhole
types:
  pigeon: [p_a, p_b, p_c]
  hole: [h_1, h_2]
predicates:
  free: [hole]
  outside: [pigeon]
  housed: [pigeon]
actions:
  house:
    params: {x: pigeon, h: hole}
    pre: [outside(x), free(h)]
    add: [housed(x)]
    del: [outside(x), free(h)]
init: [free(h_1), free(h_2), outside(p_a), outside(p_b), outside(p_c)]
goal: [housed(p_a), housed(p_b), housed(p_c)]
)";

TEST(Solve, FallsBackToSearchWherePabtGivesUp) {
  const auto l = pabt_cannot();
  ASSERT_TRUE(l.ok()) << l.errors;
  const Result pabt = plan(l.problem());
  ASSERT_EQ(pabt.status, Status::GaveUp);
  EXPECT_NE(pabt.reason.find("expansion cycle"), std::string::npos) << pabt.reason;

  const Result r = solve(l.problem());
  ASSERT_EQ(r.status, Status::Solved) << r.reason;
  EXPECT_EQ(r.method, "search-gbfs-ff");
  EXPECT_GT(r.plan_length, 0u);
  EXPECT_EQ(r.tree.structure_error(), "");
  std::size_t executed = 0;
  model::State end;
  EXPECT_EQ(testing::tick_from_init(*l.grounded, r.tree, l.problem().init, 1000, &executed, &end), bt::Status::Success);
  EXPECT_TRUE(testing::goal_holds(l.problem(), end));
  EXPECT_EQ(executed, r.plan_length);
  EXPECT_EQ(r.stats.executed_actions, r.plan_length);
}

TEST(Solve, RegressionTreeResumesFromAnyStepOfThePlan) {
  const auto l = pabt_cannot();
  ASSERT_TRUE(l.ok()) << l.errors;
  const SearchResult s = greedy_search(l.problem(), {});
  ASSERT_EQ(s.outcome, SearchOutcome::Found);
  const bt::Tree tree = tree_from_plan(*l.grounded, l.problem().goal, s.plan);
  model::State state = l.problem().init;
  for (std::size_t k = 0; k <= s.plan.size(); ++k) {
    std::size_t executed = 0;
    EXPECT_EQ(testing::tick_from_init(*l.grounded, tree, state, 1000, &executed), bt::Status::Success) << k;
    EXPECT_LE(executed, s.plan.size() - k) << k;
    if (k < s.plan.size()) model::apply(*l.grounded, s.plan[k], state);
  }
}

TEST(Solve, ProvesUnsolvableByExhaustiveSearch) {
  const auto l = testing::load_text(kPigeonhole);
  ASSERT_TRUE(l.ok()) << l.errors;
  const Result r = solve(l.problem());
  EXPECT_EQ(r.status, Status::Unreachable);
  EXPECT_EQ(r.reason.rfind("unsolvable (proved: ", 0), 0u) << r.reason;
  EXPECT_NE(r.reason.find("exhausted"), std::string::npos) << r.reason;
  EXPECT_TRUE(r.tree.empty());
  EXPECT_EQ(astar_search(l.problem(), {}).outcome, SearchOutcome::Unsolvable);
  // The search proved it (PA-BT's analysis saw nothing): the method names the search.
  EXPECT_EQ(r.method.rfind("search-", 0), 0u) << r.method;
}

// Statistics::planning_seconds is the planning thread's CPU time, as docs/file-formats.md says
// (it was the wall clock, which a loaded machine stretches); wall_seconds is the wall clock.
TEST(Solve, PlanningSecondsIsCpuTime) {
  const auto l = testing::load_file("domains/mixed16.yaml");
  ASSERT_TRUE(l.ok()) << l.errors;
  const double cpu_before = thread_cpu_seconds();
  const Result r = solve(l.problem());
  const double cpu = thread_cpu_seconds() - cpu_before;
  ASSERT_EQ(r.status, Status::Solved) << r.reason;
  EXPECT_GT(r.stats.planning_seconds, 0.0);
  EXPECT_LE(r.stats.planning_seconds, cpu);
  EXPECT_GT(r.stats.planning_seconds, 0.5 * cpu);
  EXPECT_LE(r.stats.planning_seconds, r.stats.wall_seconds + 1e-6);
}

// A stage whose share of the time is gone says so, not "time limit 0 s CPU" (a limit nobody set).
TEST(GreedySearch, NoTimeLeftIsNotALimitOfZero) {
  const auto l = testing::load_text(bench::storage_yaml(8, 6));
  ASSERT_TRUE(l.ok()) << l.errors;
  SearchLimits limits;
  limits.max_seconds = -0.5;  // what an earlier stage's overrun leaves a later one
  limits.cpu_time = true;
  const SearchResult r = greedy_search(l.problem(), limits, GreedyOptions{});
  ASSERT_EQ(r.outcome, SearchOutcome::GaveUp) << r.reason;
  EXPECT_TRUE(r.time_limit);
  EXPECT_EQ(r.reason, "no time left (the stages before it spent the time limit)");
  limits.max_seconds = 0.0;
  EXPECT_EQ(greedy_search(l.problem(), limits, GreedyOptions{}).reason,
            "no time left (the stages before it spent the time limit)");
}

// A goal beyond a conjunction compiles to an atom of the reader's own (model::fresh_goal_names):
// the proof names the goal as written, by what its disjuncts need, never that atom or its
// auxiliary action.
TEST(Solve, TheProofOfAnUnreachableCompiledGoalNamesItsDisjuncts) {
  const std::string domain =
      "(define (domain lamps) (:requirements :typing :negative-preconditions :disjunctive-preconditions "
      ":existential-preconditions)\n"
      "  (:types lamp) (:predicates (on ?l - lamp) (fixed ?l - lamp))\n"
      "  (:action switch :parameters (?l - lamp) :precondition (fixed ?l) :effect (on ?l)))\n";
  const auto problem = [](const std::string& goal) {
    return "(define (problem p) (:domain lamps) (:objects l1 l2 - lamp) (:init) (:goal " + goal + "))\n";
  };
  for (const std::string goal : {"(or (on l1) (on l2))", "(exists (?l - lamp) (on ?l))"}) {
    const auto l = testing::from_load(model::load_pddl_text(domain, "d.pddl", problem(goal), "p.pddl"));
    ASSERT_TRUE(l.ok()) << l.errors;
    const Result r = solve(l.problem());
    EXPECT_EQ(r.status, Status::Unreachable) << goal;
    EXPECT_EQ(r.reason,
              "unsolvable (proved: the goal can never hold: none of its disjuncts can be reached from init (a "
              "disjunct needs on(l1); a disjunct needs on(l2)))")
        << goal;
  }
  // Every disjunct contradicts itself: no achiever of the atom is left.
  const auto none = testing::from_load(model::load_pddl_text(
      domain, "d.pddl", problem("(or (and (on l1) (not (on l1))) (and (on l2) (not (on l2))))"), "p.pddl"));
  ASSERT_TRUE(none.ok()) << none.errors;
  const Result r = solve(none.problem());
  EXPECT_EQ(r.status, Status::Unreachable);
  EXPECT_EQ(r.reason, "unsolvable (proved: the goal can never hold: every disjunct of it is false whatever the state)");
}

TEST(Solve, NamesTheLimitWhenTheSearchGivesUp) {
  const auto l = pabt_cannot();
  ASSERT_TRUE(l.ok()) << l.errors;
  SolveOptions o;
  o.search.max_states = 2;
  const Result r = solve(l.problem(), o);
  EXPECT_EQ(r.status, Status::GaveUp);
  EXPECT_EQ(r.reason.rfind("gave up (limit", 0), 0u) << r.reason;
  EXPECT_NE(r.reason.find("state limit 2"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("expansion cycle"), std::string::npos) << r.reason;  // what PA-BT said
}

TEST(Solve, KeepsPabtsTreeWhenTheSearchPlanIsNotClearlyShorter) {
  const auto l = testing::load_file("domains/tower3.yaml");
  ASSERT_TRUE(l.ok()) << l.errors;
  const Result pabt = plan(l.problem());
  const Result r = solve(l.problem());
  ASSERT_EQ(r.status, Status::Solved);
  EXPECT_EQ(r.method, "pabt");
  EXPECT_EQ(r.tree, pabt.tree);
  // PA-BT's 8 actions equal LM-cut of init: no plan is shorter, so no quality search runs.
  EXPECT_EQ(r.stats.executed_actions, 8u);
  EXPECT_EQ(r.stats.searches, 0u);
}

// Property: on seeded random solvable tasks the search-derived tree reaches the goal from init
// in the symbolic world, executing exactly the plan; A*'s plan is optimal (no longer than the
// greedy one, no shorter than h_max of init).
TEST(SearchProperty, FallbackTreeReachesTheGoalOnRandomTasks) {
  for (std::uint64_t seed = 0; seed < 300; ++seed) {
    const bool big = seed % 3 == 0;
    const std::string yaml = testing::random_strips_yaml(seed, true, big ? 20 : 10, big ? 40 : 16);
    const auto l = testing::load_text(yaml);
    ASSERT_TRUE(l.ok()) << l.errors;
    SolveOptions o;
    o.use_pabt = false;
    const Result r = solve(l.problem(), o);
    ASSERT_EQ(r.status, Status::Solved) << "seed " << seed << ": " << r.reason << "\n" << yaml;
    std::size_t executed = 0;
    model::State end;
    ASSERT_EQ(testing::tick_from_init(*l.grounded, r.tree, l.problem().init, 2000, &executed, &end),
              bt::Status::Success)
        << "seed " << seed;
    EXPECT_TRUE(testing::goal_holds(l.problem(), end)) << "seed " << seed;
    EXPECT_EQ(executed, r.plan_length) << "seed " << seed;
    const SearchResult g = greedy_search(l.problem(), {});
    const SearchResult a = astar_search(l.problem(), {});
    ASSERT_EQ(a.outcome, SearchOutcome::Found) << "seed " << seed;
    EXPECT_TRUE(plan_reaches_goal(*l.grounded, l.problem().init, l.problem().goal, a.plan));
    EXPECT_LE(a.plan.size(), g.plan.size()) << "seed " << seed;
    EXPECT_LE(a.plan.size(), r.plan_length) << "seed " << seed;
    EXPECT_LE(static_cast<std::size_t>(a.initial_h), a.plan.size()) << "seed " << seed;
    // With PA-BT first, the task is solved too (by whichever method).
    const Result both = solve(l.problem());
    EXPECT_EQ(both.status, Status::Solved) << "seed " << seed << ": " << both.reason;
  }
}

// The greedy search's configurations (btforge/planner/search/search.hpp GreedyOptions): every one is complete.
std::vector<GreedyOptions> greedy_variants() {
  std::vector<GreedyOptions> v(5);
  v[1].landmarks = false;
  v[2].preferred = false;
  v[3].type_based = false;
  v[4].landmarks = v[4].preferred = v[4].type_based = false;
  v[4].seed = 9;
  return v;
}

// Property: on random goals (often unsolvable) the complete searches, and the greedy search in
// each configuration, agree on whether there is a plan, and every plan found is valid.
TEST(SearchProperty, GreedyAndAStarAgreeOnSolvability) {
  int unsolvable = 0;
  for (std::uint64_t seed = 0; seed < 300; ++seed) {
    const auto l = testing::load_text(testing::random_strips_yaml(seed, false));
    ASSERT_TRUE(l.ok()) << l.errors;
    const SearchResult g = greedy_search(l.problem(), {});
    const SearchResult a = astar_search(l.problem(), {});
    ASSERT_NE(g.outcome, SearchOutcome::GaveUp);
    ASSERT_EQ(g.outcome, a.outcome) << "seed " << seed;
    for (const GreedyOptions& o : greedy_variants()) {
      const SearchResult v = greedy_search(l.problem(), {}, o);
      ASSERT_EQ(v.outcome, a.outcome) << "seed " << seed;
      if (v.outcome == SearchOutcome::Found) {
        EXPECT_TRUE(plan_reaches_goal(*l.grounded, l.problem().init, l.problem().goal, v.plan)) << "seed " << seed;
        EXPECT_LE(a.plan.size(), v.plan.size()) << "seed " << seed;
      }
    }
    // Weighted A* bounded by the optimum finds nothing shorter, and says so without claiming
    // the task unsolvable; bounded one above, it finds an optimal plan.
    if (a.outcome == SearchOutcome::Found) {
      EXPECT_EQ(weighted_astar_search(l.problem(), {}, 1, {}, a.plan.size()).outcome, SearchOutcome::GaveUp)
          << "seed " << seed;
      const SearchResult b = weighted_astar_search(l.problem(), {}, 2, {}, a.plan.size() + 1);
      ASSERT_EQ(b.outcome, SearchOutcome::Found) << "seed " << seed;
      EXPECT_EQ(b.plan.size(), a.plan.size()) << "seed " << seed;
    }
    if (g.outcome == SearchOutcome::Unsolvable) {
      ++unsolvable;
      const Result r = solve(l.problem());
      EXPECT_EQ(r.status, Status::Unreachable) << "seed " << seed << ": " << r.reason;
      continue;
    }
    EXPECT_TRUE(plan_reaches_goal(*l.grounded, l.problem().init, l.problem().goal, g.plan)) << "seed " << seed;
    EXPECT_TRUE(plan_reaches_goal(*l.grounded, l.problem().init, l.problem().goal, a.plan)) << "seed " << seed;
    EXPECT_LE(a.plan.size(), g.plan.size()) << "seed " << seed;
  }
  EXPECT_GT(unsolvable, 10);  // the property is exercised on both sides
}

TEST(Search, ActionEliminationDropsAUselessDetour) {
  const auto l = testing::load_text(testing::blocksworld_yaml(5, 3));
  ASSERT_TRUE(l.ok()) << l.errors;
  const SearchResult s = greedy_search(l.problem(), {});
  ASSERT_EQ(s.outcome, SearchOutcome::Found);
  // Lift a clear block and put it back where it was, in front of the plan.
  const model::Grounded& g = *l.grounded;
  std::vector<model::ActionId> detour;
  const auto inverse = [](const std::string& n) {
    if (n.rfind("pickup(", 0) == 0) return "putdown(" + n.substr(7);
    if (n.rfind("unstack(", 0) == 0) return "stack(" + n.substr(8);
    return std::string();
  };
  for (std::size_t a = 0; a < g.action_count() && detour.empty(); ++a)
    if (model::applicable(g, static_cast<model::ActionId>(a), l.problem().init))
      for (std::size_t b = 0; b < g.action_count(); ++b)
        if (g.actions[b].name == inverse(g.actions[a].name))
          detour = {static_cast<model::ActionId>(a), static_cast<model::ActionId>(b)};
  ASSERT_EQ(detour.size(), 2u);
  std::vector<model::ActionId> longer = detour;
  longer.insert(longer.end(), s.plan.begin(), s.plan.end());
  ASSERT_TRUE(plan_reaches_goal(g, l.problem().init, l.problem().goal, longer));
  const auto shorter = eliminate_redundant_actions(g, l.problem().init, l.problem().goal, longer);
  EXPECT_TRUE(plan_reaches_goal(g, l.problem().init, l.problem().goal, shorter));
  EXPECT_LE(shorter.size(), s.plan.size());
}

TEST(Search, HmaxIsAdmissibleAndFfInformativeOnBlocksworld) {
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    const auto l = testing::load_text(testing::blocksworld_yaml(5, seed));
    ASSERT_TRUE(l.ok()) << l.errors;
    const SearchResult a = astar_search(l.problem(), {});
    ASSERT_EQ(a.outcome, SearchOutcome::Found);
    const SearchResult g = greedy_search(l.problem(), {});
    ASSERT_EQ(g.outcome, SearchOutcome::Found);
    EXPECT_LE(a.initial_h, static_cast<int>(a.plan.size()));
    EXPECT_GE(g.initial_h, a.initial_h);  // FF counts actions, h_max only the longest chain
    EXPECT_LE(a.plan.size(), g.plan.size());
  }
}

}  // namespace
}  // namespace btforge::planner

namespace btforge::planner {
namespace {

// The quality rule (btforge/planner/solve.hpp): on visitall PA-BT walks back and forth; the search's
// plan is much shorter and its tree is used.
TEST(SolveQuality, UsesTheSearchTreeWhenPabtsPlanIsMuchLonger) {
  const auto l = testing::load_text(bench::visitall_yaml(4, 2));
  ASSERT_TRUE(l.ok()) << l.errors;
  const Result pabt = plan(l.problem());
  ASSERT_EQ(pabt.status, Status::Solved);
  const Result r = solve(l.problem());
  ASSERT_EQ(r.status, Status::Solved) << r.reason;
  EXPECT_NE(r.method, "pabt");
  EXPECT_LT(static_cast<double>(r.stats.executed_actions) * SolveOptions{}.quality_ratio,
            static_cast<double>(pabt.stats.executed_actions));
  std::size_t executed = 0;
  EXPECT_EQ(testing::tick_from_init(*l.grounded, r.tree, l.problem().init, 5000, &executed), bt::Status::Success);
  EXPECT_EQ(executed, r.stats.executed_actions);
  SolveOptions keep;
  keep.quality_check = false;
  EXPECT_EQ(solve(l.problem(), keep).method, "pabt");
  // PA-BT's tree is the last branch: the tree reaches the goal from every state PA-BT's own
  // route passes through, most of them off the shorter plan (a disturbance lands there too).
  const std::vector<std::int32_t> kids = r.tree.children(0);
  ASSERT_FALSE(kids.empty());
  EXPECT_EQ(r.tree.subtree(kids.back()), pabt.tree);
  model::StripsWorld route(*l.grounded);
  route.reset();
  bt::Executor ex(pabt.tree);
  std::size_t seen = 0, off_plan = 0;
  for (int t = 0; t < 5000 && ex.tick(route) == bt::Status::Running;) {
    ++t;
    if (route.executed().size() == seen) continue;
    seen = route.executed().size();
    model::State end;
    ASSERT_EQ(testing::tick_from_init(*l.grounded, r.tree, route.state(), 5000, nullptr, &end), bt::Status::Success)
        << "from the state after PA-BT's action " << seen;
    // Off the plan: no branch before PA-BT's applies there (the regression tree alone fails).
    bt::Tree plan_only = r.tree;
    plan_only.erase_subtree(kids.back());
    if (testing::tick_from_init(*l.grounded, plan_only, route.state(), 5000) != bt::Status::Success) ++off_plan;
  }
  EXPECT_GT(off_plan, 0u) << "the test needs states the plan's branches do not cover";
}

// The benchmark's generators (tests/support/strips_suite.hpp) load, and their small instances
// are solved by a tree that reaches the goal from init.
TEST(SolveSuite, SmallInstancesOfEveryDomainAreSolved) {
  std::set<std::string> domains;
  for (const bench::Instance& inst : bench::suite(2)) {
    const auto l = testing::load_text(inst.yaml, inst.name);
    ASSERT_TRUE(l.ok()) << inst.name << ": " << l.errors;
    const Result r = solve(l.problem());
    ASSERT_EQ(r.status, Status::Solved) << inst.name << ": " << r.reason;
    model::State end;
    EXPECT_EQ(testing::tick_from_init(*l.grounded, r.tree, l.problem().init, 20000, nullptr, &end), bt::Status::Success)
        << inst.name;
    EXPECT_TRUE(testing::goal_holds(l.problem(), end)) << inst.name;
    domains.insert(inst.domain);
  }
  EXPECT_EQ(domains.size(), 12u);
}

}  // namespace
}  // namespace btforge::planner

namespace btforge::planner {
namespace {

// Storage with 8 crates (tests/support/strips_suite.hpp): the FF ordering alone wanders on the
// plateau of crates dropped by the entrance; the landmark, type-based and novelty queues get
// the greedy search out of it with far fewer states.
TEST(GreedySearch, ExplorationQueuesSolveAStoragePlateauTheFfQueuesDoNot) {
  const auto l = testing::load_text(bench::storage_yaml(8, 6));
  ASSERT_TRUE(l.ok()) << l.errors;
  SearchLimits limits;
  limits.max_states = 30'000;
  limits.max_seconds = 1e9;  // the state limit decides, on an idle or a loaded machine
  const SearchResult full = greedy_search(l.problem(), limits, GreedyOptions{});
  ASSERT_EQ(full.outcome, SearchOutcome::Found) << full.reason;
  EXPECT_TRUE(plan_reaches_goal(*l.grounded, l.problem().init, l.problem().goal, full.plan));
  GreedyOptions ff_only;
  ff_only.landmarks = ff_only.type_based = ff_only.novelty = false;
  const SearchResult ff = greedy_search(l.problem(), limits, ff_only);
  EXPECT_EQ(ff.outcome, SearchOutcome::GaveUp);
  EXPECT_NE(ff.reason.find("state limit 30000"), std::string::npos) << ff.reason;
}

}  // namespace
}  // namespace btforge::planner

namespace btforge::planner {
namespace {

std::vector<model::ActionId> executed_actions(const testing::Loaded& l, const bt::Tree& tree) {
  model::StripsWorld world(*l.grounded);
  world.reset();
  world.set_state(l.problem().init);
  bt::Executor ex(tree);
  bt::Status st = bt::Status::Running;
  for (int t = 0; t < 10000 && st == bt::Status::Running; ++t) st = ex.tick(world);
  return world.executed();
}

// Gripper, 6 balls: PA-BT carries one ball per trip (4n - 1 = 23 actions); window shortening
// finds the two-gripper trips of the optimum (3n - 1 = 17).
TEST(ShortenWindows, TurnsOneBallTripsIntoTwoBallTrips) {
  const auto l = testing::load_text(bench::gripper_yaml(6));
  ASSERT_TRUE(l.ok()) << l.errors;
  const Result pabt = plan(l.problem());
  ASSERT_EQ(pabt.status, Status::Solved);
  const std::vector<model::ActionId> before = executed_actions(l, pabt.tree);
  ASSERT_EQ(before.size(), 23u);
  ShortenLimits limits;
  limits.max_seconds = 10.0;
  const auto after = shorten_windows(*l.grounded, l.problem().init, l.problem().goal, before, limits);
  EXPECT_TRUE(plan_reaches_goal(*l.grounded, l.problem().init, l.problem().goal, after));
  EXPECT_EQ(after.size(), 17u);
  limits.window = 2;  // no two actions of one trip can be done in one
  EXPECT_EQ(shorten_windows(*l.grounded, l.problem().init, l.problem().goal, before, limits), before);
}

// Property: on random tasks, shortening the greedy plan with a detour in front gives a valid
// plan no longer than the greedy one and never shorter than the optimum.
TEST(ShortenWindows, KeepsPlansValidOnRandomTasks) {
  int shortened = 0;
  for (std::uint64_t seed = 0; seed < 150; ++seed) {
    const auto l = testing::load_text(testing::random_strips_yaml(seed, true, 12, 24));
    ASSERT_TRUE(l.ok()) << l.errors;
    const model::Grounded& g = *l.grounded;
    if (g.action_count() == 0) continue;  // the goal holds in init
    const SearchResult a = astar_search(l.problem(), {});
    ASSERT_EQ(a.outcome, SearchOutcome::Found) << "seed " << seed;
    // A random applicable walk of three actions in front, then the plan from where it ends.
    model::State at = l.problem().init;
    std::vector<model::ActionId> walk = testing::applicable_walk(g, at, 3, seed * 7);
    Problem rest = l.problem();
    rest.init = at;
    const SearchResult tail = greedy_search(rest, {});
    if (tail.outcome != SearchOutcome::Found) continue;  // the walk went where the goal is out of reach
    std::vector<model::ActionId> longer = walk;
    longer.insert(longer.end(), tail.plan.begin(), tail.plan.end());
    ASSERT_TRUE(plan_reaches_goal(g, l.problem().init, l.problem().goal, longer));
    ShortenLimits limits;
    limits.max_seconds = 10.0;
    const auto after = shorten_windows(g, l.problem().init, l.problem().goal, longer, limits);
    EXPECT_TRUE(plan_reaches_goal(g, l.problem().init, l.problem().goal, after)) << "seed " << seed;
    EXPECT_LE(after.size(), longer.size()) << "seed " << seed;
    EXPECT_GE(after.size(), a.plan.size()) << "seed " << seed;
    shortened += after.size() < longer.size() ? 1 : 0;
  }
  EXPECT_GT(shortened, 20);
}

}  // namespace
}  // namespace btforge::planner

namespace btforge::planner {
namespace {

// The quality passes count work, not time (btforge/planner/solve.hpp): gripper with 12 balls, where the
// boosted passes replace PA-BT's plan, gives the same tree with the default safety net, with
// none at all, and while three other threads solve it at the same moment on the shared cores
// (their CPU time per step grows; the work does not). Under the former CPU-time budget a run
// at load 8 once gave gripper-22 71 actions instead of 65.
TEST(SolveQuality, SameTreeWhateverTheMachineLoad) {
  const auto l = testing::load_text(bench::gripper_yaml(12));
  ASSERT_TRUE(l.ok()) << l.errors;
  const Result r = solve(l.problem());
  ASSERT_EQ(r.status, Status::Solved) << r.reason;
  EXPECT_NE(r.method, "pabt");
  EXPECT_EQ(r.stats.time_limits, 0u);
  SolveOptions no_clock;
  no_clock.quality_safety_seconds = 1e9;
  no_clock.shorten.max_seconds = 1e9;
  const Result unbounded = solve(l.problem(), no_clock);
  EXPECT_EQ(unbounded.tree, r.tree);
  EXPECT_EQ(unbounded.stats.executed_actions, r.stats.executed_actions);
  std::vector<Result> loaded(3);
  std::vector<std::thread> threads;
  for (Result& out : loaded) threads.emplace_back([&] { out = solve(l.problem()); });
  for (std::thread& t : threads) t.join();
  for (const Result& x : loaded) {
    EXPECT_EQ(x.tree, r.tree);
    EXPECT_EQ(x.stats.time_limits, 0u);
  }
}

// Gripper with 30 balls: PA-BT carries one ball per trip (119 actions), so does the greedy pass,
// and window shortening pairs the trips. There is a window per action, each searched on the whole
// task, so the fixed 40 M work of shorten.max_work ran out part of the way along (101 executed);
// with the passes' boosted budget at hand it gets work_per_action per action of the plan (91, the
// optimum being 3n - 1 = 89; bench/RESULTS.md, "Closure cost and Gripper quality").
TEST(SolveQuality, ShorteningBudgetGrowsWithThePlan) {
  const auto l = testing::load_text(bench::gripper_yaml(30));
  ASSERT_TRUE(l.ok()) << l.errors;
  const Result r = solve(l.problem());
  ASSERT_EQ(r.status, Status::Solved) << r.reason;
  EXPECT_LE(r.stats.executed_actions, 91u);
  SolveOptions fixed;
  fixed.shorten.work_per_action = 0;  // the former budget: shorten.max_work alone
  const Result before = solve(l.problem(), fixed);
  ASSERT_EQ(before.status, Status::Solved) << before.reason;
  EXPECT_GE(before.stats.executed_actions, 101u);
}

// When the safety net does fire (here at once: a machine so loaded that no step fits), the
// result says so, and the tree still reaches the goal.
TEST(SolveQuality, NamesTheTimeSafetyNetWhenItFires) {
  const auto l = testing::load_text(bench::gripper_yaml(12));
  ASSERT_TRUE(l.ok()) << l.errors;
  SolveOptions starved;
  starved.quality_safety_seconds = 0.0;
  const Result r = solve(l.problem(), starved);
  ASSERT_EQ(r.status, Status::Solved) << r.reason;
  EXPECT_GT(r.stats.time_limits, 0u);
  EXPECT_EQ(testing::tick_from_init(*l.grounded, r.tree, l.problem().init, 20000), bt::Status::Success);
}

// SearchLimits::max_work stops a search at the same point every time, and says which limit.
TEST(Search, WorkLimitIsDeterministic) {
  const auto l = testing::load_text(bench::gripper_yaml(12));
  ASSERT_TRUE(l.ok()) << l.errors;
  SearchLimits limits;
  limits.max_work = 300'000;
  const SearchResult a = weighted_astar_search(l.problem(), limits, 1);
  const SearchResult b = weighted_astar_search(l.problem(), limits, 1);
  ASSERT_EQ(a.outcome, SearchOutcome::GaveUp);
  EXPECT_EQ(a.reason, "work limit 300000");
  EXPECT_FALSE(a.time_limit);
  EXPECT_GE(a.work, limits.max_work);
  EXPECT_EQ(a.stored, b.stored);
  EXPECT_EQ(a.work, b.work);
}

}  // namespace
}  // namespace btforge::planner

namespace btforge::planner {
namespace {

// PA-BT's budget is counted work too, and when it gives up the complete search gets its own
// budget of work whatever PA-BT spent: gripper with 12 balls, PA-BT stopped by work half-way,
// gives the same tree (the search's) with the default time safety nets, with none at all, and
// while three other threads solve it at the same moment on the shared cores.
TEST(SolveWork, SameTreeWhenPabtGivesUpWhateverTheMachineLoad) {
  const auto l = testing::load_text(bench::gripper_yaml(12));
  ASSERT_TRUE(l.ok()) << l.errors;
  SolveOptions options;
  options.limits.max_work = plan(l.problem()).stats.work / 2;
  const Result stopped = plan(l.problem(), options.limits);
  ASSERT_EQ(stopped.status, Status::GaveUp);
  EXPECT_EQ(stopped.reason.rfind("work limit", 0), 0u) << stopped.reason;
  const Result r = solve(l.problem(), options);
  ASSERT_EQ(r.status, Status::Solved) << r.reason;
  EXPECT_EQ(r.method.rfind("search-", 0), 0u) << r.method;
  EXPECT_EQ(r.stats.time_limits, 0u);
  EXPECT_GE(r.stats.work, options.limits.max_work);  // PA-BT's, stopped by its work budget
  EXPECT_GT(r.stats.search_work, 0u);
  SolveOptions no_clock = options;
  no_clock.limits.max_seconds = 1e9;
  no_clock.search.max_seconds = 1e9;
  no_clock.quality_safety_seconds = 1e9;
  no_clock.shorten.max_seconds = 1e9;
  const Result unbounded = solve(l.problem(), no_clock);
  EXPECT_EQ(unbounded.tree, r.tree);
  EXPECT_EQ(unbounded.stats.work, r.stats.work);
  EXPECT_EQ(unbounded.stats.search_work, r.stats.search_work);
  std::vector<Result> loaded(3);
  std::vector<std::thread> threads;
  for (Result& out : loaded) threads.emplace_back([&] { out = solve(l.problem(), options); });
  for (std::thread& t : threads) t.join();
  for (const Result& x : loaded) {
    EXPECT_EQ(x.tree, r.tree);
    EXPECT_EQ(x.stats.time_limits, 0u);
  }
}

}  // namespace
}  // namespace btforge::planner

namespace btforge::planner {
namespace {

// Flying is one action and costs 10; walking through c is two and costs 2. With unit costs the
// planner flies; with action costs it walks (the quality passes compare costs, and weighted A*
// minimises cost), whatever PA-BT's own tree does.
std::string detour_yaml(bool costs) {
  return std::string(R"(domain: detour
types:
  place: [a, b, c]
predicates:
  at: [place]
  road: [place, place]
  air: [place, place]
actions:
  fly:
    params: {x: place, y: place}
    pre: [at(x), air(x, y)]
    add: [at(y)]
    del: [at(x)]
)") + (costs ? "    cost: 10\n" : "") +
         R"(  walk:
    params: {x: place, y: place}
    pre: [at(x), road(x, y)]
    add: [at(y)]
    del: [at(x)]
)" + (costs ? "    cost: 1\n" : "") +
         R"(init: [at(a), air(a, b), road(a, c), road(c, b)]
goal: [at(b)]
)";
}

TEST(SolveCosts, ThePlanMinimisesCostWhenTheTaskHasCosts) {
  const auto unit = testing::load_text(detour_yaml(false));
  ASSERT_TRUE(unit.ok()) << unit.errors;
  const Result u = solve(unit.problem());
  ASSERT_EQ(u.status, Status::Solved) << u.reason;
  const auto unit_plan = executed_plan(unit.problem(), u.tree);
  EXPECT_EQ(unit_plan.size(), 1u);
  EXPECT_EQ(plan_cost(*unit.grounded, unit_plan), 1u);

  const auto costly = testing::load_text(detour_yaml(true));
  ASSERT_TRUE(costly.ok()) << costly.errors;
  ASSERT_TRUE(has_action_costs(*costly.grounded));
  const Result c = solve(costly.problem());
  ASSERT_EQ(c.status, Status::Solved) << c.reason;
  const auto cheap = executed_plan(costly.problem(), c.tree);
  EXPECT_EQ(cheap.size(), 2u);
  EXPECT_EQ(plan_cost(*costly.grounded, cheap), 2u);
  // Weighted A* on its own minimises cost where asked, length where not.
  EXPECT_EQ(plan_cost(*costly.grounded, weighted_astar_search(costly.problem(), {}, 1, {}, SIZE_MAX, true).plan), 2u);
  EXPECT_EQ(weighted_astar_search(costly.problem(), {}, 1).plan.size(), 1u);
}

}  // namespace
}  // namespace btforge::planner
